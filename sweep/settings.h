#pragma once

// One point's configuration: the robot description, the simulator config and the gait
// controller's settings, each with the point's settings (sweep/grid.h) applied over the base.
//
// A key goes where its name says: "sim.*" into the simulator config's TOML, "controller.*"
// to the controller's own settings (hexapod-gait's flags; they have no file), anything else
// into the robot description's TOML. The edited TOML is then read by the same parser every
// process uses, so a swept value is checked exactly as a value in the file would be, and an
// unknown key or a bad value is an error naming the key and the value.
//
// Controller keys: controller.touchdown_timeout (s, 0 = the paper's fixed timing),
// controller.touchdown_tolerance (m), controller.recentre (true/false), controller.ik_mode
// ("closed" or "open").

#include <string>
#include <utility>
#include <vector>

#include "gait_controller/controller_config.h"
#include "robot_model/description.h"
#include "sim_ode/sim_config.h"

namespace hexapod::sweep {

/// The base configuration, as text: what the sweep directory keeps, so that a point runs the
/// same on any machine.
struct ConfigTexts {
  std::string robot_toml;    // the robot description
  std::string robot_source;  // its name in error messages (the file it came from)
  std::string sim_toml;      // the simulator config
  std::string sim_source;
};

struct PointConfig {
  RobotDescription robot;
  sim::SimConfig sim;
  gait::ControllerConfig controller;  // from the robot, then the controller.* settings
};

using Settings = std::vector<std::pair<std::string, std::string>>;  // key, TOML literal

/// The base with `settings` applied. Throws ConfigError naming the key and the value.
PointConfig ApplySettings(const ConfigTexts& base, const Settings& settings);

}  // namespace hexapod::sweep
