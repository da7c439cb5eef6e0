// Tests sim_ode/simulator.cpp: standing still, servos (limits, clamping, quantisation, speed,
// torque), sensors, determinism, and the body manipulations of the paper's Figs. 5-7 driven
// by closed-form inverse kinematics with the feet fixed on the ground.

#include "sim_ode/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "robot_model/kinematics.h"

namespace hexapod::sim {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return d;
}

const SimConfig& Config() {
  static const SimConfig c = LoadSimConfig(DefaultSimConfigPath());
  return c;
}

int64_t Ticks(const Simulator& sim, double seconds) {
  return std::llround(seconds / sim.period_s());
}

double MaxFootSlip(const Observation& now, const Observation& start) {
  double slip = 0;
  for (int leg = 0; leg < kNumLegs; ++leg)
    slip = std::max(
        slip, (now.truth.foot_position[leg] - start.truth.foot_position[leg]).head<2>().norm());
  return slip;
}

TEST(SimulatorTest, StartsStandingInTheHomePose) {
  Simulator sim(Robot(), Config());
  const Observation& o = sim.observation();
  EXPECT_EQ(o.tick, 0);
  EXPECT_EQ(o.cmd_tick, -1);
  EXPECT_EQ(o.sample_offset_us, -1);
  EXPECT_NEAR(o.truth.body.position.z(), StandingHeight(Robot(), UniformPose(Robot().home_rad)),
              1e-12);
  for (int leg = 0; leg < kNumLegs; ++leg)
    EXPECT_NEAR(o.truth.foot_position[leg].z(), Robot().foot_radius_m, 1e-9);
  for (int i = 0; i < kNumJoints; ++i)
    EXPECT_NEAR(o.joints.position[i], Robot().home_rad[i % 3], 1e-3);
  EXPECT_EQ(sim.steps_per_period(),
            std::lround(Config().physics_rate_hz / Robot().gait.control_rate_hz));
}

TEST(SimulatorTest, StandsStillForTenSeconds) {
  // Standing 10 s of sim time keeps the body height within 2 mm (it settles as the
  // servos give under the weight: their finite position gain) and does not slide.
  // No command at all: the servos hold the start pose.
  Simulator sim(Robot(), Config());
  const Observation start = sim.observation();
  const double h0 = start.truth.body.position.z();
  double worst_height = 0, worst_slip = 0, worst_drift = 0;
  for (int64_t k = 0; k < Ticks(sim, 10.0); ++k) {
    sim.StepPeriod();
    const Observation& o = sim.observation();
    worst_height = std::max(worst_height, std::abs(o.truth.body.position.z() - h0));
    worst_slip = std::max(worst_slip, MaxFootSlip(o, start));
    worst_drift =
        std::max(worst_drift, (o.truth.body.position - start.truth.body.position).head<2>().norm());
    for (int leg = 0; leg < kNumLegs; ++leg)
      ASSERT_TRUE(o.truth.foot_contact[leg]) << "leg " << leg + 1;
  }
  EXPECT_LT(worst_height, 2e-3);
  EXPECT_LT(worst_slip, 1e-4);  // "does not slide": well under a tenth of a millimetre
  EXPECT_LT(worst_drift, 1e-4);
  EXPECT_NEAR(sim.time_s(), 10.0, 1e-9);
  EXPECT_LT(sim.statistics().max_tilt_rad, 1e-3);
  EXPECT_EQ(sim.statistics().non_foot_contact_steps, 0);
  // The feet carry the robot's weight.
  double fz = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) fz += sim.observation().truth.foot_force[leg].z();
  EXPECT_NEAR(fz, Robot().TotalMassKg() * 9.81, 0.02 * Robot().TotalMassKg() * 9.81);
}

TEST(SimulatorTest, StartsFromRestWithTheBodyOnTheGround) {
  Simulator sim(Robot(), Config(), StartPose::kRest);
  const double h0 = StandingHeight(Robot(), UniformPose(Robot().rest_rad));
  EXPECT_NEAR(sim.observation().truth.body.position.z(), h0, 1e-12);
  for (int64_t k = 0; k < Ticks(sim, 1.0); ++k) sim.StepPeriod();
  EXPECT_NEAR(sim.observation().truth.body.position.z(), h0, 1e-3);
  EXPECT_GT(sim.statistics().non_foot_contact_steps, 0);  // resting on the body, not the feet
}

