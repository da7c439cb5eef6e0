// Tests servo_driver/emulator/dynamic_load.cpp: feet pinned where they stand, the body where
// the springs balance the weight, swing legs loaded by their own weight only.

#include "servo_driver/emulator/dynamic_load.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "robot_model/joint_command.h"
#include "servo_driver/emulator/emulated_servos.h"

namespace hexapod::servo::emu {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription r = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return r;
}
const Calibration& Cal() {
  static const Calibration c = LoadCalibration(DefaultCalibrationPath(), Robot());
  return c;
}

using Angles = std::array<double, kNumJoints>;

Angles Home() { return UniformPose(Robot().home_rad); }

// Calls the model until its body stops moving (the Gauss-Newton steps converge).
Angles Settled(DynamicLoad* load, const Angles& q, int calls = 50) {
  Angles tau{};
  for (int i = 0; i < calls; ++i) tau = load->JointTorques(q);
  return tau;
}

Eigen::Vector3d FootInBody(int leg, const Angles& q) {
  const LegKinematics k(Robot(), leg);
  return k.FootPosition(
      JointVector(q[JointIndex(leg, 0)], q[JointIndex(leg, 1)], q[JointIndex(leg, 2)]));
}

// d foot / d q by central differences: independent of LegKinematics::Jacobian.
Eigen::Matrix3d NumericJacobian(int leg, const Angles& q) {
  Eigen::Matrix3d j;
  for (int c = 0; c < 3; ++c) {
    Angles a = q, b = q;
    a[JointIndex(leg, c)] += 1e-6;
    b[JointIndex(leg, c)] -= 1e-6;
    j.col(c) = (FootInBody(leg, a) - FootInBody(leg, b)) / 2e-6;
  }
  return j;
}

double Weight() { return Robot().TotalMassKg() * 9.81; }

// Own weight of the femur and tibia on the knee and ankle (the body level), independently of
// the model: -m g d(height of the link's middle)/dq by central differences.
std::array<double, 2> OwnWeight(const Angles& q, int leg) {
  const RobotDescription& r = Robot();
  auto potential = [&](double q2, double q3) {
    const double femur = r.L(4) * std::sin(q2) / 2;
    const double tibia = r.L(4) * std::sin(q2) - r.L(5) * std::cos(q2 + q3) / 2;
    return 9.81 * (r.femur.mass_kg * femur + r.tibia.mass_kg * tibia);
  };
  const double q2 = q[JointIndex(leg, 1)], q3 = q[JointIndex(leg, 2)], h = 1e-6;
  return {-(potential(q2 + h, q3) - potential(q2 - h, q3)) / (2 * h),
          -(potential(q2, q3 + h) - potential(q2, q3 - h)) / (2 * h)};
}

// The springs' equilibrium, checked from the model's own outputs: every pinned foot's force
// is the spring's pull to its anchor, the forces carry the weight, and they turn the body
// neither way about its centre (the weight's point).
void ExpectBalanced(const DynamicLoad& load, const Angles& q, double k) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Eigen::Vector3d w = load.body() * FootInBody(leg, q);
    const Eigen::Vector3d f = load.foot_force(leg);
    if (load.pinned(leg)) {
      EXPECT_LT((f - k * (load.foot_anchor(leg) - w)).norm(), 1e-9) << leg;
    }
    sum += f;
    moment += (w - load.body().translation()).cross(f);
  }
  EXPECT_NEAR(sum.x(), 0, 1e-6);
  EXPECT_NEAR(sum.y(), 0, 1e-6);
  EXPECT_NEAR(sum.z(), Weight(), 1e-6 * Weight());
  EXPECT_LT(moment.norm(), 1e-6);
}

TEST(DynamicLoad, SixPinnedFeetCarryTheWeightAlike) {
  DynamicLoad load(Robot(), Cal());
  const Angles tau = Settled(&load, Home());
  for (int leg = 0; leg < kNumLegs; ++leg) {
    ASSERT_TRUE(load.pinned(leg)) << leg;
    EXPECT_NEAR(load.foot_force(leg).z(), Weight() / 6, 1e-6) << leg;
    EXPECT_NEAR(load.foot_force(leg).head<2>().norm(), 0, 1e-6) << leg;
    for (int j = 0; j < kJointsPerLeg; ++j)
      EXPECT_NEAR(tau[JointIndex(leg, j)], tau[j], 1e-9) << leg << " " << j;
  }
  ExpectBalanced(load, Home(), 1e4);
  // The body sank by the springs' give under its weight: W / (6 k).
  const double height = Robot().foot_radius_m - FootInBody(0, Home()).z();
  EXPECT_NEAR(load.body().translation().z(), height - Weight() / 6 / 1e4, 1e-9);
  // The knee then feels J^T of a sixth of the weight, straight up, plus the links' weight.
  const Eigen::Matrix3d j = NumericJacobian(0, Home());
  const Eigen::Vector3d expect = j.transpose() * Eigen::Vector3d(0, 0, Weight() / 6);
  const auto own = OwnWeight(Home(), 0);
  EXPECT_NEAR(tau[0], expect(0), 1e-6);
  EXPECT_NEAR(tau[1], expect(1) + own[0], 1e-6);
  EXPECT_NEAR(tau[2], expect(2) + own[1], 1e-6);
}

