#pragma once

// What a joint command asks of the 18 servos, as the simulator and the servo driver receive it
// (from HEXAPOD_JOINT_CMD, translated by their *_lcm.h). One struct for both backends.

#include <array>
#include <cstdint>

#include "robot_model/description.h"

namespace hexapod {

/// One value per joint, leg 1..6, each [hip, knee, ankle].
using PerJoint = std::array<double, kNumJoints>;

/// The same joint angles for every leg: [hip, knee, ankle] repeated six times.
inline PerJoint UniformPose(const std::array<double, kJointsPerLeg>& leg_q) {
  PerJoint q{};
  for (int j = 0; j < kNumJoints; ++j) q[j] = leg_q[j % kJointsPerLeg];
  return q;
}

struct JointCommand {
  int64_t tick = -1;          // the controller's tick
  int64_t utime = 0;          // the controller's time, microseconds
  PerJoint position{};        // radians
  bool torque_enable = true;  // false: e-stop (servos go limp, holding friction only)
};

}  // namespace hexapod
