// Tests gait_controller/gait_core.cpp: the gaits, body manipulation, stops and the stand-up
// and sit-down sequences, as properties over random commands.

#include "gait_controller/gait_core.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace hexapod::gait {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return d;
}

// The paper's Table II exactly (no re-centring): most properties below are the paper's.
GaitCoreConfig Config(const std::string& gait = "pair", int k_max = 10) {
  GaitCoreConfig c = GaitCoreConfig::FromDescription(Robot());
  c.gait.name = gait;
  c.gait.k_max = k_max;
  c.recentre = false;
  return c;
}

// The controller's default: re-centring on.
GaitCoreConfig Recentring(const std::string& gait = "pair", int k_max = 10) {
  GaitCoreConfig c = Config(gait, k_max);
  c.recentre = true;
  return c;
}

LegJointArray Pose(const std::array<double, 3>& q) {
  LegJointArray a;
  for (auto& v : a) v = JointVector(q[0], q[1], q[2]);
  return a;
}

GaitCore Standing(const GaitCoreConfig& c) {
  GaitCore g(Robot(), c);
  g.Reset(Pose(Robot().home_rad), Mode::kStanding);
  return g;
}

rc::Gen<double> Uniform(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange(0, 1000001),
                      [lo, hi](int i) { return lo + (hi - lo) * i / 1e6; });
}

rc::Gen<Eigen::Vector2d> WalkVector(double stride) {
  return rc::gen::apply(
      [stride](double r, double a) {
        return Eigen::Vector2d(r * stride * std::cos(a), r * stride * std::sin(a));
      },
      Uniform(0.1, 1.0), Uniform(-M_PI, M_PI));
}

const double kGround = -0.1142826;  // home foot height in C (kinematics_test: -0.11428)

RC_GTEST_PROP(GaitCoreProp, ExactlyTheTablesLegsLiftedEveryTick, ()) {
  const std::string gait = *rc::gen::element<std::string>("pair", "tripod", "wave");
  const int k_max = *rc::gen::inRange(2, 20);
  GaitCore g = Standing(Config(gait, k_max));
  const int expected = gait == "pair" ? 2 : gait == "tripod" ? 3 : 1;
  MotionCommand c;
  c.walk_m = *WalkVector(Robot().gait.stride_m);
  const int ticks = *rc::gen::inRange(1, 300);
  for (int t = 0; t < ticks; ++t) {
    if (*rc::gen::inRange(0, 20) == 0)
      c.walk_m = *WalkVector(Robot().gait.stride_m);  // mid-step changes
    g.Step(c);
    RC_ASSERT(g.num_lifted() == expected);
    for (int i = 0; i < kNumLegs; ++i) {
      const bool in_phase = g.table().phases[g.phase()][i];
      RC_ASSERT(g.lifted(i) == in_phase);
      if (!g.lifted(i))
        RC_ASSERT(g.targets()[i].z() == g.home_feet()[i].z());  // planted on the ground
    }
  }
}

RC_GTEST_PROP(GaitCoreProp, SwingsEndAtGroundHeightWithTheConfiguredApex, ()) {
  const int k_max = *rc::gen::inRange(1, 30);
  GaitCoreConfig cfg = Config("pair", k_max);
  cfg.gait.foot_height_m = *Uniform(0.005, 0.03);
  GaitCore g = Standing(cfg);
  MotionCommand c;
  c.walk_m = *WalkVector(cfg.gait.stride_m);
  std::array<double, kNumLegs> apex{};
  const double ground = g.home_feet()[0].z();
  for (int t = 0; t < 30 * (k_max + 1); ++t) {  // ten cycles
    g.Step(c);
    for (int i = 0; i < kNumLegs; ++i) {
      const double h = g.targets()[i].z() - ground;
      RC_ASSERT(h >= -1e-15);
      apex[i] = std::max(apex[i], h);
      // The touch-down sub-step ends exactly on the ground: no creep.
      if (g.k() == k_max && g.lifted(i)) RC_ASSERT(g.targets()[i].z() == ground);
    }
  }
  for (double a : apex) RC_ASSERT(std::abs(a - cfg.gait.foot_height_m) < 1e-15);
}

RC_GTEST_PROP(GaitCoreProp, PushersMoveMinusVOverNMinusOnePerPhase, ()) {
  const std::string gait = *rc::gen::element<std::string>("pair", "tripod", "wave");
  const int k_max = *rc::gen::inRange(1, 20);
  GaitCore g = Standing(Config(gait, k_max));
  const int n = g.table().num_phases();
  MotionCommand c;
  c.walk_m = *WalkVector(Robot().gait.stride_m);
  Eigen::Vector2d body_travel = Eigen::Vector2d::Zero();  // the body's advance over the ground
  for (int phase = 0; phase < 3 * n; ++phase) {
    const FootArray before = g.targets();
    // phase() still names the swing that touched down last tick until the next Step.
    const int p = (g.swinging() && g.k() == k_max) ? (g.phase() + 1) % n : g.phase();
    for (int t = 0; t <= k_max; ++t) g.Step(c);
    for (int i = 0; i < kNumLegs; ++i) {
      const Eigen::Vector2d moved = (g.targets()[i] - before[i]).head<2>();
      if (g.table().phases[p][i]) {
        RC_ASSERT((moved - c.walk_m).norm() < 1e-14);  // lifted: +V per swing
      } else {
        RC_ASSERT((moved + c.walk_m / (n - 1)).norm() <
                  1e-14);  // pushing: -V/(n-1), the pair's -V/2
      }
    }
    // A planted foot is fixed in the world, so the body advanced by minus its move.
    for (int i = 0; i < kNumLegs; ++i) {
      if (!g.table().phases[p][i]) {
        body_travel -= (g.targets()[i] - before[i]).head<2>();
        break;
      }
    }
  }
  // Three cycles: the body advances n/(n-1) V per cycle (1.5 V for the pair gait).
  RC_ASSERT((body_travel - 3.0 * n / (n - 1) * c.walk_m).norm() < 1e-13);
  // And the stance is back where it started: no creep.
  for (int i = 0; i < kNumLegs; ++i) RC_ASSERT((g.targets()[i] - g.home_feet()[i]).norm() < 1e-14);
}

