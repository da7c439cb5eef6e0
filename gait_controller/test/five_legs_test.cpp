// Tests gait_controller/failed_legs.cpp and the five-leg gaits of gait_table.cpp: a failed
// leg is lifted clear and held, the five-leg gait takes over at the next swing, the body
// shifts so that the commanded stance keeps a static margin, and the full gait returns when
// the failure is cleared.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gait_controller/gait_core.h"
#include "gait_controller/static_stability.h"

namespace hexapod::gait {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return d;
}

GaitCore Standing(const std::string& gait = "pair") {
  GaitCoreConfig c = GaitCoreConfig::FromDescription(Robot());
  c.gait.name = gait;
  GaitCore g(Robot(), c);
  LegJointArray q;
  for (auto& v : q) v = JointVector(Robot().home_rad[0], Robot().home_rad[1], Robot().home_rad[2]);
  g.Reset(q, Mode::kStanding);
  return g;
}

std::array<bool, kNumLegs> Only(int leg) {
  std::array<bool, kNumLegs> f{};
  f[leg] = true;
  return f;
}

double MaxStep(const LegJointArray& a, const LegJointArray& b) {
  double m = 0;
  for (int i = 0; i < kNumLegs; ++i) m = std::max(m, (a[i] - b[i]).cwiseAbs().maxCoeff());
  return m;
}

TEST(FiveLegGaitTest, EachLeavesOutItsLegAndLiftsEveryOtherOnce) {
  for (int m = 0; m < kNumLegs; ++m) {
    const GaitTable& t = FiveLegGait(m);
    EXPECT_TRUE(t.IsValid()) << t.name;
    EXPECT_EQ(t.name, "five-" + std::to_string(m + 1));
    EXPECT_EQ(t.num_phases(), 4);
    for (int i = 0; i < kNumLegs; ++i) EXPECT_EQ(t.Absent(i), i == m) << t.name << " leg " << i;
    // The first phase's stance is the triangle of the legs one, three and five places on.
    for (int i = 0; i < kNumLegs; ++i)
      EXPECT_EQ(t.phases[0][i], i == (m + 2) % 6 || i == (m + 4) % 6) << t.name;
  }
  EXPECT_TRUE(PairGait().IsValid());
  GaitTable two_absent = FiveLegGait(0);
  two_absent.phases[1] = {};
  EXPECT_FALSE(two_absent.IsValid());
}

TEST(FiveLegGaitTest, IntactGaitsKeepAPositiveCommandedMarginWhileWalking) {
  for (const std::string gait : {"pair", "tripod", "wave"}) {
    GaitCore g = Standing(gait);
    MotionCommand c;
    c.walk_m = Eigen::Vector2d(Robot().gait.stride_m, 0);
    double lowest = 1;
    for (int t = 0; t < 300; ++t) {
      g.Step(c);
      lowest = std::min(lowest, g.stability_margin());
    }
    // The tripod's triangle has the smallest: its inradius r / 2 = 0.1 m less the stride's
    // swing of the stance, about V / 2 = 0.02 m along the edge normals.
    EXPECT_GT(lowest, 0.05) << gait;
  }
}

// Walks forward at the paper's stride, fails `leg` after `fail_at` ticks, walks on.
struct FailedWalk {
  int switch_tick = -1;            // first tick with the five-leg gait in force
  int shifted_tick = -1;           // first tick with the support shift complete
  double lowest_margin_after = 1;  // from the shift on
  double largest_step = 0;
  double held_error = 0;  // failed leg's target from its held pose, at the end
  double forward_m = 0;   // a planted foot's travel back per tick, summed: body travel
  int walking_ticks = 0;
  bool walked_on_failed = false;
  int64_t sat = 0;
};

FailedWalk Walk(int leg, int fail_at, int ticks) {
  GaitCore g = Standing();
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(Robot().gait.stride_m, 0);
  FailedWalk r;
  LegJointArray last = g.joints();
  for (int t = 0; t < ticks; ++t) {
    if (t == fail_at) g.SetFailedLegs(Only(leg));
    const FootArray before = g.targets();
    g.Step(c);
    r.largest_step = std::max(r.largest_step, MaxStep(g.joints(), last));
    last = g.joints();
    if (t < fail_at) continue;
    if (r.switch_tick < 0 && g.table().name == FiveLegGait(leg).name) r.switch_tick = t - fail_at;
    if (r.shifted_tick < 0 && (g.support_shift().head<2>().norm() > 0.03))
      r.shifted_tick = t - fail_at;
    if (r.shifted_tick >= 0 && r.switch_tick >= 0)
      r.lowest_margin_after = std::min(r.lowest_margin_after, g.stability_margin());
    if (r.switch_tick >= 0 && g.walking() && g.table().phases[g.phase()][leg])
      r.walked_on_failed = true;
    if (r.switch_tick >= 0 && g.walking()) {
      ++r.walking_ticks;
      // Body travel from a foot planted through the tick, neither failed nor lifted.
      for (int i = 0; i < kNumLegs; ++i)
        if (i != leg && !g.lifted(i)) {
          r.forward_m += before[i].x() - g.targets()[i].x();
          break;
        }
    }
  }
  const Eigen::Vector3d held =
      g.home_feet()[leg] + Eigen::Vector3d(0, 0, g.config().failed_leg_lift_m);
  r.held_error = (g.targets()[leg] - held).norm();
  r.sat = g.saturation_count();
  return r;
}

