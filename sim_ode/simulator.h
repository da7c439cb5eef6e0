#pragma once

// The simulator core: the ODE model, eighteen servos, the sensors and the bookkeeping of
// ticks and statistics. Pure: no clock, no socket; time advances only through StepPeriod(),
// and every random number comes from generators seeded by SimConfig::seed. Two simulators
// built from the same description and config and fed the same commands produce bit-identical
// observations.
//
// Ticks. Tick n is the control period [n T, (n+1) T), T = 1 / gait.control_rate, made of
// PhysicsStepsPerControlPeriod() physics steps. Observation() describes the state at the
// start of the current tick (tick 0 = the start pose); ApplyCommand() sets the servo goals
// for it; StepPeriod() simulates it and moves to the next tick.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include "robot_model/description.h"
#include "servo_model/servo_model.h"
#include "sim_ode/sim_config.h"
#include "sim_ode/sim_model.h"

namespace hexapod::sim {

enum class StartPose { kHome, kRest };

/// Parses "home" or "rest"; throws ConfigError otherwise.
StartPose ParseStartPose(const std::string& name);

/// Where the body starts for joints `q` and heading `heading_rad`: on flat ground at
/// StandingHeight above the origin, level; on a slope tilted with it, the feet on it; then
/// raised until no sampled point of the robot (feet, link ends, the plate's underside) is
/// inside a box or a rough bump.
Pose StartBodyPose(const RobotDescription& robot, const PerJoint& q, double heading_rad,
                   const Terrain& terrain);

enum class CommandResult {
  kApplied,         // every goal within the limits
  kAppliedClamped,  // applied, some goals clamped onto the limits (by at most 1e-9 rad)
  kRejected,        // a NaN, an infinity or a joint beyond the description's limits
                    // (RobotDescription::CheckCommandedJoint): dropped whole, old goals held,
                    // as the servo driver does
};

struct JointReading {
  PerJoint position{};  // rad: the servo's encoder (4096 ticks/rev) plus configured noise
  PerJoint velocity{};  // rad/s
  PerJoint effort{};    // N m, torque the servo applies about its axis
};

struct ImuReading {
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  // m/s^2, specific force, body frame
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   // rad/s, body frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body to world (ENU)
  Eigen::Vector3d magnetic = Eigen::Vector3d::UnitY();              // unit field vector, body frame
  double compass_heading = 0;  // rad, heading of body +x from north, counter-clockwise +
};

struct GpsReading {
  bool fix = true;
  double latitude_deg = 0, longitude_deg = 0, altitude_m = 0;
  double horizontal_accuracy_m = 0;  // 1-sigma of the configured noise
  double speed_m_s = 0;              // over ground
};

struct Truth {
  Pose body;                                                   // world
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();   // m/s, world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s, world
  std::array<bool, kNumLegs> foot_contact{};                   // during the last physics step
  std::array<Eigen::Vector3d, kNumLegs> foot_force{};          // N, world, ground on foot
  std::array<Eigen::Vector3d, kNumLegs> foot_position{};       // m, foot centre, world
  /// m, how far each foot's surface has slid over the ground since its contact began, start
  /// to here (0 in the air): the slip, without the rolling of the ball foot.
  std::array<double, kNumLegs> foot_slip_m{};
};

/// Everything the simulator reports for one tick.
struct Observation {
  int64_t tick = 0;
  double time_s = 0;      // sim time = tick * period
  int64_t cmd_tick = -1;  // tick of the last applied command, -1 = none yet
  // Microseconds of sim time from applying command cmd_tick to this observation (the end
  // of the period): one period in lockstep, more when commands stop; -1 with no command.
  int64_t sample_offset_us = -1;
  JointReading joints;
  ImuReading imu;
  std::optional<GpsReading> gps;  // present on the ticks a fix is due
  Truth truth;
};

struct CommandCounters {
  int64_t applied = 0;
  int64_t clamped_commands = 0;  // commands with at least one clamped goal
  int64_t clamped_joints = 0;    // joint goals clamped, summed
  int64_t rejected_non_finite = 0;
  int64_t rejected_outside_limits = 0;  // a finite joint beyond the description's limits
};

/// Run statistics (the summary printed at exit).
struct Statistics {
  double sim_time_s = 0;
  int64_t ticks = 0;
  double distance_m = 0;  // path length of the body centre on the ground plane
  Eigen::Vector2d displacement_m = Eigen::Vector2d::Zero();  // from the start, world xy
  double heading_change_rad = 0;                             // accumulated yaw, + counter-clockwise
  double max_tilt_rad = 0;                          // largest angle between body +z and world +z
  double min_height_m = 0, max_height_m = 0;        // body centre height
  std::array<double, kNumLegs> contact_fraction{};  // of physics steps with the foot down
  std::array<int64_t, kNumLegs> touchdowns{};       // air -> ground transitions
  int64_t non_foot_contact_steps = 0;               // physics steps in which body or a link touched
  int64_t body_contact_steps = 0;                   // ... in which the body plate touched
  int64_t physics_steps = 0;
};

class Simulator {
 public:
  /// On `terrain` (default: the plane z = 0) the robot starts above the world origin with its
  /// body parallel to the base ground (the slope), raised until no foot is inside a box or the
  /// rough ground (StartBodyPose).
  Simulator(const RobotDescription& robot, const SimConfig& config,
            StartPose start = StartPose::kHome, const Terrain& terrain = {});
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Sets the servo goals for the current tick on. A non-finite angle rejects the whole
  /// command (the previous goals stay); goals outside the limits are clamped and counted.
  CommandResult ApplyCommand(const JointCommand& cmd);