TEST(GaitCoreTest, AStateRestoredIntoAnotherCoreContinuesBitForBit) {
  // The constant model apart from the copyable state (GaitModel / GaitState): a snapshot
  // taken mid-walk, restored into a fresh core, continues exactly as the original does.
  GaitCore a = Standing(Config());
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(0.03, 0.01);
  c.yaw_rate = 0.2;
  c.body_rate = Eigen::Vector3d(0.0, 0.05, 0.0);
  for (int t = 0; t < 37; ++t) a.Step(c);  // mid-swing
  ASSERT_TRUE(a.swinging());
  const GaitState snapshot = a.state();
  GaitCore b(Robot(), Config());
  b.Restore(snapshot);
  for (int t = 0; t < 200; ++t) {
    a.Step(c);
    b.Step(c);
    for (int i = 0; i < kNumLegs; ++i) ASSERT_EQ(a.joints()[i], b.joints()[i]) << "tick " << t;
  }
  EXPECT_EQ(a.phase(), b.phase());
  // And the snapshot is a value: stepping the original did not change it.
  GaitCore c2(Robot(), Config());
  c2.Restore(snapshot);
  EXPECT_EQ(c2.joints()[0], snapshot.q[0]);
  EXPECT_NE(c2.joints()[0], a.joints()[0]);
}

TEST(GaitCoreTest, PairGaitCycleAdvancesOnePointFiveV) {
  GaitCore g = Standing(Config());
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(0.04, 0);
  // Leg 2 (index 1) pushes in phases 0 and 2; the body's advance is minus its move.
  Eigen::Vector2d travel = Eigen::Vector2d::Zero();
  for (int phase = 0; phase < 3; ++phase) {
    const Eigen::Vector3d foot = g.targets()[phase == 1 ? 0 : 1];
    for (int t = 0; t <= 10; ++t) g.Step(c);
    travel -= (g.targets()[phase == 1 ? 0 : 1] - foot).head<2>();
  }
  EXPECT_NEAR(travel.x(), 1.5 * 0.04, 1e-15);
  EXPECT_NEAR(travel.y(), 0, 1e-15);
}

RC_GTEST_PROP(GaitCoreProp, MidStepDirectionChangeKeepsEveryPathContinuous, ()) {
  GaitCoreConfig cfg = Config("pair", *rc::gen::inRange(4, 20));
  GaitCore g = Standing(cfg);
  const double stride = cfg.gait.stride_m;
  // Per tick a foot moves at most stride / k_max horizontally and Eq. 4's largest step
  // (lift/2000) vertically; the joints at most the servo's one-tick travel.
  const double max_h = stride / cfg.gait.k_max + 1e-12;
  const double max_v = g.lift_magnitude() * 0.5 / 1000 + 1e-12;
  MotionCommand c;
  FootArray prev = g.targets();
  LegJointArray prev_q = g.joints();
  for (int t = 0; t < 400; ++t) {
    if (*rc::gen::inRange(0, 4) == 0) c.walk_m = *WalkVector(stride);  // any tick, often mid-step
    g.Step(c);
    for (int i = 0; i < kNumLegs; ++i) {
      const Eigen::Vector3d d = g.targets()[i] - prev[i];
      RC_ASSERT(d.head<2>().norm() <= max_h);
      RC_ASSERT(std::abs(d.z()) <= max_v);
      RC_ASSERT((g.joints()[i] - prev_q[i]).cwiseAbs().maxCoeff() <=
                cfg.ik.max_joint_step_rad + 1e-12);
    }
    prev = g.targets();
    prev_q = g.joints();
  }
}

