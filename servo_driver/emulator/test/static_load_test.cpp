// Tests servo_driver/emulator/static_load.cpp: the weight on the standing feet as servo loads.

#include "servo_driver/emulator/static_load.h"

#include <gtest/gtest.h>

#include <cmath>

#include "robot_model/joint_command.h"

namespace hexapod::servo::emu {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription r = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return r;
}

PerJoint Home() { return UniformPose(Robot().home_rad); }

TEST(StaticLoad, SixFeetShareTheWeightAlike) {
  const StaticLoad load(Robot(), LoadCalibration(DefaultCalibrationPath(), Robot()));
  const auto tau = load.JointTorques(Home());
  for (int leg = 1; leg < kNumLegs; ++leg)
    for (int j = 0; j < kJointsPerLeg; ++j)
      EXPECT_NEAR(tau[JointIndex(leg, j)], tau[j], 1e-9) << leg << " " << j;
  EXPECT_NEAR(tau[0], 0.0, 1e-9);  // no torque about the vertical hip axis
  EXPECT_GT(tau[1], 0.0);          // the ground pushes the knee up (the body sinks)
  // Vertical balance: each knee's torque from its foot is f_z times the foot's
  // d(height)/d(knee) plus the lean; one sixth of the weight is about 3.2 N.
  EXPECT_NEAR(tau[1], 0.1, 0.08);
}

TEST(StaticLoad, ALiftedLegCarriesOnlyItsOwnWeight) {
  const StaticLoad load(Robot(), LoadCalibration(DefaultCalibrationPath(), Robot()));
  std::array<double, kNumJoints> q = Home();
  q[JointIndex(0, 1)] += 0.3;  // leg 1's foot 2 cm up
  const auto tau = load.JointTorques(q);
  const RobotDescription& r = Robot();
  const double q2 = q[1], q23 = q[1] + q[2];
  const double own =
      -9.81 * (r.femur.mass_kg * r.L(4) * std::cos(q2) / 2 +
               r.tibia.mass_kg * (r.L(4) * std::cos(q2) + r.L(5) * std::sin(q23) / 2));
  EXPECT_NEAR(tau[1], own, 1e-9);
  // Its neighbours take over its share (the weight stays over the origin), the opposite
  // leg 4 less.
  const auto home = load.JointTorques(Home());
  EXPECT_GT(tau[JointIndex(1, 1)], home[JointIndex(1, 1)]);
  EXPECT_GT(tau[JointIndex(5, 1)], home[JointIndex(5, 1)]);
  EXPECT_LT(tau[JointIndex(3, 1)], home[JointIndex(3, 1)]);
}

TEST(StaticLoad, ServoTorquesFollowTheCalibration) {
  const StaticLoad load(Robot(), LoadCalibration(DefaultCalibrationPath(), Robot()));
  std::array<double, kNumJoints> ticks{};
  const auto q = Home();
  for (int j = 0; j < kNumJoints; ++j) ticks[j] = load.calibration().joints[j].RadToTicks(q[j]);
  const auto servo = load.ServoTorques(ticks);
  std::array<double, kNumJoints> q_ticks{};
  for (int j = 0; j < kNumJoints; ++j)
    q_ticks[j] = load.calibration().joints[j].TicksToRad(ticks[j]);
  const auto joint = load.JointTorques(q_ticks);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_NEAR(servo[j], joint[j], 1e-12);  // direction +1
}

}  // namespace
}  // namespace hexapod::servo::emu
