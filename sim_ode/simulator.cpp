#include "sim_ode/simulator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "robot_model/attitude.h"

namespace hexapod::sim {
namespace {

constexpr double kGravity = 9.81;           // m/s^2, as in the ODE world
constexpr double kEarthRadius = 6378137.0;  // m, WGS84 equatorial (local flat-earth GPS)
constexpr double kPi = std::numbers::pi;

}  // namespace

StartPose ParseStartPose(const std::string& name) {
  if (name == "home") return StartPose::kHome;
  if (name == "rest") return StartPose::kRest;
  throw ConfigError("start pose must be \"home\" or \"rest\", got \"" + name + "\"");
}

Pose StartBodyPose(const RobotDescription& robot, const PerJoint& q, double heading_rad,
                   const Terrain& terrain) {
  const double height = StandingHeight(robot, q);
  const Eigen::Quaterniond heading(Eigen::AngleAxisd(heading_rad, Eigen::Vector3d::UnitZ()));
  Pose body;
  if (terrain.flat()) {
    body.position = Eigen::Vector3d(0, 0, height);
    body.orientation = heading;
    return body;
  }
  const Eigen::Vector3d normal = BaseNormal(terrain);
  body.orientation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), normal) * heading;
  body.position = normal * height;  // the base plane passes through the origin
  // On the base plane; then lifted until no sampled point of the robot is inside the
  // terrain: the foot spheres, the ends of every link capsule, the body plate's underside
  // (centre and rim). Each point with its clearance, the radius of the geom round it.
  std::vector<std::pair<Eigen::Vector3d, double>> points;  // centre frame, radius
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const JointVector ql(q[JointIndex(leg, 0)], q[JointIndex(leg, 1)], q[JointIndex(leg, 2)]);
    const internal::LegGeometry g = internal::ComputeLegGeometry(robot, leg, ql);
    points.emplace_back(g.foot, robot.foot_radius_m);
    points.emplace_back(g.anchor[0], robot.coxa.radius_m);
    points.emplace_back(g.anchor[1], robot.femur.radius_m);
    points.emplace_back(g.anchor[2], robot.tibia.radius_m);
    points.emplace_back(g.bend, robot.tibia.radius_m);
  }
  constexpr int kRim = 24;
  const double under = -robot.body_thickness_m / 2;
  points.emplace_back(Eigen::Vector3d(0, 0, under), 0.0);
  for (int k = 0; k < kRim; ++k) {
    const double a = 2 * kPi * k / kRim;
    points.emplace_back(Eigen::Vector3d(robot.body_radius_m * std::cos(a),
                                        robot.body_radius_m * std::sin(a), under),
                        0.0);
  }
  double lift = 0;
  for (const auto& [local, radius] : points) {
    const Eigen::Vector3d p = body.position + body.orientation * local;
    lift = std::max(lift, TerrainHeight(terrain, p.x(), p.y()) - (p.z() - radius));
  }
  body.position.z() += lift;
  return body;
}

Simulator::Simulator(const RobotDescription& robot, const SimConfig& config, StartPose start,
                     const Terrain& terrain)
    : robot_(robot), config_(config), terrain_(terrain), rng_(config.seed) {
  for (int j = 0; j < 3; ++j) servo_[j] = servo_model::Params::FromDescription(robot, j);
  slip_m_.fill(Eigen::Vector3d::Zero());
  period_s_ = 1.0 / robot.gait.control_rate_hz;
  steps_per_period_ = PhysicsStepsPerControlPeriod(robot, config);
  gps_every_ticks_ =
      std::max(1, static_cast<int>(std::lround(robot.gait.control_rate_hz / config.gps_rate_hz)));

  start_q_ = UniformPose(start == StartPose::kHome ? robot.home_rad : robot.rest_rad);
  for (int i = 0; i < kNumJoints; ++i) {
    goal_[i] = servo_model::Goal(start_q_[i], servo_[i % 3], nullptr);
    servo_state_[i] = servo_model::AtRest(start_q_[i]);
  }

  const Pose body = StartBodyPose(robot, start_q_, config.start_heading_rad, terrain);
  start_position_ = body.position;
  model_ = std::make_unique<OdeModel>(robot, config, body, start_q_, terrain);

  last_yaw_ = RollPitchYaw(body.orientation)[2];
  stats_.min_height_m = stats_.max_height_m = body.position.z();
  Observe(Eigen::Vector3d::Zero());
}

Simulator::~Simulator() = default;