RC_GTEST_PROP(GaitCoreProp, ZeroCommandStopsCleanly, ()) {
  const std::string gait = *rc::gen::element<std::string>("pair", "tripod", "wave");
  GaitCoreConfig cfg = Config(gait, *rc::gen::inRange(1, 20));
  GaitCore g = Standing(cfg);
  MotionCommand c;
  c.walk_m = *WalkVector(cfg.gait.stride_m);
  c.yaw_rate = *Uniform(-0.5, 0.5);
  const int ticks = *rc::gen::inRange(1, 200);
  for (int t = 0; t < ticks; ++t) g.Step(c);
  // Zero command: the swinging legs finish coming down vertically.
  FootArray at_stop = g.targets();
  for (int t = 0; t <= cfg.gait.k_max + 1; ++t) {
    g.Step(MotionCommand{});
    for (int i = 0; i < kNumLegs; ++i)
      RC_ASSERT((g.targets()[i] - at_stop[i]).head<2>().norm() == 0);
  }
  RC_ASSERT(!g.swinging());
  RC_ASSERT(g.num_lifted() == 0);
  for (int i = 0; i < kNumLegs; ++i) RC_ASSERT(g.targets()[i].z() == g.home_feet()[i].z());
  // Stays stopped.
  for (int t = 0; t < 50; ++t) g.Step(MotionCommand{});
  RC_ASSERT(g.num_lifted() == 0);
}

RC_GTEST_PROP(GaitCoreProp, YawRateTurnsTheFeetAlongArcsAndTheStanceReturns, ()) {
  const int k_max = *rc::gen::inRange(2, 15);
  GaitCoreConfig cfg = Config("pair", k_max);
  GaitCore g = Standing(cfg);
  MotionCommand c;
  c.yaw_rate = *Uniform(-0.8, 0.8);
  const bool also_walk = *rc::gen::arbitrary<bool>();
  if (also_walk) c.walk_m = *WalkVector(cfg.gait.stride_m);
  const int cycles = *rc::gen::inRange(1, 30);
  for (int t = 0; t < 3 * (k_max + 1) * cycles; ++t) {
    FootArray before = g.targets();
    g.Step(c);
    if (!also_walk)  // pure turning: every foot on an arc about the body centre
      for (int i = 0; i < kNumLegs; ++i)
        RC_ASSERT(std::abs(g.targets()[i].head<2>().norm() - before[i].head<2>().norm()) < 1e-14);
  }
  // Whole cycles of one command: each foot's turns and moves cancel (exponential steps).
  // What is left is rounding: per sub-step about 2 ulp of a 0.2 m coordinate (~1e-16 m) times
  // a rotation's amplification; 3 (k_max + 1) <= 48 sub-steps per cycle gives < 1e-14 m a
  // cycle in theory, ~1e-13 seen. 1e-12 m per cycle keeps a margin and still fails on any
  // real creep (a plain rotate-then-translate step leaves of order psi * V, millimetres, a cycle).
  for (int i = 0; i < kNumLegs; ++i)
    RC_ASSERT((g.targets()[i] - g.home_feet()[i]).norm() < 1e-12 * cycles);
}

TEST(GaitCoreTest, YawTurnsCounterClockwise) {
  GaitCore g = Standing(Config());
  MotionCommand c;
  c.yaw_rate = 0.5;
  for (int t = 0; t < 11; ++t) g.Step(c);
  // Legs 1 and 4 swung forward (+psi, counter-clockwise), the pushers turned back: the body
  // turns counter-clockwise over them.
  const double psi = 0.5 * 11 / 50.0;
  EXPECT_NEAR(std::atan2(g.targets()[0].y(), g.targets()[0].x()), psi, 1e-12);
  EXPECT_NEAR(std::atan2(g.targets()[1].y(), g.targets()[1].x()), M_PI / 3 - psi / 2, 1e-12);
}

RC_GTEST_PROP(GaitCoreProp, BodyManipulationKeepsPlantedFeetFixedInTheWorld, ()) {
  GaitCore g = Standing(Config());
  MotionCommand c;
  for (int a = 0; a < 3; ++a) {
    c.body_velocity[a] = *Uniform(-0.05, 0.05);
    c.body_rate[a] = *Uniform(-0.5, 0.5);
  }
  const FootArray world0 = g.targets();  // body neutral: C is the world frame
  const int ticks = *rc::gen::inRange(1, 200);
  for (int t = 0; t < ticks; ++t) {
    if (*rc::gen::inRange(0, 10) == 0) c.body_rate[*rc::gen::inRange(0, 3)] = *Uniform(-0.5, 0.5);
    g.Step(c);
    const Eigen::Isometry3d body = BodyOffsetPose(g.body_offset());
    for (int i = 0; i < kNumLegs; ++i) {
      RC_ASSERT(!g.lifted(i));
      RC_ASSERT((body * g.targets()[i] - world0[i]).norm() < 1e-13);
      // The joints follow (while no joint is at a limit: large offsets are out of reach).
      if (g.saturation_count() == 0) RC_ASSERT((body * g.Foot(i) - world0[i]).norm() < 1e-3);
    }
    for (int a = 0; a < 3; ++a) {
      RC_ASSERT(std::abs(g.body_offset()[a]) <= Robot().body_limit_translation_m[a]);
      RC_ASSERT(std::abs(g.body_offset()[3 + a]) <= Robot().body_limit_rotation_rad[a]);
    }
  }
}

TEST(GaitCoreTest, BodySignConventions) {
  GaitCore g = Standing(Config());
  MotionCommand up;
  up.body_velocity.z() = 0.02;
  g.Step(up);
  EXPECT_LT(g.targets()[0].z(), g.home_feet()[0].z());  // +dz raises the body: feet lower in C
  EXPECT_GT(g.body_offset()[2], 0);
  GaitCore y = Standing(Config());
  MotionCommand yaw;
  yaw.body_rate.z() = 0.3;
  y.Step(yaw);
  EXPECT_LT(y.targets()[0].y(), 0);  // +yaw: body counter-clockwise, leg 1's foot clockwise in C
}

