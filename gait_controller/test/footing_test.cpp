// Adaptive footing (gait_controller/footing.cpp) against a rigid ground of known heights: a
// foot commanded below the ground stays on it (the measured pose), and a foot on it or below
// it is in contact. The measurement of one tick is used in the next, as on the robot.

#include <gtest/gtest.h>

#include <cmath>

#include "gait_controller/gait_core.h"

namespace hexapod::gait {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return d;
}

LegJointArray Pose(const std::array<double, 3>& q) {
  LegJointArray a;
  for (auto& leg : a) leg = JointVector(q[0], q[1], q[2]);
  return a;
}

GaitCoreConfig Config(Footing footing) {
  GaitCoreConfig c = GaitCoreConfig::FromDescription(Robot());
  c.footing = footing;
  return c;
}

GaitCore Standing(Footing footing) {
  GaitCore g(Robot(), Config(footing));
  g.Reset(Pose(Robot().home_rad), Mode::kStanding);
  return g;
}

// The ground under each foot, m: z in the centre frame of the start (the body rises with the
// ground height, and nothing else moves it here).
using Heights = std::array<double, kNumLegs>;

// The ground's answer to the commands of the last Step: measured joints and contacts.
void Sense(GaitCore& g, const Heights& ground) {
  static LegJointArray measured;
  std::array<bool, kNumLegs> contact{};
  for (int i = 0; i < kNumLegs; ++i) {
    Eigen::Vector3d foot = g.Foot(i);
    const double under = ground[i] - g.ground_height();  // in today's centre frame
    measured[i] = g.joints()[i];
    contact[i] = foot.z() <= under + 1e-6;
    if (foot.z() < under) {
      foot.z() = under;
      measured[i] = g.kinematics().leg(i).InverseKinematics(foot).q;
    }
  }
  g.SetMeasured(&measured);
  g.SetContacts(contact);
}

Heights Flat() {
  Heights h;
  const double z = GaitCore(Robot(), Config(Footing::kBlind)).home_feet()[0].z();
  h.fill(z);
  return h;
}

MotionCommand Forward() {
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(Robot().gait.stride_m, 0);
  return c;
}

TEST(FootingTest, OnFlatGroundItWalksAsTheBlindGaitDoes) {
  GaitCore g = Standing(Footing::kAdaptive);
  const Heights flat = Flat();
  int swings = 0;
  for (int t = 0; t < 300; ++t) {
    Sense(g, flat);
    g.Step(Forward());
    if (g.walking() && g.k() == 0) ++swings;
  }
  EXPECT_GT(swings, 20);
  EXPECT_EQ(g.early_touchdown_count(), 0);
  EXPECT_EQ(g.search_limit_count(), 0);
  EXPECT_NEAR(g.ground_height(), 0, 1e-9);
  // The feet on the ground stand on it: the stance plane has not drifted.
  for (int i = 0; i < kNumLegs; ++i) {
    if (g.lifted(i)) continue;
    EXPECT_NEAR(g.targets()[i].z(), flat[i], 1e-9) << i;
  }
}

TEST(FootingTest, AFootThatTouchesEarlyStopsThereAndTheBodyRises) {
  GaitCore g = Standing(Footing::kAdaptive);
  Heights ground = Flat();
  const double home_z = ground[0];
  g.Step(Forward());  // the first pair (legs 1 and 4) lifts
  ASSERT_TRUE(g.lifted(0) && g.lifted(3));
  ground[0] = ground[3] = home_z + 0.012;  // they come down on a 12 mm step
  // Heights above a foot on the flat (leg 3, in neither of the next two swings), so that the
  // body's rise cancels.
  double lowest_after_touch = 1;
  for (int t = 0; t < 10; ++t) {
    Sense(g, ground);
    g.Step(Forward());
    if (g.early_touchdown_count() == 2)
      lowest_after_touch = std::min(lowest_after_touch, g.targets()[0].z() - g.targets()[2].z());
  }
  EXPECT_EQ(g.early_touchdown_count(), 2);
  // Stopped on the step (within the dead band of 2 mm), not pushed on down to home height.
  EXPECT_NEAR(lowest_after_touch, 0.012, 0.0025);
  EXPECT_NEAR(g.targets()[3].z() - g.targets()[2].z(), 0.012, 0.0025);
  // The body follows the mean ground height under the feet: 2 of 6 feet 12 mm higher.
  for (int t = 0; t < 30; ++t) {
    Sense(g, ground);
    g.Step(MotionCommand{});
  }
  EXPECT_NEAR(g.ground_height(), 0.012 * 2 / 6, 0.001);
}