double Simulator::time_s() const { return static_cast<double>(tick_) * period_s_; }

CommandResult Simulator::ApplyCommand(const JointCommand& cmd) {
  for (int i = 0; i < kNumJoints; ++i) {
    switch (robot_.CheckCommandedJoint(i, cmd.position[i])) {
      case RobotDescription::CommandedJoint::kOk:
        continue;
      case RobotDescription::CommandedJoint::kNonFinite:
        ++counters_.rejected_non_finite;
        return CommandResult::kRejected;
      default:
        ++counters_.rejected_outside_limits;
        return CommandResult::kRejected;
    }
  }
  int clamped = 0;
  for (int i = 0; i < kNumJoints; ++i) {
    bool c = false;
    goal_[i] = servo_model::Goal(cmd.position[i], servo_[i % 3], &c);
    clamped += c ? 1 : 0;
  }
  torque_enable_ = cmd.torque_enable;
  cmd_tick_ = cmd.tick;
  cmd_applied_tick_ = tick_;
  ++counters_.applied;
  counters_.clamped_joints += clamped;
  if (clamped > 0) ++counters_.clamped_commands;
  return clamped > 0 ? CommandResult::kAppliedClamped : CommandResult::kApplied;
}

void Simulator::FailLeg(int leg) { leg_failed_.at(leg) = true; }

void Simulator::PhysicsStep() {
  OdeModel& m = *model_;
  const double dt = physics_step_s();
  for (int i = 0; i < kNumJoints; ++i) {
    const servo_model::Params& s = servo_[i % 3];
    servo_model::State& state = servo_state_[i];
    const double angle = m.JointAngle(i);
    if (torque_enable_ && !leg_failed_[i / kJointsPerLeg]) {
      // The servo's position loop runs the step from the hinge's angle (the load the motor
      // held last step moves it between its samples); its mean duty then drives the hinge
      // through the motor's torque-speed line, which ODE solves with this step's load.
      state.output_rad = angle;
      servo_model::Step(s, goal_[i], -m.JointTorque(i), dt, &state);
      m.SetMotor(i, servo_model::NoLoadSpeed(s, state.mean_duty), s.stall_torque_nm,
                 servo_model::Softness(s));
    } else {
      state = servo_model::AtRest(angle);
      m.SetMotor(i, 0.0, config_.torque_off_friction_nm);
    }
  }
  m.Step(dt);
  ++stats_.physics_steps;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const bool down = m.Foot(leg).in_contact;
    if (down) ++contact_steps_[leg];
    if (down && !was_in_contact_[leg]) ++stats_.touchdowns[leg];
    slip_m_[leg] = down ? Eigen::Vector3d(slip_m_[leg] + m.Foot(leg).slip_velocity * dt)
                        : Eigen::Vector3d::Zero();
    was_in_contact_[leg] = down;
  }
  if (m.NonFootContact()) ++stats_.non_foot_contact_steps;
  if (m.BodyContact()) ++stats_.body_contact_steps;
}

void Simulator::StepPeriod() {
  const Eigen::Vector3d v0 = model_->BodyLinearVelocity();
  const Eigen::Vector3d p0 = model_->BodyPose().position;
  for (int s = 0; s < steps_per_period_; ++s) PhysicsStep();
  ++tick_;

  const Pose pose = model_->BodyPose();
  stats_.ticks = tick_;
  stats_.sim_time_s = time_s();
  stats_.distance_m += (pose.position - p0).head<2>().norm();
  stats_.displacement_m = (pose.position - start_position_).head<2>();
  const double yaw = RollPitchYaw(pose.orientation)[2];
  stats_.heading_change_rad += std::remainder(yaw - last_yaw_, 2 * kPi);
  last_yaw_ = yaw;
  stats_.max_tilt_rad = std::max(stats_.max_tilt_rad, Tilt(pose.orientation));
  stats_.min_height_m = std::min(stats_.min_height_m, pose.position.z());
  stats_.max_height_m = std::max(stats_.max_height_m, pose.position.z());
  for (int leg = 0; leg < kNumLegs; ++leg)
    stats_.contact_fraction[leg] =
        static_cast<double>(contact_steps_[leg]) / static_cast<double>(stats_.physics_steps);

  // The accelerometer reports the mean over the period (its anti-alias filter), which also
  // smooths the step-to-step contact impulses.
  Observe((model_->BodyLinearVelocity() - v0) / period_s_);
}

