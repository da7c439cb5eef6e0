#pragma once

// Translation between the driver core's plain structs and the LCM messages (the only file
// of the core's library that knows the message types).

#include <cstdint>
#include <string>

#include "bus/command_gate.h"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/servo_status_t.hpp"
#include "servo_driver/driver.h"

namespace hexapod::servo {

JointCommand FromLcm(const hexapod::joint_cmd_t& msg);

/// HEXAPOD_JOINT_STATE with source = SOURCE_HARDWARE, tick = -1 (`seq` left for the
/// publisher to number, bus/publisher.h).
hexapod::joint_state_t ToJointState(const JointFeedback& feedback, int64_t utime);

/// HEXAPOD_SERVO_STATUS (`seq` left for the publisher). `gate` holds the commands the shell
/// refused before the core (bus/command_gate.h): they count as received and rejected, and
/// the reject lists name every reason, the core's included.
hexapod::servo_status_t ToServoStatus(const DriverStatus& status, const std::string& port,
                                      int64_t utime, const bus::CommandGate& gate);

}  // namespace hexapod::servo
