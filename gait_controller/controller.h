#pragma once

// The gait controller's core: the single entry point the process (hexapod-gait), the
// simulator's in-process walking tests, the offline tool and log replay all use.
//
//   Controller c(robot, ControllerConfig::FromDescription(robot));
//   c.OnTeleop(FromLcm(cmd));          // any number of inputs between ticks, in arrival order
//   c.OnJointState(FromLcm(state));
//   joint_cmd_t out = ToLcm(c.Tick(tick, utime));   // once per control period
//   gait_status_t s = ToLcm(c.Status());            // the state after that tick
//
// Pure: no clock, no socket, no global state, and no bus message: its inputs and outputs are
// its own structs (controller_io.h); controller_lcm.h translates them. Every decision depends
// only on the input contents, their order relative to Tick() calls, and the tick numbers
// passed in, so feeding the same inputs in the same order reproduces every output bit for bit.
//
// Safety: teleop commands are validated and counted per reason; one driver at a
// time (the first sender holds a lock until MODE_RELEASE or the deadman timeout); the
// deadman stops walking (swinging legs come down, body frozen) when no new teleop seq
// arrives for deadman_ticks, and motion resumes only after a neutral command; an e-stop from
// any sender holds the last pose with torque_enable = false until MODE_RESET from the lock
// holder; no commanded angle is ever non-finite, outside the limits, or more than the servo's
// one-tick travel (RobotDescription::MaxJointStepRad) from the previous command. The checks
// of each input are in input_guard.h.

#include <cstdint>
#include <map>
#include <string>

#include "gait_controller/body_levelling.h"
#include "gait_controller/contact_estimator.h"
#include "gait_controller/controller_config.h"
#include "gait_controller/controller_io.h"
#include "gait_controller/gait_core.h"
#include "gait_controller/input_guard.h"
#include "gait_controller/leg_monitor.h"
#include "robot_model/description.h"

namespace hexapod::gait {

class Controller {
 public:
  Controller(const RobotDescription& robot, const ControllerConfig& config);

  /// A teleop command: checked (input_guard.h), then accepted or counted as rejected.
  void OnTeleop(const TeleopInput& m);
  /// A joint measurement (simulator or servo driver).
  void OnJointState(const JointMeasurement& m);
  /// An IMU sample: checked and counted; its attitude levels the body (body_levelling.h).
  void OnImu(const ImuMeasurement& m);
  /// Counts a rejected input the shell saw (e.g. "teleop_malformed": it did not decode).
  void CountReject(const std::string& reason);
  /// A joint command heard on the bus, by its controller's id: another controller's is a
  /// conflict (the backends follow only one), reported in the status.
  void OnJointCommandHeard(int64_t controller_id);

  /// One control tick. `tick` increases by one per call (the caller's clock), `utime` goes
  /// into the outputs (wall or sim time, microseconds), `state_tick` is the tick of the
  /// simulator state that triggered this tick in lockstep, else -1. Before started() it
  /// returns the pose it would start from; the shell should not publish it.
  JointTargets Tick(int64_t tick, int64_t utime, int64_t state_tick = -1);
  /// The state after the last Tick().
  ControllerStatus Status() const;

  bool started() const { return started_; }
  bool estop() const { return estop_; }
  bool deadman() const { return deadman_; }
  const std::string& active_sender() const { return holder_; }
  const GaitCore& core() const { return core_; }
  const ControllerConfig& config() const { return config_; }
  const std::map<std::string, int64_t>& rejects() const { return rejects_; }
  const LegMonitor& legs() const { return legs_; }
  int64_t reject_total() const;

 private:
  void Start(const LegJointArray& q);
  static MotionCommand MotionOf(const TeleopInput& m);
  void ReleaseLock();
  void UpdateLockAndDeadman(int64_t tick);
  void ResumeAfterReset(int64_t tick);
  void StepCore(int64_t tick);
  void GuardOutput(JointTargets* out);
  void WatchLegs(int64_t tick);
  void Level(int64_t tick);

  RobotDescription robot_;
  ControllerConfig config_;
  GaitCore core_;
  double max_step_rad_;

  bool started_ = false;
  int64_t first_tick_ = -1, last_tick_ = -1, last_utime_ = 0;

  // Driver lock and the command in force.
  std::string holder_;
  SequenceTracker holder_seq_;
  bool have_command_ = false;
  TeleopInput active_{};    // last accepted command of the holder
  TeleopInput recorded_{};  // last accepted teleop message (named in the joint targets)
  bool have_recorded_ = false;
  bool new_teleop_ = false;     // accepted since the last tick
  int64_t teleop_tick_ = 0;     // tick at which the last new seq was seen
  bool armed_ = false;          // a neutral command has been seen since the lock/deadman
  bool deadman_ = true;         // no live teleop command: hold still
  bool deadman_fired_ = false;  // the timeout cut a command stream (published as `deadman`)
  bool released_ = false;
  std::string reason_;

  bool estop_ = false;
  std::string estop_by_;
  bool reset_requested_ = false;

  // Measured joints: the latest from any source (start-up, e-stop resume), and per source
  // for touch-down confirmation, which prefers the hardware when both run (twin).
  bool have_state_ = false;
  LegJointArray measured_{};
  int64_t state_seen_tick_ = -1;
  struct SourceState {
    LegJointArray q{};
    int64_t seen_tick = -1;  // controller tick at which it arrived (-1: never)
    SequenceTracker seq;
    bool FreshAt(int64_t tick) const { return Recent(seen_tick, tick); }
    bool ObservedAt(int64_t tick) const { return Recent(observed_tick, tick); }
    // Arrived at `arrival` (-1: never) and at most two ticks before `tick`.
    static bool Recent(int64_t arrival, int64_t tick) {
      return arrival >= 0 && tick - arrival <= 2;
    }
    // The latest state, complete or not, for lost-leg detection.
    std::array<double, kNumJoints> position{};
    std::array<bool, kNumJoints> valid{};
    int64_t observed_tick = -1;  // controller tick at which it arrived (-1: never)
    int64_t observed_seq = -1;   // its seq; the monitor sees each state once
    int64_t monitored_seq = -1;
  };
  SourceState hw_, sim_;
  SequenceTracker imu_seq_;
  RollPitch imu_attitude_{};
  int64_t imu_seen_tick_ = -1;  // controller tick at which the last good sample arrived
  bool imu_new_ = false;        // a good sample arrived since the last levelling step
  BodyLeveller leveller_;
  ContactEstimator contacts_;  // feet on the ground, from the joint loads

  LegJointArray last_cmd_{};
  LegMonitor legs_;
  bool legs_reset_requested_ = false;
  std::map<std::string, int64_t> rejects_;
  int64_t other_controller_id_ = 0;
  int64_t other_controller_commands_ = 0;
};

}  // namespace hexapod::gait