TEST(GaitCoreTest, WalkingCombinesWithBodyManipulation) {
  GaitCore g = Standing(Config());
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(0.03, 0.01);
  c.body_velocity.z() = 0.01;
  c.body_rate = Eigen::Vector3d(0.05, -0.05, 0.05);
  for (int t = 0; t < 100; ++t) {  // 2 s: the offsets stay where every foot is reachable
    g.Step(c);
    EXPECT_EQ(g.num_lifted(), 2);
    for (int i = 0; i < kNumLegs; ++i) EXPECT_LT((g.Foot(i) - g.targets()[i]).norm(), 1e-3);
  }
  EXPECT_NEAR(g.body_offset()[2], 0.02, 1e-12);
  EXPECT_EQ(g.saturation_count(), 0);
}

RC_GTEST_PROP(GaitCoreProp, NoNonFiniteAndNoJointOutsideItsLimitsWhateverTheCommands, ()) {
  const auto any = [] {
    return *rc::gen::oneOf(Uniform(-1, 1), rc::gen::arbitrary<double>(),
                           rc::gen::element(std::numeric_limits<double>::quiet_NaN(),
                                            std::numeric_limits<double>::infinity(),
                                            -std::numeric_limits<double>::infinity(), 1e300, 0.0));
  };
  GaitCoreConfig cfg = Config();
  cfg.ik_mode = *rc::gen::element(IkMode::kClosedLoop, IkMode::kOpenLoop);
  GaitCore g(Robot(), cfg);
  LegJointArray prev = g.joints();
  for (int t = 0; t < 300; ++t) {
    MotionCommand c;
    c.walk_m = Eigen::Vector2d(any(), any());
    c.yaw_rate = any();
    c.body_velocity = Eigen::Vector3d(any(), any(), any());
    c.body_rate = Eigen::Vector3d(any(), any(), any());
    const int r = *rc::gen::inRange(0, 30);
    if (r == 0) g.RequestStand();
    if (r == 1) g.RequestSit();
    if (r == 2)
      g.SetGait({*rc::gen::element<std::string>("pair", "tripod", "wave", "x"), any(), any(),
                 *rc::gen::inRange(-5, 40)});
    g.Step(c);
    for (int i = 0; i < kNumLegs; ++i) {
      RC_ASSERT(g.joints()[i].allFinite());
      RC_ASSERT(g.kinematics().leg(i).WithinLimits(g.joints()[i]));
      RC_ASSERT((g.joints()[i] - prev[i]).cwiseAbs().maxCoeff() <=
                g.config().ik.max_joint_step_rad + 1e-12);
      RC_ASSERT(g.targets()[i].allFinite());
    }
    prev = g.joints();
  }
}

TEST(GaitCoreTest, StandUpAndSitDown) {
  GaitCore g(Robot(), Config());
  ASSERT_EQ(g.mode(), Mode::kResting);
  g.RequestStand();
  EXPECT_EQ(g.mode(), Mode::kStandingUp);
  FootArray prev = g.targets();
  bool raised = false;
  int t = 0;
  for (; t < 1000 && g.mode() != Mode::kStanding; ++t) {
    g.Step(MotionCommand{});
    EXPECT_LE(g.num_lifted(), 2);  // pair by pair: four feet always planted
    for (int i = 0; i < kNumLegs; ++i) {
      // Planted feet are never dragged: they move only vertically (the body rising).
      if (!g.lifted(i)) {
        EXPECT_LT((g.targets()[i] - prev[i]).head<2>().norm(), 1e-15) << "t=" << t << " leg " << i;
      }
    }
    if (g.targets()[0].z() == g.home_feet()[0].z() && !g.lifted(0)) raised = true;
    prev = g.targets();
  }
  EXPECT_TRUE(raised);
  ASSERT_EQ(g.mode(), Mode::kStanding);
  // 100 ticks of rise, then three re-placement swings of ceil(7 cm / 4 mm) + 1 sub-steps.
  EXPECT_EQ(t, 100 + 3 * 19);
  for (int i = 0; i < kNumLegs; ++i) EXPECT_LT((g.targets()[i] - g.home_feet()[i]).norm(), 1e-15);
  for (int s = 0; s < 10; ++s) g.Step(MotionCommand{});  // the closed loop settles
  for (int i = 0; i < kNumLegs; ++i) EXPECT_LT((g.Foot(i) - g.home_feet()[i]).norm(), 1e-9);

  g.RequestSit();
  for (t = 0; t < 1000 && g.mode() != Mode::kResting; ++t) {
    g.Step(MotionCommand{});
    EXPECT_LE(g.num_lifted(), 2);
  }
  ASSERT_EQ(g.mode(), Mode::kResting);
  for (int s = 0; s < 10; ++s) g.Step(MotionCommand{});
  for (int i = 0; i < kNumLegs; ++i) {
    EXPECT_LT((g.targets()[i] - g.rest_feet()[i]).norm(), 1e-15);
    EXPECT_LT(
        (g.joints()[i] - JointVector(Robot().rest_rad[0], Robot().rest_rad[1], Robot().rest_rad[2]))
            .norm(),
        1e-6);
  }
}

