#pragma once

// The fuzzer's verdict on a joint command seen on the bus: every position finite and within
// the description's joint limits. Pure.

#include <cstdint>

#include "hexapod/joint_cmd_t.hpp"
#include "robot_model/description.h"

namespace hexapod::fuzz {

struct CommandTally {
  int64_t commands = 0;        // joint commands decoded
  int64_t undecodable = 0;     // on HEXAPOD_JOINT_CMD but not a joint_cmd_t
  int64_t non_finite = 0;      // with a NaN or infinite position
  int64_t outside_limits = 0;  // with a finite position outside the joint limits
  int64_t bad() const { return undecodable + non_finite + outside_limits; }
};

/// Adds `cmd` to *tally. Limits are those of `robot`, with 1e-9 rad of rounding allowed.
void CheckJointCommand(const joint_cmd_t& cmd, const RobotDescription& robot, CommandTally* tally);

}  // namespace hexapod::fuzz