  /// Simulates the current tick (N physics steps) and moves to the next.
  void StepPeriod();

  /// From now on the three servos of `leg` (0-based) have lost torque, like dead servos:
  /// only the torque-off holding friction is left, whatever is commanded.
  void FailLeg(int leg);
  bool leg_failed(int leg) const { return leg_failed_[leg]; }

  /// The state at the start of the current tick (computed once per tick).
  const Observation& observation() const { return observation_; }
  int64_t tick() const { return tick_; }
  double time_s() const;
  double period_s() const { return period_s_; }
  double physics_step_s() const { return period_s_ / steps_per_period_; }
  int steps_per_period() const { return steps_per_period_; }
  const RobotDescription& robot() const { return robot_; }
  const CommandCounters& counters() const { return counters_; }
  const Statistics& statistics() const { return stats_; }
  const PerJoint& goals() const { return goal_; }
  const PerJoint& start_pose() const { return start_q_; }
  const Terrain& terrain() const { return terrain_; }

  /// The ODE model, for tests (e.g. holding the body fixed).
  OdeModel& model() { return *model_; }
  const OdeModel& model() const { return *model_; }

 private:
  void PhysicsStep();
  void Observe(const Eigen::Vector3d& mean_accel_world);

  RobotDescription robot_;
  SimConfig config_;
  Terrain terrain_;
  std::array<servo_model::Params, 3> servo_{};
  std::array<servo_model::State, kNumJoints> servo_state_{};
  double period_s_ = 0;
  int steps_per_period_ = 1;
  int gps_every_ticks_ = 1;
  PerJoint start_q_{};
  PerJoint goal_{};
  bool torque_enable_ = true;
  std::array<bool, kNumLegs> leg_failed_{};
  int64_t tick_ = 0;
  int64_t cmd_tick_ = -1;
  int64_t cmd_applied_tick_ = 0;  // tick_ when command cmd_tick_ was applied
  std::unique_ptr<OdeModel> model_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::Vector3d start_position_ = Eigen::Vector3d::Zero();
  double last_yaw_ = 0;
  std::array<bool, kNumLegs> was_in_contact_{};
  std::array<Eigen::Vector3d, kNumLegs> slip_m_;  // this contact's slide so far, world, m
  std::array<int64_t, kNumLegs> contact_steps_{};
  Observation observation_;
  CommandCounters counters_;
  Statistics stats_;
};

}  // namespace hexapod::sim