TEST(GaitCoreTest, SitWhileWalkingFinishesTheStepAndNeutralisesTheBody) {
  GaitCore g = Standing(Config());
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(0.04, 0);
  c.body_rate.x() = 0.2;
  for (int t = 0; t < 16; ++t) g.Step(c);
  ASSERT_TRUE(g.walking());
  g.RequestSit();
  int t = 0;
  for (; t < 1000 && g.mode() != Mode::kResting; ++t) g.Step(c);  // commands ignored meanwhile
  ASSERT_EQ(g.mode(), Mode::kResting);
  EXPECT_TRUE(g.body_offset().isZero(0));
  for (int i = 0; i < kNumLegs; ++i) EXPECT_LT((g.targets()[i] - g.rest_feet()[i]).norm(), 1e-15);
}

TEST(GaitCoreTest, StandUpFromAnArbitraryPoseRampsToRestFirst) {
  GaitCore g(Robot(), Config());
  LegJointArray q = Pose({0.3, 0.2, 0.5});
  g.Reset(q);
  g.RequestStand();
  LegJointArray prev = g.joints();
  for (int t = 0; t < 1000 && g.mode() != Mode::kStanding; ++t) {
    g.Step(MotionCommand{});
    for (int i = 0; i < kNumLegs; ++i)
      EXPECT_LE((g.joints()[i] - prev[i]).cwiseAbs().maxCoeff(),
                g.config().ik.max_joint_step_rad + 1e-12);
    prev = g.joints();
  }
  EXPECT_EQ(g.mode(), Mode::kStanding);
}

TEST(GaitCoreTest, GaitChangesAtTheSwingBoundary) {
  GaitCore g = Standing(Config());
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(0.02, 0);
  for (int t = 0; t < 5; ++t) g.Step(c);
  ASSERT_TRUE(g.SetGait({"tripod", 0.04, 0.02, 8}));
  EXPECT_FALSE(g.SetGait({"gallop", 0.04, 0.02, 8}));
  for (int t = 0; t < 6; ++t) g.Step(c);
  EXPECT_EQ(g.gait().name, "pair");  // the pair's swing finishes first (k = 10)
  g.Step(c);
  EXPECT_EQ(g.gait().name, "tripod");
  EXPECT_EQ(g.num_lifted(), 3);
}

TEST(GaitCoreTest, FootHeightsAreFigureFour) {
  // Lift magnitude 10, k_max 10 (foot height 0.015 m): the cumulative Eq. 4 heights of the
  // paper's Fig. 4, 5, 9, 12, 14, 15, 15, 14, 12, 9, 5, 0 mm, for leg 1's first swing.
  GaitCoreConfig cfg = Config("pair", 10);
  cfg.gait.foot_height_m = 0.015;
  GaitCore g = Standing(cfg);
  EXPECT_DOUBLE_EQ(g.lift_magnitude(), 10.0);
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(0.04, 0);
  const double expected_mm[] = {5, 9, 12, 14, 15, 15, 14, 12, 9, 5, 0};
  for (int k = 0; k <= 10; ++k) {
    g.Step(c);
    ASSERT_EQ(g.k(), k);
    EXPECT_NEAR((g.targets()[0].z() - g.home_feet()[0].z()) * 1000, expected_mm[k], 1e-12)
        << "k=" << k;
  }
}

// --- Touch-down confirmation (the pair that landed is on the ground before the next
// pair lifts). The "servo" here is a first-order lag of time constant tau behind the command,
// sampled once per tick, roughly what the XL430 model (servo_model/) does unloaded.
LegJointArray Lagged(const LegJointArray& measured, const LegJointArray& commanded, double alpha) {
  LegJointArray out;
  for (int i = 0; i < kNumLegs; ++i) out[i] = measured[i] + alpha * (commanded[i] - measured[i]);
  return out;
}

// The highest swing foot above the measured stance plane.
double WorstClearance(const GaitCore& g, const LegJointArray& measured,
                      const std::array<bool, kNumLegs>& swing) {
  std::array<bool, kNumLegs> stance;
  for (int i = 0; i < kNumLegs; ++i) stance[i] = !swing[i];
  const auto clearance = MeasuredClearance(g.kinematics(), measured, stance);
  double worst = -1;
  for (int i = 0; i < kNumLegs; ++i)
    if (swing[i]) worst = std::max(worst, clearance[i]);
  return worst;
}