TEST(SimulatorTest, CountsTheBodyPlateTouchingApartFromTheLinks) {
  // A pillar under the body, higher than the standing body: the robot starts on it (raised
  // until nothing is inside the terrain) and the plate rests there, its feet in the air.
  Terrain pillar;
  pillar.boxes.push_back({Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d(0.08, 0.08, 0.2), 0});
  Simulator sim(Robot(), Config(), StartPose::kHome, pillar);
  for (int64_t k = 0; k < Ticks(sim, 0.5); ++k) sim.StepPeriod();
  EXPECT_GT(sim.statistics().body_contact_steps, 0);
  EXPECT_GE(sim.statistics().non_foot_contact_steps, sim.statistics().body_contact_steps);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_FALSE(sim.observation().truth.foot_contact[leg]);
  // Standing on the floor, neither.
  Simulator standing(Robot(), Config());
  for (int64_t k = 0; k < Ticks(standing, 0.5); ++k) standing.StepPeriod();
  EXPECT_EQ(standing.statistics().body_contact_steps, 0);
}

TEST(SimulatorTest, RejectsNonFiniteAndOutOfRangeCommandsAsTheServoDriverDoes) {
  Simulator sim(Robot(), Config());
  const PerJoint before = sim.goals();
  JointCommand cmd;
  cmd.tick = 5;
  cmd.position = UniformPose(Robot().home_rad);
  cmd.position[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(sim.ApplyCommand(cmd), CommandResult::kRejected);
  cmd.position[4] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(sim.ApplyCommand(cmd), CommandResult::kRejected);
  EXPECT_EQ(sim.goals(), before);
  EXPECT_EQ(sim.counters().rejected_non_finite, 2);
  EXPECT_EQ(sim.counters().applied, 0);

  cmd.position = UniformPose(Robot().home_rad);
  cmd.position[0] = 5.0;  // far beyond the hip's max: not the controller's command
  EXPECT_EQ(sim.ApplyCommand(cmd), CommandResult::kRejected);
  EXPECT_EQ(sim.goals(), before);
  EXPECT_EQ(sim.counters().rejected_outside_limits, 1);

  // On a limit, and past it by rounding only: applied, the goal stepped onto a tick inside.
  cmd.position[0] = Robot().joint_max_rad[0] + 5e-10;
  cmd.position[17] = Robot().joint_min_rad[2];
  EXPECT_EQ(sim.ApplyCommand(cmd), CommandResult::kAppliedClamped);
  EXPECT_LE(sim.goals()[0], Robot().joint_max_rad[0]);
  EXPECT_GT(sim.goals()[0], Robot().joint_max_rad[0] - Robot().servo.ResolutionRad());
  EXPECT_GE(sim.goals()[17], Robot().joint_min_rad[2]);
  EXPECT_EQ(sim.counters().clamped_joints, 1);
  EXPECT_EQ(sim.counters().clamped_commands, 1);
  EXPECT_EQ(sim.counters().applied, 1);
  sim.StepPeriod();
  EXPECT_EQ(sim.observation().cmd_tick, 5);
  // Sampled at the end of the period that followed the command, then one period later.
  const int64_t period_us = std::llround(sim.period_s() * 1e6);
  EXPECT_EQ(sim.observation().sample_offset_us, period_us);
  sim.StepPeriod();
  EXPECT_EQ(sim.observation().sample_offset_us, 2 * period_us);
}

TEST(SimulatorTest, GoalsAreWholeEncoderTicks) {
  Simulator sim(Robot(), Config());
  JointCommand cmd;
  cmd.position = UniformPose(Robot().home_rad);
  cmd.position[1] += 0.3e-3;  // a fifth of a tick
  sim.ApplyCommand(cmd);
  const double res = Robot().servo.ResolutionRad();
  for (double g : sim.goals()) EXPECT_NEAR(std::remainder(g, res), 0.0, 1e-12);
  EXPECT_NEAR(sim.goals()[1], servo_model::QuantiseToTicks(Robot().home_rad[1], res),
              1e-12);  // rounded away
}

TEST(SimulatorTest, ServosRespectTheSpeedLimit) {
  // Body held in the air; a large step command: no joint moves faster than the no-load speed
  // (2% for the one physics step of overshoot a velocity motor may show).
  Simulator sim(Robot(), Config());
  sim.model().SetBodyFixed(true);
  Pose up = sim.model().BodyPose();
  up.position.z() += 0.2;
  sim.model().Teleport(up, sim.start_pose());
  JointCommand cmd;
  cmd.position = UniformPose({0.6, 1.2, 0.8});
  sim.ApplyCommand(cmd);
  double fastest = 0;
  for (int64_t k = 0; k < Ticks(sim, 0.3); ++k) {
    sim.StepPeriod();
    for (double v : sim.observation().joints.velocity) fastest = std::max(fastest, std::abs(v));
  }
  EXPECT_LE(fastest, Robot().servo.no_load_speed_rad_s * 1.02);
  EXPECT_GT(fastest, Robot().servo.no_load_speed_rad_s * 0.9);  // and they do run at it
  for (int64_t k = 0; k < Ticks(sim, 1.0); ++k) sim.StepPeriod();
  // At the goal, less the sag the leg's own weight (under 0.07 N m) gives at the servo's
  // finite position gain: 885 / (1.4 N m * 1600 / 128) = 51 pulses = 0.08 rad per N m.
  for (int i = 0; i < kNumJoints; ++i)
    EXPECT_NEAR(sim.observation().joints.position[i], sim.goals()[i], 0.015);
}

TEST(SimulatorTest, HipStepIsTheServoModelsStep) {
  // The hips turn about the vertical: held in the air they carry no load, and the simulated
  // servo answers a step as servo_model::Step does unloaded (the emulator's servos), but for
  // the lag of the leg's inertia.
  Simulator sim(Robot(), Config());
  sim.model().SetBodyFixed(true);
  Pose up = sim.model().BodyPose();
  up.position.z() += 0.2;
  sim.model().Teleport(up, sim.start_pose());
  JointCommand cmd;
  cmd.position = sim.start_pose();
  cmd.position[JointIndex(0, 0)] = 0.4;
  sim.ApplyCommand(cmd);
  const servo_model::Params p = servo_model::Params::FromDescription(Robot(), 0);
  servo_model::State alone = servo_model::AtRest(sim.start_pose()[JointIndex(0, 0)]);
  double largest = 0;
  for (int64_t k = 0; k < Ticks(sim, 0.5); ++k) {
    sim.StepPeriod();
    servo_model::Step(p, sim.goals()[JointIndex(0, 0)], 0.0, sim.period_s(), &alone);
    largest = std::max(
        largest, std::abs(sim.observation().joints.position[JointIndex(0, 0)] - alone.output_rad));
  }
  EXPECT_LT(largest, 0.03);  // 0.4 rad step at 5.97 rad/s; the leg's inertia lags it ~10 ms
  EXPECT_NEAR(sim.observation().joints.position[JointIndex(0, 0)], alone.output_rad, 0.003);
}

TEST(SimulatorTest, ServosGoLimpWithTorqueOff) {
  // Torque off (e-stop): only the holding friction is left and the robot collapses until its
  // joints reach their mechanical stops (from 0.126 m to about 0.065 m).
  Simulator sim(Robot(), Config());
  const double h0 = sim.observation().truth.body.position.z();
  JointCommand cmd;
  cmd.position = UniformPose(Robot().home_rad);
  cmd.torque_enable = false;
  sim.ApplyCommand(cmd);
  for (int64_t k = 0; k < Ticks(sim, 3.0); ++k) sim.StepPeriod();
  EXPECT_LT(sim.observation().truth.body.position.z(), h0 - 0.04);
  // Torque back on: it stands up again, lower than the rigid legs would (14 mm): the feet
  // spread on the floor while it lay there, and friction now holds them against the servos'
  // finite stiffness.
  cmd.torque_enable = true;
  sim.ApplyCommand(cmd);
  for (int64_t k = 0; k < Ticks(sim, 3.0); ++k) sim.StepPeriod();
  EXPECT_NEAR(sim.observation().truth.body.position.z(), StandingHeight(Robot(), cmd.position),
              0.02);
}

TEST(SimulatorTest, ServosRespectTheTorqueLimit) {
  // Asking every knee to press the body up far beyond reach saturates the servos: no effort
  // may exceed the stall torque.
  Simulator sim(Robot(), Config());
  JointCommand cmd;
  cmd.position = UniformPose({0.0, -1.2, -0.35});
  sim.ApplyCommand(cmd);
  double largest = 0;
  for (int64_t k = 0; k < Ticks(sim, 1.0); ++k) {
    sim.StepPeriod();
    for (double e : sim.observation().joints.effort) largest = std::max(largest, std::abs(e));
  }
  EXPECT_LE(largest, Robot().servo.stall_torque_nm * 1.001);
  EXPECT_GT(largest, Robot().servo.stall_torque_nm * 0.5);  // they press hard
  // (The motor's torque-speed line itself tops out at the stall torque, so the unbounded
  // solve of sim_model.cpp rarely needs redoing with the limits now.)
}

TEST(SimulatorTest, EffortBalancesTheFootForceAndTheLinkWeights) {
  // Standing still, each knee's torque balances the moments about its axis of the foot's
  // contact force and of the femur's and tibia's weight (2%: the servos' residual motion).
  Simulator sim(Robot(), Config());
  for (int64_t k = 0; k < Ticks(sim, 1.0); ++k) sim.StepPeriod();
  const Observation& o = sim.observation();
  const RobotKinematics kin(Robot());
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const JointVector q(Robot().home_rad[0], Robot().home_rad[1], Robot().home_rad[2]);
    const internal::LegGeometry g = internal::ComputeLegGeometry(Robot(), leg, q);
    const Pose b = o.truth.body;
    const Eigen::Vector3d knee = b.position + b.orientation * g.anchor[1];
    const Eigen::Vector3d axis = b.orientation * g.axis[1];
    const Eigen::Vector3d contact =
        o.truth.foot_position[leg] - Eigen::Vector3d(0, 0, Robot().foot_radius_m);
    double moment = (contact - knee).cross(o.truth.foot_force[leg]).dot(axis);
    const std::array<double, 2> mass = {Robot().femur.mass_kg, Robot().tibia.mass_kg};
    for (int link = 1; link <= 2; ++link) {
      const Eigen::Vector3d com = sim.model().LinkPose(leg, link).position;
      moment += (com - knee).cross(Eigen::Vector3d(0, 0, -9.81 * mass[link - 1])).dot(axis);
    }
    EXPECT_NEAR(o.joints.effort[JointIndex(leg, 1)], -moment, 0.02 * std::abs(moment))
        << "leg " << leg + 1;
  }
}