TEST(FootingTest, AFootOverAHoleSearchesDownUntilItFindsTheGround) {
  const GaitCoreConfig cfg = Config(Footing::kAdaptive);
  GaitCore g = Standing(Footing::kAdaptive);
  Heights ground = Flat();
  const double home_z = ground[0];
  ground[0] = home_z - 0.025;  // leg 1 comes down over a 25 mm hole
  int waited = 0;
  double previous = 0;
  for (int t = 0; t < 60; ++t) {
    Sense(g, ground);
    previous = g.targets()[0].z();
    g.Step(Forward());
    if (!g.awaiting_touchdown()) {
      if (waited > 0) break;
      continue;
    }
    ++waited;
    // One search step a tick at most, never below the search depth.
    EXPECT_GE(g.targets()[0].z(), previous - cfg.search_speed_m_s / cfg.control_rate_hz - 1e-12);
    EXPECT_GE(g.targets()[0].z(), home_z - cfg.search_depth_m - 1e-12);
  }
  EXPECT_GE(waited, 8);  // 25 mm at 3 mm a tick
  EXPECT_EQ(g.search_limit_count(), 0);
  EXPECT_NEAR(g.targets()[0].z(), home_z - 0.025, 0.0025);  // on the bottom of the hole
  EXPECT_FALSE(g.lifted(0));
}

TEST(FootingTest, TheSearchStopsAtItsDepth) {
  const GaitCoreConfig cfg = Config(Footing::kAdaptive);
  GaitCore g = Standing(Footing::kAdaptive);
  Heights ground = Flat();
  const double home_z = ground[0];
  ground[0] = home_z - 0.5;  // no ground within reach
  double lowest = 0;
  int phase_changes = 0, phase = g.phase();
  for (int t = 0; t < 80 && phase_changes == 0; ++t) {
    Sense(g, ground);
    g.Step(Forward());
    lowest = std::min(lowest, g.targets()[0].z() - home_z);
    if (g.phase() != phase) ++phase_changes;
  }
  EXPECT_EQ(phase_changes, 1);  // the swing ended: the next pair is under way
  EXPECT_EQ(g.search_limit_count(), 1);
  EXPECT_NEAR(lowest, -cfg.search_depth_m, 1e-9);
}

TEST(FootingTest, AFootStoppedByTheGroundWithoutALoadIsFoundByItsPositionError) {
  GaitCore g = Standing(Footing::kAdaptive);
  Heights ground = Flat();
  const double home_z = ground[0];
  ground[0] = home_z - 0.01;
  for (int t = 0; t < 40; ++t) {
    Sense(g, ground);
    std::array<bool, kNumLegs> none{};
    g.SetContacts(none);  // a load that never says "contact"
    g.Step(Forward());
    if (g.blocked_touchdown_count() > 0) break;
  }
  EXPECT_EQ(g.blocked_touchdown_count(), 1);
  EXPECT_EQ(g.search_limit_count(), 0);
  EXPECT_NEAR(g.targets()[0].z(), home_z - 0.01, 0.0035);
}

TEST(FootingTest, WithoutAMeasurementItIsTheBlindGait) {
  GaitCore adaptive = Standing(Footing::kAdaptive), blind = Standing(Footing::kBlind);
  for (int t = 0; t < 100; ++t) {
    adaptive.SetMeasured(nullptr);
    adaptive.Step(Forward());
    blind.SetMeasured(nullptr);
    blind.Step(Forward());
    ASSERT_EQ(adaptive.joints(), blind.joints()) << t;
  }
}

TEST(FootingTest, TheGroundPlaneAttitudeIsThePlaneThroughTheFeet) {
  GaitCore g = Standing(Footing::kAdaptive);
  GaitState s = g.state();
  const double b = std::tan(0.1), c = std::tan(-0.05);  // rises towards +x, falls towards +y
  for (auto& a : s.anchor) a.z() += b * a.x() + c * a.y();
  g.Restore(s);
  const Eigen::Vector2d roll_pitch = g.GroundPlaneAttitude();
  // The body's z axis along the plane's normal: nose up for ground rising ahead (+pitch dips
  // the nose), left side down for ground falling to the left.
  const Eigen::Vector3d normal = Eigen::Vector3d(-b, -c, 1).normalized();
  const Eigen::Vector3d z = (Eigen::AngleAxisd(roll_pitch[1], Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll_pitch[0], Eigen::Vector3d::UnitX())) *
                            Eigen::Vector3d::UnitZ();
  EXPECT_NEAR((z - normal).norm(), 0, 1e-12);
  EXPECT_LT(roll_pitch[1], 0);
  EXPECT_LT(roll_pitch[0], 0);
}

}  // namespace
}  // namespace hexapod::gait
