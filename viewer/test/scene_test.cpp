// Tests viewer/scene.cpp: the drawn legs follow Table I, the robot stands on the ground, and
// each robot (sim, hardware, command ghost) is placed where the messages say.

#include "viewer/scene.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "robot_model/description.h"

namespace hexapod::viewer {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return robot;
}
const RobotKinematics& Kin() {
  static const RobotKinematics kin(Robot());
  return kin;
}

joint_state_t Home(int8_t source) {
  joint_state_t m{};
  m.source = source;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int j = 0; j < 3; ++j) m.position[JointIndex(leg, j)] = Robot().home_rad[j];
  }
  for (auto& v : m.valid) v = 1;
  return m;
}

// Tolerance: products of eight 4x4 transforms of O(0.1 m) lengths, rounding only.
constexpr double kTol = 1e-12;

RC_GTEST_PROP(LegChainProperty, EndsAtTheFootAndKeepsTheLinkLengths, ()) {
  const int leg = *rc::gen::inRange(0, kNumLegs);
  const LegKinematics& k = Kin().leg(leg);
  JointVector q;
  for (int j = 0; j < 3; ++j) {
    q[j] = *rc::gen::map(rc::gen::inRange(0, 1001), [&](int i) {
      return k.joint_min()[j] + (k.joint_max()[j] - k.joint_min()[j]) * i / 1000.0;
    });
  }
  const LegPoints p = LegChain(k, q);
  RC_ASSERT((p[5] - k.FootPosition(q)).norm() < kTol);
  RC_ASSERT((p[1] - k.hip_position()).norm() < kTol);
  const RobotDescription& r = Robot();
  RC_ASSERT(std::abs((p[1] - p[0]).norm() - r.L(2)) < kTol);
  RC_ASSERT(std::abs((p[2] - p[1]).norm() - r.L(3)) < kTol);
  RC_ASSERT(std::abs((p[3] - p[2]).norm() - r.L(4)) < kTol);
  RC_ASSERT(std::abs((p[4] - p[3]).norm() - r.L(5)) < kTol);
  RC_ASSERT(std::abs((p[5] - p[4]).norm() - r.L(6)) < kTol);
}

TEST(GroundedBodyPoseTest, HomePoseStandsAtTheConfiguredHeight) {
  const joint_state_t m = Home(joint_state_t::SOURCE_SIM);
  const Eigen::Isometry3d body =
      GroundedBodyPose(Kin(), m.position, Eigen::Quaterniond::Identity());
  // config/tigerbug.toml: feet 0.1143 m below the centre, foot radius 0.020 m -> 0.134 m.
  EXPECT_NEAR(body.translation().z(), 0.1143 + 0.020, 1e-3);
  EXPECT_DOUBLE_EQ(body.translation().x(), 0.0);
}

TEST(GroundedBodyPoseTest, LowestFootTouchesTheGroundWhenTilted) {
  const joint_state_t m = Home(joint_state_t::SOURCE_SIM);
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
  const Eigen::Isometry3d body = GroundedBodyPose(Kin(), m.position, tilt);
  double lowest = 1e9;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    lowest = std::min(lowest, (body * Kin().leg(leg).FootPosition(LegAngles(m.position, leg))).z());
  }
  EXPECT_NEAR(lowest, Robot().foot_radius_m, kTol);
}

TEST(BuildSceneTest, EmptyStateHasNoRobot) {
  const Scene scene = BuildScene(ViewerState{}, Kin(), SceneOptions{}, 0);
  EXPECT_FALSE(scene.has_robot);
  EXPECT_TRUE(scene.robots.empty());
  EXPECT_TRUE(scene.contacts.empty());
}

TEST(BuildSceneTest, SimRobotStandsAtTheTruthPose) {
  ViewerState s;
  ASSERT_TRUE(s.OnJointState(Home(joint_state_t::SOURCE_SIM), 0));
  sim_truth_t t{};
  t.position[0] = 1.0;
  t.position[1] = -0.5;
  t.position[2] = 0.13;
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  t.orientation[0] = yaw.w();
  t.orientation[3] = yaw.z();
  t.foot_contact[2] = 1;
  t.foot_force[8] = 3.5;
  ASSERT_TRUE(s.OnSimTruth(t, 0));
  const Scene scene = BuildScene(s, Kin(), SceneOptions{}, 0);
  ASSERT_EQ(scene.robots.size(), 1u);
  const RobotFigure& f = scene.robots[0];
  EXPECT_EQ(f.label, "sim");
  EXPECT_FALSE(f.ghost);
  EXPECT_TRUE(scene.focus.isApprox(Eigen::Vector3d(1.0, -0.5, 0.13)));
  const Eigen::Vector3d foot_local =
      Kin().leg(1).FootPosition(LegAngles(s.sim_joints()->position, 1));
  const Eigen::Vector3d expected = Eigen::Vector3d(1.0, -0.5, 0.13) + yaw * foot_local;
  EXPECT_LT((f.legs[1][5] - expected).norm(), kTol);
  ASSERT_EQ(scene.contacts.size(), 6u);
  EXPECT_TRUE(scene.contacts[2].contact);
  EXPECT_FALSE(scene.contacts[1].contact);
  EXPECT_DOUBLE_EQ(scene.contacts[2].force_n.z(), 3.5);
}