TEST(SimulatorTest, SensorsReadTheTruthAtRest) {
  SimConfig c = Config();
  Simulator sim(Robot(), c);
  for (int64_t k = 0; k < Ticks(sim, 1.0); ++k) sim.StepPeriod();
  // Averages over a second cancel the noise: accelerometer +g on z, gyro zero, heading from
  // the start heading (0 = facing east = -90 degrees from north).
  Eigen::Vector3d accel = Eigen::Vector3d::Zero(), gyro = Eigen::Vector3d::Zero();
  double heading = 0;
  int gps_fixes = 0;
  const int64_t n = Ticks(sim, 1.0);
  for (int64_t k = 0; k < n; ++k) {
    sim.StepPeriod();
    const Observation& o = sim.observation();
    accel += o.imu.accel / n;
    gyro += o.imu.gyro / n;
    heading += o.imu.compass_heading / n;
    if (o.gps) {
      ++gps_fixes;
      EXPECT_NEAR(o.gps->latitude_deg, c.origin_latitude_deg, 1e-5);  // ~1 m
      EXPECT_NEAR(o.gps->altitude_m, c.origin_altitude_m + o.truth.body.position.z(), 0.5);
    }
  }
  EXPECT_NEAR(accel.z(), 9.81, 0.05);
  EXPECT_NEAR(accel.head<2>().norm(), 0.0, 0.05);
  EXPECT_NEAR(gyro.norm(), 0.0, 0.01);
  EXPECT_NEAR(heading, -std::numbers::pi / 2, 0.02);
  EXPECT_NEAR(gps_fixes, c.gps_rate_hz, 1);
  EXPECT_NEAR(
      sim.observation().imu.orientation.angularDistance(sim.observation().truth.body.orientation),
      0.0, 0.02);
}

