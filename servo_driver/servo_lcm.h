#pragma once

// Translation between the driver core's plain structs and the LCM messages (the only file
// of the core's library that knows the message types).

#include <cstdint>
#include <string>

#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/servo_status_t.hpp"
#include "servo_driver/driver.h"

namespace hexapod::servo {

JointCommand FromLcm(const hexapod::joint_cmd_t& msg);

/// HEXAPOD_JOINT_STATE with source = SOURCE_HARDWARE, tick = -1 (`seq` left for the
/// publisher to number, bus/publisher.h).
hexapod::joint_state_t ToJointState(const JointFeedback& feedback, int64_t utime);

/// HEXAPOD_SERVO_STATUS (`seq` left for the publisher); `undecodable` adds the commands the
/// shell could not even decode to commands_received and commands_rejected.
hexapod::servo_status_t ToServoStatus(const DriverStatus& status, const std::string& port,
                                      int64_t utime, int64_t undecodable);

}  // namespace hexapod::servo
