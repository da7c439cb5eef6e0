#pragma once

// The controller's settings: the gait core's, and the timeouts, tolerances and sanity ranges
// of the controller around it.

#include "gait_controller/body_levelling.h"
#include "gait_controller/contact_estimator.h"
#include "gait_controller/gait_core.h"
#include "gait_controller/leg_monitor.h"
#include "robot_model/description.h"

namespace hexapod::gait {

struct ControllerConfig {
  GaitCoreConfig core;            // rate, IK mode, gait, stand duration, rate limits
  LegMonitorConfig legs;          // lost-leg detection
  LevellingConfig levelling;      // body levelling from the IMU (off by default)
  ContactConfig contact;          // feet on the ground from the joint loads
  int deadman_ticks = 25;         // teleop stale after this many ticks without a new seq (>= 1)
  int startup_window_ticks = 25;  // wait this long for a measured joint state (>= 0)
  bool auto_stand = false;        // stand up as soon as started, without a request
  /// This controller's id in its joint commands (joint_cmd_t.controller_id): random per start
  /// (the shell draws it), taken from the log in replay. Never 0.
  int64_t controller_id = 1;
  /// Measured pose within this of home at start-up: start standing (rad).
  double standing_tolerance_rad = 0.05;
  /// After an e-stop reset, resume where it stopped if the measured pose is within this of
  /// the held pose (rad); otherwise restart resting from the measured pose.
  double resume_tolerance_rad = 0.05;

  // Sanity ranges: a teleop message with a value beyond them is rejected ("out of range");
  // values inside them are clamped to the robot's limits (stride, rate limits, body limits).
  double sane_walk_m = 1.0;
  double sane_speed_m_s = 10.0;
  double sane_rate_rad_s = 100.0;
  double sane_length_m = 1.0;  // stride_m, foot_height_m

  /// Rate, gait, stand duration and servo step from the description; deadman and start-up
  /// window 0.5 s each.
  static ControllerConfig FromDescription(const RobotDescription& robot);
  /// Set the tick counts from seconds at the core's rate: the deadman (at least one tick),
  /// the start-up window, the touch-down timeout (0 = never wait); SetTimeouts does the first
  /// two.
  void SetDeadman(double seconds);
  void SetStartupWindow(double seconds);
  void SetTouchdownTimeout(double seconds);
  void SetLevelImuTimeout(double seconds);  // at least one tick
  void SetTimeouts(double deadman_s, double startup_window_s);
  /// Throws std::invalid_argument naming the field.
  void Validate() const;
};

}  // namespace hexapod::gait