TEST(SimulatorTest, NoiseAndBiasComeFromTheConfig) {
  SimConfig quiet = Config();
  quiet.accel = {0.0, 0.0};
  quiet.gyro = {0.0, 0.5};  // a pure bias
  Simulator sim(Robot(), quiet);
  sim.StepPeriod();
  const Observation& o = sim.observation();
  const Eigen::Quaterniond q = o.truth.body.orientation;
  EXPECT_NEAR(o.imu.gyro.x(), (q.conjugate() * o.truth.angular_velocity).x() + 0.5, 1e-12);
  SimConfig noisy = Config();
  noisy.seed = Config().seed + 1;
  Simulator other(Robot(), noisy);
  Simulator same(Robot(), Config());
  other.StepPeriod();
  same.StepPeriod();
  Simulator reference(Robot(), Config());
  reference.StepPeriod();
  EXPECT_NE(other.observation().imu.accel, reference.observation().imu.accel);  // another seed
  EXPECT_EQ(same.observation().imu.accel, reference.observation().imu.accel);   // the same seed
  EXPECT_EQ(other.observation().truth.body.position, reference.observation().truth.body.position);
}

// A command sequence that keeps every joint moving: home plus seeded random wiggles.
std::vector<JointCommand> WiggleCommands(int n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::vector<JointCommand> cmds;
  for (int k = 0; k < n; ++k) {
    JointCommand c;
    c.tick = k;
    c.position = UniformPose(Robot().home_rad);
    for (double& p : c.position) p += u(rng);
    cmds.push_back(c);
  }
  return cmds;
}