void Simulator::Observe(const Eigen::Vector3d& mean_accel_world) {
  const OdeModel& m = *model_;
  Observation& o = observation_;
  auto noisy = [this](const NoiseModel& n, double truth) {
    return truth + n.bias + n.noise * normal_(rng_);
  };
  auto noisy3 = [&](const NoiseModel& n, const Eigen::Vector3d& v) {
    const double x = noisy(n, v.x()), y = noisy(n, v.y()), z = noisy(n, v.z());
    return Eigen::Vector3d(x, y, z);
  };

  o.tick = tick_;
  o.time_s = time_s();
  o.cmd_tick = cmd_tick_;
  o.sample_offset_us =
      cmd_tick_ < 0 ? -1 : std::llround((tick_ - cmd_applied_tick_) * period_s_ * 1e6);

  // Truth.
  Truth& t = o.truth;
  t.body = m.BodyPose();
  t.linear_velocity = m.BodyLinearVelocity();
  t.angular_velocity = m.BodyAngularVelocity();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    t.foot_contact[leg] = m.Foot(leg).in_contact;
    t.foot_force[leg] = m.Foot(leg).force;
    t.foot_position[leg] = m.FootCentre(leg);
    t.foot_slip_m[leg] = slip_m_[leg].norm();
  }

  // Servos: encoder ticks, as the real servo reports them.
  for (int i = 0; i < kNumJoints; ++i) {
    const servo_model::Params& s = servo_[i % 3];
    o.joints.position[i] = servo_model::QuantiseToTicks(
        noisy(config_.joint_position, m.JointAngle(i)), s.ResolutionRad());
    o.joints.velocity[i] = noisy(config_.joint_velocity, m.JointRate(i));
    // Effort as the servo reports it: Present Load, 0.1 % of the stall torque.
    o.joints.effort[i] =
        noisy(config_.joint_effort,
              servo_model::LoadToNm(s, servo_model::PresentLoad(s, m.JointTorque(i))));
  }

  // IMU at the body centre.
  const Eigen::Matrix3d world_from_body = t.body.orientation.toRotationMatrix();
  const Eigen::Matrix3d body_from_world = world_from_body.transpose();
  ImuReading& imu = o.imu;
  imu.accel =
      noisy3(config_.accel, body_from_world * (mean_accel_world + Eigen::Vector3d(0, 0, kGravity)));
  imu.gyro = noisy3(config_.gyro, body_from_world * t.angular_velocity);
  const Eigen::Vector3d tilt_err = noisy3(config_.orientation, Eigen::Vector3d::Zero());
  Eigen::Quaterniond err = Eigen::Quaterniond::Identity();
  if (tilt_err.norm() > 0)
    err = Eigen::Quaterniond(Eigen::AngleAxisd(tilt_err.norm(), tilt_err.normalized()));
  imu.orientation = (t.body.orientation * err).normalized();
  // World frame is ENU: north = +y; the field dips below the horizon by the inclination.
  const double inc = config_.magnetic_inclination_rad;
  const Eigen::Vector3d field_world(0, std::cos(inc), -std::sin(inc));
  const Eigen::Vector3d mag = noisy3(config_.compass, body_from_world * field_world);
  imu.magnetic = mag.norm() > 0 ? Eigen::Vector3d(mag.normalized())
                                : Eigen::Vector3d(body_from_world * field_world);
  imu.compass_heading = std::remainder(
      noisy(config_.compass, RollPitchYaw(t.body.orientation)[2] - kPi / 2), 2 * kPi);

  // GPS on its own, slower schedule.
  if (tick_ % gps_every_ticks_ == 0) {
    GpsReading g;
    const Eigen::Vector3d p = t.body.position;
    const double east = noisy(config_.gps_horizontal, p.x());
    const double north = noisy(config_.gps_horizontal, p.y());
    const double up = noisy(config_.gps_vertical, p.z());
    const double lat0 = config_.origin_latitude_deg * kPi / 180;
    g.latitude_deg = config_.origin_latitude_deg + north / kEarthRadius * 180 / kPi;
    g.longitude_deg =
        config_.origin_longitude_deg + east / (kEarthRadius * std::cos(lat0)) * 180 / kPi;
    g.altitude_m = config_.origin_altitude_m + up;
    g.horizontal_accuracy_m = config_.gps_horizontal.noise;
    g.speed_m_s = t.linear_velocity.head<2>().norm();
    o.gps = g;
  } else {
    o.gps.reset();
  }
}

}  // namespace hexapod::sim
