#pragma once

// The simulator driven in lockstep, in one process, by the gait controller (as
// hexapod-sim --lockstep --fail-leg and hexapod-gait exchange messages): stand, walk forward
// at the paper's stride, optionally fail one leg, and measure the ground truth. Used by
// five_legs_walking_test and the five-leg benchmark (gait_controller/bench).

#include <cstdint>
#include <string>

#include "gait_controller/controller_lcm.h"
#include "sim_ode/simulator.h"

namespace hexapod::sim {

struct LockstepWalkOptions {
  std::string gait = "pair";  // the gait asked for (gait_table.h)
  int failed_leg = -1;        // 0-based, -1: none
  double fail_at_s = 3.0;     // walking from 0.2 s: three pair-gait cycles before
  double end_s = 15.0;        // ... and twelve seconds after
  double steady_s = 3.0;      // speeds are measured from this long after fail_at_s
};

struct LockstepWalk {
  int64_t fail_tick = -1, switch_tick = -1;  // switch: first tick with five-N in force
  double speed_m_s = 0;                      // forward, from fail_at_s + steady_s to the end
  double lowest_margin_m = 1;     // ground truth; with a failed leg from the switch on, else from
                                  // fail_at_s on
  double max_tilt_rad = 0;        // from fail_at_s on
  double lowest_body_m = 1;       // the body plate's lowest point above the ground, from fail_at_s
  std::string gait;               // at the end
  std::string failure;            // the controller's reason for the failed leg
  int64_t cycle_ticks = 0;        // ticks per cycle of the gait asked for, while walking (pair: 3
                                  // swings)
  int64_t link_contacts = 0;      // physics steps with the body or a link on the ground
  int64_t rejected_commands = 0;  // joint commands the simulator refused
};

LockstepWalk WalkInLockstep(const RobotDescription& robot, const LockstepWalkOptions& options);

/// One control period n of `controller` driving `sim` in lockstep in one process: the
/// simulator's joint state and IMU sample to the controller (seq n), then `teleop` (seq
/// n + 1), the tick, the command to the simulator once the controller has started, and one
/// period. Counts a command the simulator refused in *rejected; returns the command.
joint_cmd_t LockstepTick(Simulator& sim, gait::ControllerLcm& controller, int64_t n,
                         teleop_cmd_t teleop, int64_t* rejected);

}  // namespace hexapod::sim
