// Tests robot_model/kinematics.cpp: Table I's chain, its corrected last row, the closed
// form, the analytic Jacobian and the closed-form inverse.

#include "robot_model/kinematics.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>

namespace hexapod {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return d;
}

rc::Gen<JointVector> GenWithinLimits(const LegKinematics& leg) {
  auto gen = [](double lo, double hi) {
    return rc::gen::map(rc::gen::inRange(0, 1000001),
                        [lo, hi](int i) { return lo + (hi - lo) * i / 1e6; });
  };
  return rc::gen::apply([](double a, double b, double c) { return JointVector(a, b, c); },
                        gen(leg.joint_min()[0], leg.joint_max()[0]),
                        gen(leg.joint_min()[1], leg.joint_max()[1]),
                        gen(leg.joint_min()[2], leg.joint_max()[2]));
}

TEST(KinematicsTest, HomePoseAsDescribed) {
  // config/tigerbug.toml: home feet 0.2005 m out, 0.1143 m below the centre.
  RobotKinematics kin(Robot());
  JointVector home(Robot().home_rad[0], Robot().home_rad[1], Robot().home_rad[2]);
  for (int i = 0; i < kNumLegs; ++i) {
    Eigen::Vector3d p = kin.leg(i).FootPosition(home);
    const double angle = i * std::numbers::pi / 3;
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 0.20045, 1e-4);
    EXPECT_NEAR(std::atan2(p.y(), p.x()), std::remainder(angle, 2 * std::numbers::pi), 1e-12);
    EXPECT_NEAR(p.z(), -0.11428, 1e-4);
  }
  // Leg 1 points along +x, leg 2 at +60 degrees (to the left-front).
  EXPECT_GT(kin.leg(0).FootPosition(home).x(), 0.2);
  EXPECT_GT(kin.leg(1).FootPosition(home).y(), 0.17);
}

TEST(KinematicsTest, JointSigns) {
  LegKinematics leg(Robot(), 0);
  JointVector home(0, 0.35, -0.35);
  const Eigen::Vector3d p0 = leg.FootPosition(home);
  // + hip turns counter-clockwise seen from above: leg 1's foot moves to +y.
  EXPECT_GT(leg.FootPosition(home + JointVector(0.1, 0, 0)).y(), p0.y() + 0.01);
  // + knee raises the femur and with it the foot.
  EXPECT_GT(leg.FootPosition(home + JointVector(0, 0.1, 0)).z(), p0.z() + 0.005);
  // + ankle swings the foot outwards.
  EXPECT_GT(leg.FootPosition(home + JointVector(0, 0, 0.1)).x(), p0.x() + 0.005);
  // All zero: femur level, tibia straight down, foot bent back by L6.
  const auto& d = Robot();
  Eigen::Vector3d z = leg.FootPosition(JointVector::Zero());
  EXPECT_NEAR(z.x(), d.L(1) + d.L(3) + d.L(4) - d.L(6), 1e-12);
  EXPECT_NEAR(z.z(), -d.L(2) - d.L(5), 1e-12);
}

RC_GTEST_PROP(KinematicsProp, ClosedFormEqualsTableOneProduct, ()) {
  const int i = *rc::gen::inRange(0, kNumLegs);
  LegKinematics leg(Robot(), i);
  const JointVector q = *GenWithinLimits(leg);
  RC_ASSERT((leg.FootFrame(q).translation() - leg.FootPosition(q)).norm() < 1e-12);
}

