#pragma once

// One simulated mission in one process, with no bus: the simulator core and the gait
// controller core in lockstep, exchanging exactly the messages hexapod-sim --lockstep and
// hexapod-gait --lockstep exchange (joint state of tick n in, the command answering it out,
// one control period simulated), with a command script played as hexapod-teleop --script
// --sim-clock plays it (the command in force at each tick's sim time, a new seq per tick).
// Pure and deterministic: the same setup gives bit-identical figures, in any process.

#include <functional>

#include "gait_controller/controller_config.h"
#include "hexapod/gait_status_t.hpp"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"
#include "robot_model/description.h"
#include "sim_ode/sim_config.h"
#include "sim_ode/simulator.h"
#include "sweep/metrics.h"
#include "teleop/command_script.h"

namespace hexapod::sweep {

struct MissionSetup {
  RobotDescription robot;
  sim::SimConfig sim;
  gait::ControllerConfig controller;
  teleop::CommandScript script;
  double duration_s = 0;  // sim time to run; 0 = until the script's end. Beyond its end the
                          // script's last command holds.
  sim::StartPose start = sim::StartPose::kHome;
};

/// One tick, after the simulator ran it (for studies that look at more than the metrics).
struct TickView {
  int64_t tick = 0;
  const sim::Simulator& sim;  // at the end of the tick
  const teleop_cmd_t& teleop;
  const gait_status_t& status;
};

/// Runs the mission; `observer` (optional) sees every tick.
MissionMetrics RunMission(const MissionSetup& setup,
                          const std::function<void(const TickView&)>& observer = {});

}  // namespace hexapod::sweep