TEST(DynamicLoad, AHipTurnedAgainstItsPinnedFootIsHeldBack) {
  DynamicLoad load(Robot(), Cal());
  Angles q = Home();
  Settled(&load, q);
  q[JointIndex(0, 0)] += 0.01;  // leg 1's hip turns; its foot stays where it stands
  const Angles tau = Settled(&load, q);
  ExpectBalanced(load, q, 1e4);
  // The foot force is the spring's, each joint feels J^T of it (through the body's turn).
  for (int leg = 0; leg < kNumLegs; ++leg) {
    ASSERT_TRUE(load.pinned(leg));
    const Eigen::Vector3d f = load.body().linear().transpose() * load.foot_force(leg);
    const Eigen::Vector3d t = NumericJacobian(leg, q).transpose() * f;
    const auto own = OwnWeight(q, leg);
    EXPECT_NEAR(tau[JointIndex(leg, 0)], t(0), 1e-6) << leg;
    EXPECT_NEAR(tau[JointIndex(leg, 1)], t(1) + own[0], 1e-6) << leg;
    EXPECT_NEAR(tau[JointIndex(leg, 2)], t(2) + own[1], 1e-6) << leg;
  }
  // The turned hip is pushed back, and hard: its foot, 0.1 m out, moved 1 mm against the
  // springs, and the body took up only a part of it.
  EXPECT_LT(tau[0], -0.15);
  EXPECT_GT(tau[0], -0.1 * 1e4 * 0.1 * 0.01);
  // Without the hip's turn the same body and feet would leave it unloaded.
  DynamicLoad alike(Robot(), Cal());
  EXPECT_NEAR(Settled(&alike, Home())[0], 0, 1e-9);
}

TEST(DynamicLoad, HipsTurnedAlikeTurnTheBodyWithoutLoad) {
  DynamicLoad load(Robot(), Cal());
  Angles q = Home();
  Settled(&load, q);
  for (int leg = 0; leg < kNumLegs; ++leg) q[JointIndex(leg, 0)] += 0.01;
  const Angles tau = Settled(&load, q, 200);
  // Every foot turned about the centre by the same angle; the body turns back by it.
  const Eigen::Vector3d a = FootInBody(0, Home()), b = FootInBody(0, q);
  const double turned = std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x());
  const Eigen::Vector3d x = load.body().linear().col(0);
  EXPECT_NEAR(std::atan2(x.y(), x.x()), -turned, 1e-6);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_NEAR(tau[JointIndex(leg, 0)], 0, 1e-4) << leg;
}

TEST(DynamicLoad, ALiftedLegCarriesOnlyItsOwnWeightAndLandsAgain) {
  DynamicLoad load(Robot(), Cal());
  Angles q = Home();
  Settled(&load, q);
  q[JointIndex(0, 1)] += 0.3;  // leg 1's foot 2 cm up
  const Angles tau = Settled(&load, q);
  EXPECT_FALSE(load.pinned(0));
  const auto own = OwnWeight(q, 0);
  EXPECT_NEAR(tau[0], 0, 1e-12);
  EXPECT_NEAR(tau[1], own[0], 1e-9);
  EXPECT_NEAR(tau[2], own[1], 1e-9);
  ExpectBalanced(load, q, 1e4);  // the other five carry the weight
  EXPECT_GT(load.foot_force(1).z(), Weight() / 6);
  // Down again: it lands and takes its share back.
  const Angles down = Settled(&load, Home());
  EXPECT_TRUE(load.pinned(0));
  EXPECT_GT(load.foot_force(0).z(), 0.5 * Weight() / 6);
  EXPECT_GT(down[1], tau[1]);
}