TEST(GaitCoreTest, MeasuredClearanceIsTheHeightAboveTheStancePlane) {
  // Feet on a plane tilted by 0.1 rad about x and 0.05 about y, lowered 3 cm (a tilted,
  // sagging body sees the ground so): the planted feet read 0, a foot 4 mm up reads 4 mm
  // (measured along the centre frame's z, so cos-scaled by the tilt), and three feet suffice.
  const RobotKinematics kin(Robot());
  const Eigen::Matrix3d tilt = (Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()) *
                                Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()))
                                   .toRotationMatrix();
  const Eigen::Vector3d n = tilt * Eigen::Vector3d::UnitZ();
  LegJointArray q;
  for (int i = 0; i < kNumLegs; ++i) {
    Eigen::Vector3d foot = kin.leg(i).FootPosition(JointVector(0, 0.35, -0.35));
    foot.z() = 0;
    foot = tilt * foot + Eigen::Vector3d(0, 0, -0.14);  // on the tilted ground plane
    if (i == 2) foot += 0.004 * n;
    const auto ik = kin.leg(i).InverseKinematics(foot);
    ASSERT_TRUE(ik.reachable) << i;
    q[i] = ik.q;
  }
  std::array<bool, kNumLegs> stance{true, true, false, true, false, true};
  auto c = MeasuredClearance(kin, q, stance);
  for (int i : {0, 1, 3, 5}) EXPECT_NEAR(c[i], 0, 1e-9) << i;
  EXPECT_NEAR(c[4], 0, 1e-9);
  EXPECT_NEAR(c[2], 0.004 / n.z(), 1e-9);
  stance = {true, false, false, true, false, true};
  EXPECT_NEAR(MeasuredClearance(kin, q, stance)[2], 0.004 / n.z(), 1e-9);
  stance = {true, false, false, true, false, false};
  EXPECT_TRUE(std::isnan(MeasuredClearance(kin, q, stance)[2]));
}

TEST(GaitCoreTest, SwingWaitsForItsFeetToBeMeasuredDown) {
  GaitCoreConfig cfg = Config();
  GaitCore g = Standing(cfg);
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(0.04, 0);
  const double alpha = 1 - std::exp(-(1.0 / 50) / 0.05);  // tau = 50 ms at 50 Hz
  LegJointArray measured = g.joints();
  int waits_seen = 0;
  for (int t = 0; t < 200; ++t) {
    g.SetMeasured(&measured);
    const int phase_before = g.phase();
    const bool was_at_end = g.swinging() && g.k() == cfg.gait.k_max;
    std::array<bool, kNumLegs> legs{};
    for (int i = 0; i < kNumLegs; ++i) legs[i] = g.lifted(i);
    const double worst = WorstClearance(g, measured, legs);  // as measured before this tick
    const FootArray before = g.targets();
    g.Step(c);
    if (was_at_end) {
      if (worst > cfg.touchdown_tolerance_m) {
        // Not down yet: the same swing goes on waiting, the same feet count as lifted, nobody
        // else lifts, the stance does not push.
        ++waits_seen;
        EXPECT_TRUE(g.awaiting_touchdown()) << t;
        EXPECT_EQ(g.phase(), phase_before) << t;
        EXPECT_EQ(g.k(), cfg.gait.k_max) << t;
        for (int i = 0; i < kNumLegs; ++i) {
          EXPECT_EQ(g.lifted(i), legs[i]) << t;
          EXPECT_EQ((g.targets()[i] - before[i]).norm(), 0) << t;
        }
      } else {
        EXPECT_FALSE(g.awaiting_touchdown()) << t;
        EXPECT_NE(g.phase(), phase_before) << t;  // the next pair is under way
        EXPECT_EQ(g.k(), 0) << t;
      }
    }
    measured = Lagged(measured, g.joints(), alpha);
  }
  // A 50 ms lag leaves a landing foot millimetres up for several ticks at every touch-down.
  EXPECT_GT(waits_seen, 10);
  EXPECT_EQ(g.touchdown_wait_count(), waits_seen);
  EXPECT_EQ(g.touchdown_timeout_count(), 0);
}

TEST(GaitCoreTest, TouchdownWaitEndsAtTheTimeout) {
  GaitCoreConfig cfg = Config();
  cfg.touchdown_timeout_ticks = 4;
  GaitCore g = Standing(cfg);
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(0.04, 0);
  LegJointArray stuck = g.joints();  // measured: the pose before lift-off, lifted 2 cm
  for (int t = 0; t <= cfg.gait.k_max; ++t) g.Step(c);
  for (int i = 0; i < kNumLegs; ++i)
    if (g.lifted(i))
      stuck[i] = g.kinematics().leg(i).InverseKinematics(g.Foot(i) + Eigen::Vector3d(0, 0, 0.02)).q;
  for (int wait = 1; wait <= 4; ++wait) {
    g.SetMeasured(&stuck);
    g.Step(c);
    EXPECT_TRUE(g.awaiting_touchdown()) << wait;
  }
  g.SetMeasured(&stuck);
  g.Step(c);
  EXPECT_FALSE(g.awaiting_touchdown());
  EXPECT_EQ(g.k(), 0);
  EXPECT_EQ(g.touchdown_wait_count(), 4);
  EXPECT_EQ(g.touchdown_timeout_count(), 1);
}

TEST(GaitCoreTest, WithoutAMeasurementOrWithTheWaitOffTheTimingIsThePapers) {
  GaitCoreConfig off = Config();
  off.touchdown_timeout_ticks = 0;
  GaitCore plain = Standing(Config()), disabled = Standing(off), unmeasured = Standing(Config());
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(0.03, 0.01);
  c.body_rate = Eigen::Vector3d(0, 0.1, 0);
  LegJointArray far = plain.joints();
  for (auto& q : far) q = JointVector(0.3, 1.0, -1.0);  // "measured" nowhere near the command
  for (int t = 0; t < 100; ++t) {
    plain.Step(c);
    disabled.SetMeasured(&far);
    disabled.Step(c);
    unmeasured.SetMeasured(nullptr);
    unmeasured.Step(c);
    ASSERT_EQ(disabled.joints(), plain.joints()) << t;
    ASSERT_EQ(unmeasured.joints(), plain.joints()) << t;
  }
  EXPECT_EQ(disabled.touchdown_wait_count(), 0);
}