TEST(FiveLegGaitTest, AFailedLegIsHeldClearAndTheFiveLegGaitTakesOverWithinACycle) {
  const double max_step = Robot().MaxJointStepRad();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int fail_at : {7, 20}) {  // mid-swing of the first pair, and of the second
      const FailedWalk r = Walk(leg, fail_at, 400);
      SCOPED_TRACE("leg " + std::to_string(leg + 1) + " failed at tick " + std::to_string(fail_at));
      ASSERT_GE(r.switch_tick, 0);
      EXPECT_LE(r.switch_tick, 3 * (Robot().gait.k_max + 1));  // within one pair-gait cycle
      EXPECT_GE(r.shifted_tick, 0);
      EXPECT_GT(r.lowest_margin_after, 0.01);
      EXPECT_LT(r.sat, 100);  // joint-ticks at a limit in 400 ticks: rare
      EXPECT_LE(r.largest_step, max_step + 1e-12);
      EXPECT_LT(r.held_error, 1e-9);
      EXPECT_FALSE(r.walked_on_failed);
      // Four phases: V / 3 per swing of k_max + 1 ticks.
      const double per_tick = Robot().gait.stride_m / 3 / (Robot().gait.k_max + 1);
      EXPECT_NEAR(r.forward_m / r.walking_ticks, per_tick, 0.1 * per_tick);
    }
  }
}

TEST(FiveLegGaitTest, TheFullGaitReturnsWhenTheFailureIsCleared) {
  GaitCore g = Standing();
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(Robot().gait.stride_m, 0);
  for (int t = 0; t < 15; ++t) g.Step(c);
  g.SetFailedLegs(Only(2));
  for (int t = 0; t < 200; ++t) g.Step(c);
  ASSERT_EQ(g.table().name, "five-3");
  EXPECT_TRUE(g.lifted(2));
  g.SetFailedLegs({});
  int back = -1;
  for (int t = 0; t < 200; ++t) {
    g.Step(c);
    if (back < 0 && g.table().name == "pair") back = t;
  }
  ASSERT_GE(back, 0);
  EXPECT_LE(back, 3 * (Robot().gait.k_max + 1) + 20);  // the swing, the leg coming down
  EXPECT_LT(g.support_shift().norm(), 1e-12);
  // Leg 3 walks again: it was lifted in its pair's phases.
  int lifted = 0;
  for (int t = 0; t < 100; ++t) {
    g.Step(c);
    lifted += g.lifted(2) ? 1 : 0;
  }
  EXPECT_GT(lifted, 20);
  EXPECT_LT(lifted, 50);
}

TEST(FiveLegGaitTest, TheBodyRisesOnFiveLegsAndStaysInTheLegsReachWithTheBodyRaisedToo) {
  // A dead leg hangs from its stops: on five legs the body goes up to failed_body_raise_m
  // above its home height (the support shift's z, less a raise the body offset already
  // has), and the joints stay inside their limits with few ticks at one.
  for (const double lift_m_s : {0.0, 0.05}) {
    GaitCore g = Standing();
    MotionCommand c;
    c.walk_m = Eigen::Vector2d(Robot().gait.stride_m, 0);
    c.body_velocity.z() = lift_m_s;
    for (int t = 0; t < 60; ++t) g.Step(c);
    const double z_before = g.body_offset()[2];
    g.SetFailedLegs(Only(0));
    for (int t = 0; t < 400; ++t) {
      g.Step(c);
      for (int i = 0; i < kNumLegs; ++i)
        for (int j = 0; j < 3; ++j) {
          ASSERT_TRUE(std::isfinite(g.joints()[i][j]));
          ASSERT_GE(g.joints()[i][j], Robot().joint_min_rad[j]);
          ASSERT_LE(g.joints()[i][j], Robot().joint_max_rad[j]);
        }
    }
    SCOPED_TRACE("body lifted at " + std::to_string(lift_m_s) + " m/s");
    EXPECT_EQ(g.table().name, "five-1");
    EXPECT_EQ(g.body_offset()[2], z_before);
    EXPECT_NEAR(g.body_offset()[2] + g.support_shift().z(),
                std::max(z_before, g.config().failed_body_raise_m), 1e-12);
    EXPECT_LT(g.support_shift().x(), -0.03);  // away from the front leg
    EXPECT_GT(g.stability_margin(), 0.01);
    EXPECT_LT(g.saturation_count(), 100);
  }
}

TEST(FiveLegGaitTest, TwoFailedLegsStandStill) {
  GaitCore g = Standing();
  std::array<bool, kNumLegs> two{};
  two[0] = two[3] = true;
  g.SetFailedLegs(two);
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(Robot().gait.stride_m, 0);
  for (int t = 0; t < 100; ++t) {
    g.Step(c);
    EXPECT_FALSE(g.walking());
  }
  EXPECT_TRUE(g.lifted(0) && g.lifted(3));
}

}  // namespace
}  // namespace hexapod::gait