TEST(SimulatorTest, SameInputsAndSeedGiveBitIdenticalOutputs) {
  const std::vector<JointCommand> cmds = WiggleCommands(150);
  auto run = [&](const SimConfig& config) {
    Simulator sim(Robot(), config);
    std::vector<Observation> out;
    for (const JointCommand& c : cmds) {
      sim.ApplyCommand(c);
      sim.StepPeriod();
      out.push_back(sim.observation());
    }
    return out;
  };
  for (Stepper stepper : {Stepper::kStep, Stepper::kQuickStep}) {
    SimConfig c = Config();
    c.stepper = stepper;
    const auto a = run(c);
    const auto b = run(c);
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(a[k].truth.body.position, b[k].truth.body.position) << "tick " << k;
      ASSERT_EQ(a[k].truth.body.orientation.coeffs(), b[k].truth.body.orientation.coeffs())
          << "tick " << k;
      ASSERT_EQ(a[k].truth.linear_velocity, b[k].truth.linear_velocity) << "tick " << k;
      for (int leg = 0; leg < kNumLegs; ++leg)
        ASSERT_EQ(a[k].truth.foot_force[leg], b[k].truth.foot_force[leg]);
      ASSERT_EQ(a[k].joints.position, b[k].joints.position);
      ASSERT_EQ(a[k].joints.effort, b[k].joints.effort);
      ASSERT_EQ(a[k].imu.accel, b[k].imu.accel);
      ASSERT_EQ(a[k].imu.magnetic, b[k].imu.magnetic);
    }
    // And the run did something: the body moved.
    EXPECT_GT((a.back().truth.body.position - a.front().truth.body.position).norm(), 1e-4);
  }
}

// ---------------------------------------------------------------------------------------
// Body manipulation (paper Figs. 5-7): the feet stay where they are on the ground while the
// body moves to a new pose. Joint targets come from the closed-form IK of each leg for the
// foot positions seen from the interpolated body pose.

struct BodyMove {
  const char* name;
  Eigen::Vector3d translation;  // m, in the start body frame
  Eigen::Vector3d rpy;          // rad: roll about x, pitch about y, yaw about z
};

Eigen::Quaterniond Rpy(const Eigen::Vector3d& rpy) {
  return Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
}

class BodyManipulationTest : public ::testing::TestWithParam<BodyMove> {};