RC_GTEST_PROP(KinematicsProp, CorrectedLastRowMakesFootFrameParallel, ()) {
  const int i = *rc::gen::inRange(0, kNumLegs);
  LegKinematics leg(Robot(), i);
  const JointVector q = *GenWithinLimits(leg);
  RC_ASSERT((leg.FootFrame(q).linear() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
}

TEST(KinematicsTest, PrintedLastRowTurnsTheFootFrameByTwiceTheHipAngle) {
  LegKinematics leg(Robot(), 2);
  for (double t1 : {-0.6, -0.2, 0.3, 0.7}) {
    Eigen::Matrix3d r = leg.FootFrame(JointVector(t1, 0.3, -0.2), /*as_printed=*/true).linear();
    Eigen::Matrix3d expected =
        Eigen::AngleAxisd(2 * t1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    EXPECT_LT((r - expected).norm(), 1e-12) << "t1=" << t1;
    EXPECT_GT((r - Eigen::Matrix3d::Identity()).norm(), 0.1);
  }
  // At Theta1 = 0 the printed row happens to be right.
  EXPECT_LT((leg.FootFrame(JointVector(0, 0.3, -0.2), true).linear() - Eigen::Matrix3d::Identity())
                .norm(),
            1e-12);
}

RC_GTEST_PROP(KinematicsProp, JacobianMatchesFiniteDifferences, ()) {
  const int i = *rc::gen::inRange(0, kNumLegs);
  LegKinematics leg(Robot(), i);
  const JointVector q = *GenWithinLimits(leg);
  const Eigen::Matrix3d j = leg.Jacobian(q);
  const double h = 1e-6;
  for (int c = 0; c < 3; ++c) {
    JointVector dq = JointVector::Zero();
    dq[c] = h;
    Eigen::Vector3d fd = (leg.FootPosition(q + dq) - leg.FootPosition(q - dq)) / (2 * h);
    // Central differences: error ~ h^2 * |third derivative| (< 0.3 m) ~ 1e-12, plus
    // rounding ~ 1e-16 / h = 1e-10.
    RC_ASSERT((fd - j.col(c)).norm() < 1e-8);
  }
}

RC_GTEST_PROP(KinematicsProp, InverseOfForwardRoundTrips, ()) {
  const int i = *rc::gen::inRange(0, kNumLegs);
  LegKinematics leg(Robot(), i);
  const JointVector q = *GenWithinLimits(leg);
  const Eigen::Vector3d p = leg.FootPosition(q);
  // Only the knee-up branch is returned: compare foot positions, and joints where the
  // generated pose is itself knee-up (tibia below the femur).
  auto ik = leg.InverseKinematics(p);
  const double gamma = q[2] - std::numbers::pi / 2 - std::atan2(Robot().L(6), Robot().L(5));
  const bool knee_up = std::sin(gamma) < -1e-3;
  if (knee_up && ik.reachable) {
    RC_ASSERT((leg.FootPosition(ik.q) - p).norm() < 1e-9);
    RC_ASSERT((ik.q - q).norm() < 1e-6);
  }
  RC_ASSERT(ik.q.allFinite());
  RC_ASSERT(leg.WithinLimits(ik.q));
}

TEST(KinematicsTest, IkOfHomeAndRestFootPositions) {
  RobotKinematics kin(Robot());
  for (const auto& pose : {Robot().home_rad, Robot().rest_rad}) {
    JointVector q(pose[0], pose[1], pose[2]);
    for (int i = 0; i < kNumLegs; ++i) {
      auto ik = kin.leg(i).InverseKinematics(kin.leg(i).FootPosition(q));
      EXPECT_TRUE(ik.reachable);
      EXPECT_LT((ik.q - q).norm(), 1e-9);
    }
  }
}

TEST(KinematicsTest, IkOfUnreachableAndNonFinitePoints) {
  LegKinematics leg(Robot(), 0);
  for (Eigen::Vector3d p : {Eigen::Vector3d(2.0, 0, 0), Eigen::Vector3d(0.1, 0, -0.02),
                            Eigen::Vector3d(NAN, 0, 0), Eigen::Vector3d(INFINITY, -INFINITY, 0)}) {
    auto ik = leg.InverseKinematics(p);
    EXPECT_FALSE(ik.reachable);
    EXPECT_TRUE(ik.q.allFinite());
    EXPECT_TRUE(leg.WithinLimits(ik.q));
  }
}

TEST(KinematicsTest, ClampReportsSaturatedJoints) {
  LegKinematics leg(Robot(), 0);
  JointVector q(5.0, NAN, -0.1);
  EXPECT_EQ(leg.ClampToLimits(&q), 0b011);
  EXPECT_DOUBLE_EQ(q[0], Robot().joint_max_rad[0]);
  EXPECT_TRUE(leg.WithinLimits(q));
}

}  // namespace
}  // namespace hexapod
