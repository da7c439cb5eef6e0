#pragma once

// The controller's settings as command-line flags: one definition for every program that runs
// the controller (hexapod-gait, hexapod-log replay, hexapod-gait-offline).

#include <CLI/CLI.hpp>

#include "gait_controller/controller.h"
#include "robot_model/description.h"

namespace hexapod::gait {

struct ControllerFlags {
  double rate_hz = 0;  // 0: the description's gait.control_rate
  std::string ik_mode = "closed";
  bool auto_stand = false;
  double deadman_s = 0.5;
  double startup_window_s = 0.5;
  double touchdown_timeout_s = kDefaultTouchdownTimeoutS;
  double touchdown_tolerance_m = kDefaultTouchdownToleranceM;
  bool recentre = true;
  std::string level = "off";
  double level_kp = LevellingConfig{}.kp;
  double level_ki = LevellingConfig{}.ki_per_s;
  double level_imu_timeout_s = 0.1;
  std::string footing = "blind";
  double search_depth_m = GaitCoreConfig{}.search_depth_m;
  double search_speed_m_s = GaitCoreConfig{}.search_speed_m_s;
};

/// Adds --rate, --ik-mode, --auto-stand/--no-auto-stand, --deadman, --startup-window,
/// --touchdown-timeout, --touchdown-tolerance, --recentre/--no-recentre and the levelling's
/// --level, --level-kp, --level-ki, --level-imu-timeout, and the footing's --footing,
/// --search-depth, --search-speed, writing to *flags.
void AddControllerFlags(CLI::App& app, ControllerFlags* flags);

/// The description with --rate applied (when given).
RobotDescription WithRate(RobotDescription robot, const ControllerFlags& flags);

/// Applies the flags to *config. With `only_given`, only the flags given on `app`'s command
/// line (replay: they override the recorded run's settings); else all of them. The rate is
/// not applied here: build *config from WithRate(...).
void ApplyControllerFlags(const CLI::App& app, const ControllerFlags& flags, bool only_given,
                          ControllerConfig* config);

}  // namespace hexapod::gait