TEST(BuildSceneTest, RobotAloneTakesItsAttitudeFromTheImu) {
  ViewerState s;
  ASSERT_TRUE(s.OnJointState(Home(joint_state_t::SOURCE_HARDWARE), 0));
  imu_t imu{};
  const Eigen::Quaterniond roll(Eigen::AngleAxisd(0.15, Eigen::Vector3d::UnitX()));
  imu.orientation[0] = roll.w();
  imu.orientation[1] = roll.x();
  ASSERT_TRUE(s.OnImu(imu, 0));
  const Scene scene = BuildScene(s, Kin(), SceneOptions{}, 0);
  ASSERT_EQ(scene.robots.size(), 1u);
  EXPECT_TRUE(scene.robots[0].body_pose.linear().isApprox(roll.toRotationMatrix(), 1e-12));
  // Still standing on the ground: the lowest foot sphere touches it.
  double lowest = 1e9;
  for (const LegPoints& leg : scene.robots[0].legs) lowest = std::min(lowest, leg[5].z());
  EXPECT_NEAR(lowest, Robot().foot_radius_m, kTol);
}

TEST(BuildSceneTest, TwinIsDrawnBesideOrOverTheSimulatedRobot) {
  ViewerState s;
  ASSERT_TRUE(s.OnJointState(Home(joint_state_t::SOURCE_SIM), 0));
  ASSERT_TRUE(s.OnJointState(Home(joint_state_t::SOURCE_HARDWARE), 0));
  SceneOptions side;
  side.twin_offset_m = 0.6;
  Scene scene = BuildScene(s, Kin(), side, 0);
  ASSERT_EQ(scene.robots.size(), 2u);
  EXPECT_EQ(scene.robots[1].label, "hardware");
  EXPECT_TRUE((scene.robots[1].body_pose.translation() - scene.robots[0].body_pose.translation())
                  .isApprox(Eigen::Vector3d(0, -0.6, 0)));
  // The camera looks between the two.
  EXPECT_TRUE(
      scene.focus.isApprox(scene.robots[0].body_pose.translation() + Eigen::Vector3d(0, -0.3, 0)));
  SceneOptions overlay;
  overlay.twin_side_by_side = false;
  scene = BuildScene(s, Kin(), overlay, 0);
  EXPECT_TRUE(scene.robots[1].body_pose.isApprox(scene.robots[0].body_pose));
  // Different colours, so the two can be told apart.
  EXPECT_NE(scene.robots[0].body_colour.b, scene.robots[1].body_colour.b);
}

TEST(BuildSceneTest, CommandGhostComesLastAtTheMainRobotsPose) {
  ViewerState s;
  ASSERT_TRUE(s.OnJointState(Home(joint_state_t::SOURCE_HARDWARE), 0));
  joint_cmd_t cmd{};
  for (int i = 0; i < 18; ++i) cmd.position[i] = s.hardware_joints()->position[i];
  cmd.position[JointIndex(0, 1)] += 0.3;  // leg 1's knee raised
  ASSERT_TRUE(s.OnJointCmd(cmd, 0));
  const Scene scene = BuildScene(s, Kin(), SceneOptions{}, 0);
  ASSERT_EQ(scene.robots.size(), 2u);
  EXPECT_TRUE(scene.robots[1].ghost);
  EXPECT_LT(scene.robots[1].body_colour.a, 1.0f);
  EXPECT_TRUE(scene.robots[1].body_pose.isApprox(scene.robots[0].body_pose));
  EXPECT_GT(scene.robots[1].legs[0][5].z(), scene.robots[0].legs[0][5].z() + 0.01);
  SceneOptions no_ghost;
  no_ghost.show_ghost = false;
  EXPECT_EQ(BuildScene(s, Kin(), no_ghost, 0).robots.size(), 1u);
}

TEST(BuildSceneTest, OldJointStateIsDrawnStale) {
  ViewerState s;
  ASSERT_TRUE(s.OnJointState(Home(joint_state_t::SOURCE_SIM), 0));
  EXPECT_FALSE(BuildScene(s, Kin(), SceneOptions{}, 500'000).robots[0].stale);
  const Scene old = BuildScene(s, Kin(), SceneOptions{}, 1'500'000);
  EXPECT_TRUE(old.robots[0].stale);
  EXPECT_NE(old.robots[0].body_colour.r,
            BuildScene(s, Kin(), SceneOptions{}, 0).robots[0].body_colour.r);
}

TEST(BuildSceneTest, LiftedLegsComeFromTheGaitStatus) {
  ViewerState s;
  ASSERT_TRUE(s.OnJointState(Home(joint_state_t::SOURCE_SIM), 0));
  gait_status_t g{};
  g.lifted[0] = 1;
  g.lifted[3] = 1;
  ASSERT_TRUE(s.OnGaitStatus(g, 0));
  const Scene scene = BuildScene(s, Kin(), SceneOptions{}, 0);
  EXPECT_EQ(scene.robots[0].lifted, (std::array<bool, 6>{true, false, false, true, false, false}));
}

}  // namespace
}  // namespace hexapod::viewer
