// Tests gait_controller/static_stability.cpp: the margin of a point against a support
// polygon, the robot's centre of mass, and the margin of the commanded home stance.

#include "gait_controller/static_stability.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hexapod::gait {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return d;
}

LegJointArray Home() {
  LegJointArray q;
  for (auto& v : q) v = JointVector(Robot().home_rad[0], Robot().home_rad[1], Robot().home_rad[2]);
  return q;
}

TEST(StaticStabilityTest, InsideASquareIsTheDistanceToTheNearestEdge) {
  // Unordered, with an interior point and a point on an edge that must not matter.
  const std::vector<Eigen::Vector2d> square = {{1, 1}, {-1, -1}, {0, 0}, {1, -1}, {-1, 1}, {1, 0}};
  EXPECT_DOUBLE_EQ(StaticStabilityMargin(square, {0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(StaticStabilityMargin(square, {0.7, 0.2}), 0.3);
  EXPECT_DOUBLE_EQ(StaticStabilityMargin(square, {1, 0.5}), 0.0);
}

TEST(StaticStabilityTest, OutsideIsNegative) {
  const std::vector<Eigen::Vector2d> square = {{1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
  EXPECT_DOUBLE_EQ(StaticStabilityMargin(square, {3, 0}), -2.0);
  EXPECT_DOUBLE_EQ(StaticStabilityMargin(square, {4, 5}), -5.0);  // nearest is the corner
}

TEST(StaticStabilityTest, FewerThanThreeFeetGiveNoPositiveMargin) {
  EXPECT_DOUBLE_EQ(StaticStabilityMargin({{0, 0}, {2, 0}}, {1, 0}), -0.0);
  EXPECT_DOUBLE_EQ(StaticStabilityMargin({{0, 0}, {2, 0}}, {1, 1}), -1.0);
  EXPECT_DOUBLE_EQ(StaticStabilityMargin({{0, 0}, {1, 0}, {2, 0}}, {1, -1}), -1.0);  // collinear
  EXPECT_DOUBLE_EQ(StaticStabilityMargin({{3, 4}}, {0, 0}), -5.0);
  EXPECT_TRUE(std::isinf(StaticStabilityMargin({}, {0, 0})));
}

TEST(StaticStabilityTest, TriangleMarginIsItsInradiusAtTheIncentre) {
  // The tripod's stance at the home radius r: an equilateral triangle, inradius r / 2.
  const double r = 0.2;
  std::vector<Eigen::Vector2d> t;
  for (int i = 0; i < 3; ++i)
    t.emplace_back(r * std::cos(2 * M_PI * i / 3), r * std::sin(2 * M_PI * i / 3));
  EXPECT_NEAR(StaticStabilityMargin(t, {0, 0}), r / 2, 1e-15);
}

TEST(StaticStabilityTest, CentreOfMassOfTheSymmetricPoseIsOnTheAxisAndBelowTheBody) {
  RobotKinematics kin(Robot());
  const Eigen::Vector3d com = CentreOfMass(kin, Home());
  EXPECT_NEAR(com.x(), 0, 1e-12);
  EXPECT_NEAR(com.y(), 0, 1e-12);
  EXPECT_LT(com.z(), 0);  // the legs hang below the centre plane
  // Leg 1 (along +x) raised and drawn in: the centre of mass moves towards it (+x), by its
  // links' share of the mass: of order 0.19 kg of 1.94 kg times a few centimetres.
  LegJointArray q = Home();
  q[0][1] += 0.5;
  const Eigen::Vector3d moved = CentreOfMass(kin, q);
  EXPECT_NEAR(moved.y(), 0, 1e-12);
  EXPECT_GT(moved.z(), com.z());
}

TEST(StaticStabilityTest, HomeStanceMarginIsTheHexagonsApothem) {
  RobotKinematics kin(Robot());
  FootArray feet;
  for (int i = 0; i < kNumLegs; ++i) feet[i] = kin.leg(i).FootPosition(Home()[i]);
  std::array<bool, kNumLegs> all;
  all.fill(true);
  const double r = feet[0].head<2>().norm();
  EXPECT_NEAR(CommandedStabilityMargin(kin, Home(), feet, all, Eigen::Isometry3d::Identity()),
              r * std::cos(M_PI / 6), 1e-12);
  // Without leg 1 the edge from leg 2 to leg 6 is at r / 2 on the +x side.
  std::array<bool, kNumLegs> five = all;
  five[0] = false;
  EXPECT_NEAR(CommandedStabilityMargin(kin, Home(), feet, five, Eigen::Isometry3d::Identity()),
              r / 2, 1e-12);
  // Without legs 1 and 4 the edges x = -r/2 and x = +r/2 are the nearest.
  std::array<bool, kNumLegs> four = five;
  four[3] = false;
  EXPECT_NEAR(CommandedStabilityMargin(kin, Home(), feet, four, Eigen::Isometry3d::Identity()),
              r / 2, 1e-12);
}

}  // namespace
}  // namespace hexapod::gait
