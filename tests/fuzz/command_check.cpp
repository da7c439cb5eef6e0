#include "tests/fuzz/command_check.h"

#include <cmath>

namespace hexapod::fuzz {

void CheckJointCommand(const joint_cmd_t& cmd, const RobotDescription& robot, CommandTally* tally) {
  ++tally->commands;
  bool non_finite = false, outside = false;
  for (int i = 0; i < 18; ++i) {
    const double q = cmd.position[i];
    if (!std::isfinite(q)) {
      non_finite = true;
    } else if (q < robot.joint_min_rad[i % 3] - 1e-9 || q > robot.joint_max_rad[i % 3] + 1e-9) {
      outside = true;
    }
  }
  tally->non_finite += non_finite;
  tally->outside_limits += outside;
}

}  // namespace hexapod::fuzz