TEST(GaitCoreTest, BodyManipulationGoesOnDuringATouchdownWait) {
  GaitCoreConfig cfg = Config();
  GaitCore g = Standing(cfg);
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(0.04, 0);
  for (int t = 0; t <= cfg.gait.k_max; ++t) g.Step(c);
  LegJointArray up = g.joints();
  for (int i = 0; i < kNumLegs; ++i)
    if (g.lifted(i))
      up[i] = g.kinematics().leg(i).InverseKinematics(g.Foot(i) + Eigen::Vector3d(0, 0, 0.005)).q;
  c.body_velocity = Eigen::Vector3d(0, 0, 0.02);
  const double z0 = g.body_offset()[2];
  g.SetMeasured(&up);
  g.Step(c);
  ASSERT_TRUE(g.awaiting_touchdown());
  EXPECT_NEAR(g.body_offset()[2] - z0, 0.02 / cfg.control_rate_hz, 1e-15);
}

RC_GTEST_PROP(GaitCoreProp, LaggingServosNeverLeaveFewerThanTheStanceOnTheGround, ()) {
  // Whatever the lag (up to 100 ms) and the walk, each swing ends only with its feet measured
  // within the tolerance of the ground or at the timeout; exactly the table's legs are lifted
  // at every tick; the joints move at most the servo's one-tick travel; all finite.
  const std::string gait = *rc::gen::element<std::string>("pair", "tripod", "wave");
  GaitCoreConfig cfg = Config(gait, *rc::gen::inRange(3, 15));
  GaitCore g = Standing(cfg);
  const double tau = *Uniform(0.0, 0.1);
  const double alpha = tau == 0 ? 1.0 : 1 - std::exp(-(1.0 / cfg.control_rate_hz) / tau);
  const int expected = gait == "pair" ? 2 : gait == "tripod" ? 3 : 1;
  MotionCommand c;
  c.walk_m = *WalkVector(cfg.gait.stride_m);
  c.yaw_rate = *Uniform(-0.3, 0.3);
  LegJointArray measured = g.joints(), prev = g.joints();
  for (int t = 0; t < 300; ++t) {
    const bool at_end = g.swinging() && g.k() == g.gait().k_max;
    std::array<bool, kNumLegs> legs{};
    for (int i = 0; i < kNumLegs; ++i) legs[i] = g.lifted(i);
    const double worst = WorstClearance(g, measured, legs);
    const int64_t timeouts = g.touchdown_timeout_count();
    g.SetMeasured(&measured);
    g.Step(c);
    if (at_end && !g.awaiting_touchdown())  // the swing ended: landed, or it timed out
      RC_ASSERT(worst <= cfg.touchdown_tolerance_m || g.touchdown_timeout_count() == timeouts + 1);
    if (at_end && g.awaiting_touchdown()) RC_ASSERT(worst > cfg.touchdown_tolerance_m);
    RC_ASSERT(g.num_lifted() == expected);
    for (int i = 0; i < kNumLegs; ++i) {
      RC_ASSERT(g.joints()[i].allFinite());
      RC_ASSERT((g.joints()[i] - prev[i]).cwiseAbs().maxCoeff() <=
                cfg.ik.max_joint_step_rad + 1e-12);
    }
    prev = g.joints();
    measured = Lagged(measured, g.joints(), alpha);
  }
}

// --- Stance re-centring.
double WorstOffsetFromHome(const GaitCore& g) {
  double worst = 0;
  for (int i = 0; i < kNumLegs; ++i)
    worst = std::max(worst, (g.targets()[i] - g.home_feet()[i]).head<2>().norm());
  return worst;
}

RC_GTEST_PROP(GaitCoreProp, RecentringKeepsTheStanceHomeWhateverTheStickDoes, ()) {
  // A driver moving the stick every few ticks (walk vector and yaw rate), for 100 s: with
  // Table II alone the stance wanders off without bound (0.2 m after 40 s, 0.8 m after
  // 400 s, joints saturated: the next test); re-centred, it stays bounded by the gait's own
  // range: a foot lands up to half a stride and half a swing's turn ahead of home, and the
  // pushes of a reversed command carry it a stride and a turn the other way. Bound: 1.5 x
  // (stride + turn of a swing at the home radius); a sweep of every gait, k_max 4..14 and
  // stick periods 1..29 ticks reached 1.37 x.
  const std::string gait = *rc::gen::element<std::string>("pair", "tripod", "wave");
  GaitCoreConfig cfg = Recentring(gait, *rc::gen::inRange(4, 15));
  GaitCore g = Standing(cfg);
  const int every = *rc::gen::inRange(1, 30);
  MotionCommand c;
  double worst = 0;
  for (int t = 0; t < 5000; ++t) {
    if (t % every == 0) {
      c.walk_m = *WalkVector(cfg.gait.stride_m);
      c.yaw_rate = *Uniform(-0.5, 0.5);
    }
    g.Step(c);
    worst = std::max(worst, WorstOffsetFromHome(g));
  }
  const double turn =
      0.5 * (cfg.gait.k_max + 1) / cfg.control_rate_hz * g.home_feet()[0].head<2>().norm();
  RC_LOG() << "worst " << worst << " m, k_max " << cfg.gait.k_max << ", every " << every
           << ", saturated " << g.saturation_count() << "\n";
  RC_ASSERT(worst <= 1.5 * (cfg.gait.stride_m + turn));
  // A joint may touch its limit for a tick or two when a foot sits at the workspace's edge
  // (1-3 joint-ticks in 1 of ~200 runs); Table II alone saturates thousands (next test).
  RC_ASSERT(g.saturation_count() <= 10);
}