TEST_P(BodyManipulationTest, FeetStayPlantedAndTheBodyMovesAsCommanded) {
  const BodyMove move = GetParam();
  Simulator sim(Robot(), Config());
  const RobotKinematics kin(Robot());
  const Observation start = sim.observation();
  const Pose body0 = start.truth.body;
  // Feet in the start body frame (the IK's frame when the body has not moved).
  std::array<Eigen::Vector3d, kNumLegs> feet_world;
  const PerJoint home = UniformPose(Robot().home_rad);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const JointVector q(home[JointIndex(leg, 0)], home[JointIndex(leg, 1)],
                        home[JointIndex(leg, 2)]);
    feet_world[leg] = body0.position + body0.orientation * kin.leg(leg).FootPosition(q);
  }
  const double move_s = 2.0, hold_s = 1.0;
  const int64_t move_ticks = Ticks(sim, move_s);
  double worst_slip = 0;
  for (int64_t k = 1; k <= move_ticks + Ticks(sim, hold_s); ++k) {
    // Smooth (cosine) interpolation from the start pose to the commanded one.
    const double s =
        k >= move_ticks ? 1.0 : 0.5 - 0.5 * std::cos(std::numbers::pi * k / move_ticks);
    const Eigen::Quaterniond rot = body0.orientation * Rpy(s * move.rpy);
    const Eigen::Vector3d pos = body0.position + body0.orientation * (s * move.translation);
    JointCommand cmd;
    cmd.tick = k;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const LegKinematics::IkResult ik =
          kin.leg(leg).InverseKinematics(rot.conjugate() * (feet_world[leg] - pos));
      ASSERT_TRUE(ik.reachable) << move.name << ": leg " << leg + 1 << " at s = " << s;
      for (int j = 0; j < 3; ++j) cmd.position[JointIndex(leg, j)] = ik.q[j];
    }
    ASSERT_EQ(sim.ApplyCommand(cmd), CommandResult::kApplied);
    sim.StepPeriod();
    const Observation& o = sim.observation();
    for (int leg = 0; leg < kNumLegs; ++leg)
      ASSERT_TRUE(o.truth.foot_contact[leg]) << move.name << " leg " << leg + 1 << " tick " << k;
    worst_slip = std::max(worst_slip, MaxFootSlip(o, start));
  }
  EXPECT_LT(worst_slip, 5e-3) << move.name;

  // The body's move, in the start body frame: within 10% of the command (and 1 mm / 0.01 rad
  // absolute for the components that were not commanded). Translations get the rolling of the
  // ball feet on top: the IK keeps the foot *centres* fixed, but a body rotation by theta
  // turns every tibia by theta, and a foot of radius r that does not slide rolls its centre
  // r * theta along the ground (4 mm for 0.2 rad and the 20 mm foot); the body goes with it.
  // Heights get 1 mm more: the servos' sag under the weight changes with the legs' pose.
  const Pose body1 = sim.observation().truth.body;
  const Eigen::Vector3d dp = body0.orientation.conjugate() * (body1.position - body0.position);
  const Eigen::Matrix3d dr = (body0.orientation.conjugate() * body1.orientation).toRotationMatrix();
  const Eigen::Vector3d rpy(std::atan2(dr(2, 1), dr(2, 2)), -std::asin(dr(2, 0)),
                            std::atan2(dr(1, 0), dr(0, 0)));
  const double rolling = Robot().foot_radius_m * move.rpy.head<2>().norm();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(dp[i], move.translation[i],
                std::max(1e-3, 0.1 * std::abs(move.translation[i])) + (i < 2 ? rolling : 1e-3))
        << move.name << " translation " << i;
    EXPECT_NEAR(rpy[i], move.rpy[i], std::max(0.01, 0.1 * std::abs(move.rpy[i])))
        << move.name << " rotation " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(
    PaperFigures, BodyManipulationTest,
    ::testing::Values(
        // Fig. 5: body up, body down, rotation counter-clockwise and clockwise.
        BodyMove{"up", {0, 0, 0.03}, {0, 0, 0}}, BodyMove{"down", {0, 0, -0.03}, {0, 0, 0}},
        BodyMove{"yaw_ccw", {0, 0, 0}, {0, 0, 0.3}}, BodyMove{"yaw_cw", {0, 0, 0}, {0, 0, -0.3}},
        // Fig. 6: tilt forward / backward (pitch), left / right (roll).
        BodyMove{"tilt_forward", {0, 0, 0}, {0, 0.2, 0}},
        BodyMove{"tilt_backward", {0, 0, 0}, {0, -0.2, 0}},
        BodyMove{"tilt_left", {0, 0, 0}, {-0.2, 0, 0}},
        BodyMove{"tilt_right", {0, 0, 0}, {0.2, 0, 0}},
        // Fig. 7: up, clockwise and tilt forward at once.
        BodyMove{"combination", {0, 0, 0.02}, {0, 0.15, -0.25}}),
    [](const ::testing::TestParamInfo<BodyMove>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace hexapod::sim
