#pragma once

// Translation between the simulator core's values and the LCM messages (Drake's *_lcm.h
// split): no socket, no clock. Every message is stamped with sim time (utime, µs) and the
// tick; `seq` is left 0 for the publisher to number (bus/publisher.h).

#include <cstdint>

#include "hexapod/gps_t.hpp"
#include "hexapod/imu_t.hpp"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/sim_truth_t.hpp"
#include "sim_ode/simulator.h"

namespace hexapod::sim {

/// Sim time in microseconds (rounded), the utime of every message the simulator sends.
int64_t SimMicros(double time_s);

JointCommand FromLcm(const hexapod::joint_cmd_t& msg);

hexapod::joint_state_t ToJointState(const Observation& o);
hexapod::imu_t ToImu(const Observation& o);
/// Precondition: o.gps has a value.
hexapod::gps_t ToGps(const Observation& o);
hexapod::sim_truth_t ToTruth(const Observation& o);

}  // namespace hexapod::sim