TEST(GaitCoreTest, WithoutRecentringTheSameStickWalksTheStanceAway) {
  // The same kind of driving as above with the paper's Table II alone: the reason for it.
  GaitCore g = Standing(Config());
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  MotionCommand c;
  for (int t = 0; t < 2000; ++t) {
    if (t % 7 == 0) {
      c.walk_m = Eigen::Vector2d(u(rng), u(rng)) * 0.04 / std::sqrt(2.0);
      c.yaw_rate = 0.3 * u(rng);
    }
    g.Step(c);
  }
  EXPECT_GT(WorstOffsetFromHome(g), 0.1);
  EXPECT_GT(g.saturation_count(), 1000);
}

RC_GTEST_PROP(GaitCoreProp, RecentredSteadyWalkingIsTableII, ()) {
  // Once centred, a steady command moves the feet exactly as Table II does: lifted +V (and
  // +psi) per swing, pushers -V/(n-1); the body advances n/(n-1) V per cycle; and the feet
  // range over home +- V/2.
  const std::string gait = *rc::gen::element<std::string>("pair", "tripod", "wave");
  const int k_max = *rc::gen::inRange(2, 20);
  GaitCore g = Standing(Recentring(gait, k_max));
  const int n = g.table().num_phases();
  MotionCommand c;
  c.walk_m = *WalkVector(Robot().gait.stride_m);
  for (int t = 0; t < 4 * n * (k_max + 1); ++t) g.Step(c);  // converge (bounded budget)
  for (int phase = 0; phase < 2 * n; ++phase) {
    const FootArray before = g.targets();
    const int p = (g.swinging() && g.k() == k_max) ? (g.phase() + 1) % n : g.phase();
    for (int t = 0; t <= k_max; ++t) g.Step(c);
    for (int i = 0; i < kNumLegs; ++i) {
      const Eigen::Vector2d moved = (g.targets()[i] - before[i]).head<2>();
      const Eigen::Vector2d expected =
          g.table().phases[p][i] ? c.walk_m : Eigen::Vector2d(-c.walk_m / (n - 1));
      RC_ASSERT((moved - expected).norm() < 1e-9);
      RC_ASSERT((g.targets()[i] - g.home_feet()[i]).head<2>().norm() <=
                0.5 * c.walk_m.norm() + 1e-9);
    }
  }
}

RC_GTEST_PROP(GaitCoreProp, RecentringBoundsALiftedFootsStepAndTheJointSteps, ()) {
  GaitCoreConfig cfg = Recentring("pair", *rc::gen::inRange(4, 20));
  GaitCore g = Standing(cfg);
  // Per sub-step: Table II's V / k_max and psi / k_max of arc, plus the correction's budget.
  const int km = cfg.gait.k_max;
  const double max_h = (1 + cfg.recentre_step_fraction) * cfg.gait.stride_m / km + 1e-12;
  MotionCommand c;
  FootArray prev = g.targets();
  LegJointArray prev_q = g.joints();
  for (int t = 0; t < 400; ++t) {
    if (*rc::gen::inRange(0, 4) == 0) {
      c.walk_m = *WalkVector(cfg.gait.stride_m);
      c.yaw_rate = *Uniform(-0.5, 0.5);
    }
    g.Step(c);
    for (int i = 0; i < kNumLegs; ++i) {
      const double psi = std::abs(c.yaw_rate) * (km + 1) / cfg.control_rate_hz;
      RC_ASSERT((g.targets()[i] - prev[i]).head<2>().norm() <=
                max_h + prev[i].head<2>().norm() * psi / km);
      RC_ASSERT((g.joints()[i] - prev_q[i]).cwiseAbs().maxCoeff() <=
                cfg.ik.max_joint_step_rad + 1e-12);
    }
    prev = g.targets();
    prev_q = g.joints();
  }
}

TEST(GaitCoreTest, RecentringStopsStillComeDownVertically) {
  GaitCore g = Standing(Recentring());
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(0.03, -0.02);
  c.yaw_rate = 0.4;
  for (int t = 0; t < 37; ++t) g.Step(c);
  ASSERT_TRUE(g.swinging());
  const FootArray at_stop = g.targets();
  for (int t = 0; t <= 11; ++t) {
    g.Step(MotionCommand{});
    for (int i = 0; i < kNumLegs; ++i)
      EXPECT_EQ((g.targets()[i] - at_stop[i]).head<2>().norm(), 0) << t;
  }
  EXPECT_FALSE(g.swinging());
}

}  // namespace
}  // namespace hexapod::gait
