#pragma once

// The gait controller's core: the single entry point the process (hexapod-gait), the
// simulator's in-process walking tests, the offline tool and log replay all use.
//
//   Controller c(robot, ControllerConfig::FromDescription(robot));
//   c.OnTeleop(cmd);            // any number of messages between ticks, in arrival order
//   c.OnJointState(state);
//   joint_cmd_t out = c.Tick(tick, utime);   // once per control period
//   gait_status_t s = c.Status();            // the state after that tick
//
// Pure: no clock, no socket, no global state. Every decision depends only on the message
// contents, their order relative to Tick() calls, and the tick numbers passed in, so feeding
// the same inputs in the same order reproduces every output bit for bit.
//
// Safety (issue 4): teleop messages are validated and counted per reason; one driver at a
// time (the first sender holds a lock until MODE_RELEASE or the deadman timeout); the
// deadman stops walking (swinging legs come down, body frozen) when no new teleop seq
// arrives for deadman_ticks, and motion resumes only after a neutral command; an e-stop from
// any sender holds the last pose with torque_enable = false until MODE_RESET from the lock
// holder; no commanded angle is ever non-finite, outside the limits, or more than the servo's
// one-tick travel (RobotDescription::MaxJointStepRad) from the previous command.

#include <cstdint>
#include <map>
#include <string>

#include "gait_controller/gait_core.h"
#include "hexapod/gait_config_t.hpp"
#include "hexapod/gait_status_t.hpp"
#include "hexapod/imu_t.hpp"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"
#include "robot_model/description.h"

namespace hexapod::gait {

struct ControllerConfig {
  GaitCoreConfig core;            // rate, IK mode, gait, stand duration, rate limits
  int deadman_ticks = 25;         // teleop stale after this many ticks without a new seq (>= 1)
  int startup_window_ticks = 25;  // wait this long for a measured joint state (>= 0)
  bool auto_stand = false;        // stand up as soon as started, without a request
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
  void SetTimeouts(double deadman_s, double startup_window_s);
  /// Throws std::invalid_argument naming the field.
  void Validate() const;
};

/// The settings as published on HEXAPOD_GAIT_CONFIG (utime, tick, description fields and
/// lockstep are the caller's to fill).
gait_config_t ConfigMessage(const ControllerConfig& config);
/// The settings a HEXAPOD_GAIT_CONFIG message names, applied over *config (the rest, e.g. the
/// gait and rate limits, comes from the description). *config must have been built for the
/// message's control rate (FromDescription with gait.control_rate_hz set to it). Returns
/// false, leaving *config as it was, and says why when a value is out of range or the rate
/// differs.
bool ApplyConfigMessage(const gait_config_t& msg, ControllerConfig* config, std::string* why);

class Controller {
 public:
  Controller(const RobotDescription& robot, const ControllerConfig& config);

  /// A decoded HEXAPOD_TELEOP message: validated, then accepted or counted as rejected.
  void OnTeleop(const teleop_cmd_t& msg);
  /// A decoded HEXAPOD_JOINT_STATE message (simulator or servo driver).
  void OnJointState(const joint_state_t& msg);
  /// A decoded HEXAPOD_IMU message: validated and counted (not used for control yet).
  void OnImu(const imu_t& msg);
  /// Counts a rejected input the shell saw (e.g. "teleop: malformed" from SafeDecode).
  void CountReject(const std::string& reason);

  /// One control tick. `tick` increases by one per call (the caller's clock), `utime` goes
  /// into the messages (wall or sim time, microseconds), `state_tick` is the tick of the
  /// simulator state that triggered this tick in lockstep, else -1. Before started() it
  /// returns the pose it would start from; the shell should not publish it.
  joint_cmd_t Tick(int64_t tick, int64_t utime, int64_t state_tick = -1);
  /// The state after the last Tick().
  gait_status_t Status() const;

  bool started() const { return started_; }
  bool estop() const { return estop_; }
  bool deadman() const { return deadman_; }
  const std::string& active_sender() const { return holder_; }
  const GaitCore& core() const { return core_; }
  const ControllerConfig& config() const { return config_; }
  const std::map<std::string, int64_t>& rejects() const { return rejects_; }
  int64_t reject_total() const;

 private:
  bool ValidateTeleop(const teleop_cmd_t& m, std::string* reason) const;
  void Start(const JointArray& q);
  MotionCommand MotionOf(const teleop_cmd_t& m) const;
  void ReleaseLock();

  RobotDescription robot_;
  ControllerConfig config_;
  GaitCore core_;
  double max_step_rad_;

  bool started_ = false;
  int64_t first_tick_ = -1, last_tick_ = -1, last_utime_ = 0;

  // Driver lock and the command in force.
  std::string holder_;
  int64_t holder_seq_ = -1;
  bool have_command_ = false;
  teleop_cmd_t active_{};    // last accepted command of the holder
  teleop_cmd_t recorded_{};  // last accepted teleop message (named in joint_cmd_t)
  bool have_recorded_ = false;
  bool new_teleop_ = false;  // accepted since the last tick
  int64_t teleop_tick_ = 0;  // tick at which the last new seq was seen
  bool armed_ = false;       // a neutral command has been seen since the lock/deadman
  bool deadman_ = true;
  bool released_ = false;
  std::string reason_;

  bool estop_ = false;
  std::string estop_by_;
  bool reset_requested_ = false;

  // Measured joints: the latest from any source (start-up, e-stop resume), and per source
  // for touch-down confirmation, which prefers the hardware when both run (twin).
  bool have_state_ = false;
  JointArray measured_{};
  int64_t state_seen_tick_ = -1;
  struct SourceState {
    JointArray q{};
    int64_t seen_tick = -1;  // controller tick at which it arrived (-1: never)
    bool FreshAt(int64_t tick) const { return seen_tick >= 0 && tick - seen_tick <= 2; }
  };
  SourceState hw_, sim_;
  std::map<int, int64_t> state_seq_;  // per source
  int64_t imu_seq_ = -1;

  JointArray last_cmd_{};
  std::map<std::string, int64_t> rejects_;
};

}  // namespace hexapod::gait