TEST(DynamicLoad, AFootRollsOnTheGround) {
  DynamicLoad load(Robot(), Cal());
  Angles q = Home();
  Settled(&load, q);
  const Eigen::Vector3d before = load.foot_anchor(0);
  // Leg 1's tibia tilted by 0.001 rad about -t (knee and ankle): the sphere rolls inwards by
  // radius x 0.001 (x is leg 1's radial direction; the foot stays within the friction cone).
  q[JointIndex(0, 1)] += 0.0005;
  q[JointIndex(0, 2)] += 0.0005;
  load.JointTorques(q);
  ASSERT_TRUE(load.pinned(0));
  const Eigen::Vector3d after = load.foot_anchor(0);
  EXPECT_NEAR(after.x() - before.x(), -Robot().foot_radius_m * 0.001, 1e-9);
  EXPECT_NEAR(after.y() - before.y(), 0, 1e-9);
}

TEST(DynamicLoad, AFootPushedBeyondTheFrictionConeSlides) {
  DynamicLoad load(Robot(), Cal());
  Angles q = Home();
  Settled(&load, q);
  for (int leg = 0; leg < kNumLegs; ++leg) q[JointIndex(leg, 1)] -= 0.2;  // every foot outwards
  Settled(&load, q);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Eigen::Vector3d f = load.foot_force(leg);
    ASSERT_TRUE(load.pinned(leg));
    EXPECT_LE(f.head<2>().norm(), Robot().ground_friction * f.z() + 1e-9) << leg;
    EXPECT_GT(f.head<2>().norm(), 0.99 * Robot().ground_friction * f.z()) << leg;
  }
}

TEST(DynamicLoad, HornTorquesFollowTheCalibration) {
  DynamicLoad a(Robot(), Cal()), b(Robot(), Cal());
  Angles ticks{}, q = Home();
  q[JointIndex(2, 0)] += 0.004;
  for (int j = 0; j < kNumJoints; ++j) {
    const JointCalibration& c = Cal().joints[j];
    ticks[j] = c.zero_offset_ticks + c.direction * c.ticks_per_rad * q[j];  // not rounded
  }
  for (int i = 0; i < 20; ++i) {
    const Angles horn = a.HornTorques(ticks, i * 250);
    const Angles joint = b.JointTorques(q);
    for (int j = 0; j < kNumJoints; ++j) EXPECT_NEAR(horn[j], joint[j], 1e-9);  // direction +1
  }
}

// The emulated robot standing on the dynamic load: the servos hold their goals, the feet
// stay, nothing rings (the springs are stiff next to the servos: they need the short steps).
TEST(DynamicLoad, EmulatedServosStandStill) {
  ServoModel model;
  model.servo = servo_model::Params::FromDescription(Robot(), 0);
  std::vector<int> initial;
  const Angles home = Home();
  for (int j = 0; j < kNumJoints; ++j) initial.push_back(Cal().joints[j].RadToTicks(home[j]));
  EmulatedServos bus(Cal().Ids(), model, 0, initial);
  auto load = std::make_shared<DynamicLoad>(Robot(), Cal());
  bus.SetLoadModel(load);
  for (uint8_t id : Cal().Ids()) {
    EmulatedServo* s = bus.Servo(id);
    s->Set(xl430::kPositionPGain, model.servo.p_gain);
    s->Set(xl430::kTorqueEnable, 1);
  }
  std::array<double, kNumJoints> low{}, high{};
  low.fill(1e9);
  high.fill(-1e9);
  for (int64_t t = 2000; t <= 2000000; t += 2000) {  // 2 s in the emulator's ~2 ms polls
    bus.Advance(t);
    if (t < 1000000) continue;
    double carried = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) carried += load->foot_force(leg).z();
    ASSERT_NEAR(carried, Weight(), 0.02 * Weight()) << t;
    for (int j = 0; j < kNumJoints; ++j) {
      const double p = bus.Servo(Cal().joints[j].id)->position_ticks();
      low[j] = std::min(low[j], p);
      high[j] = std::max(high[j], p);
    }
  }
  // Only the position loop's own dither of a tick or so (its D term kicks at each tick the
  // error crosses; the static load shows the same).
  for (int j = 0; j < kNumJoints; ++j) EXPECT_LE(high[j] - low[j], 1.5) << j;
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_TRUE(load->pinned(leg)) << leg;
  for (int j = 0; j < kNumJoints; ++j) {
    const double p = bus.Servo(Cal().joints[j].id)->position_ticks();
    EXPECT_NEAR(p, initial[j], 40) << j;  // within the sag under the weight
  }
}

}  // namespace
}  // namespace hexapod::servo::emu
