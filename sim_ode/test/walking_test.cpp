// Tests sim_ode/simulator.cpp walking: the simulator core driven in lockstep, in one process,
// by the real gait controller core (gait_controller/controller.h), exactly as hexapod-sim
// --lockstep and hexapod-gait exchange messages over the bus: joint state of tick n in,
// joint command with state_tick n out, one control period simulated. Deterministic.
//
// 20 pair-gait cycles with V = 0.04 m move the body 1.5 V per cycle within 15%, also
// sideways and diagonally; exactly the lifted pair is out of contact; turning with a yaw rate
// changes the heading in the commanded sense. "Lifted" is the controller's swing, which ends
// when its feet are measured down (touch-down confirmation, gait_controller/gait_core.h):
// during that wait the landing feet may touch; at every other tick a swing foot touching, a
// stance foot more than 1 mm up, or a link on the ground is counted and fails the test.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "gait_controller/controller_lcm.h"
#include "sim_ode/sim_lcm.h"
#include "sim_ode/simulator.h"
#include "teleop/command_script.h"

namespace hexapod::sim {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(DefaultConfigPath());
  return d;
}

// The simulator and the controller, exchanging messages tick by tick.
class Lockstep {
 public:
  Lockstep()
      : sim_(Robot(), LoadSimConfig(DefaultSimConfigPath())),
        controller_(Robot(), gait::ControllerConfig::FromDescription(Robot())) {}

  /// One exchange: the state of the current tick to the controller (with the teleop command,
  /// if any), its answer to the simulator, one period simulated.
  void Step(const teleop_cmd_t* teleop) {
    const int64_t n = sim_.tick();
    joint_state_t state = ToJointState(sim_.observation());
    state.seq = n;
    controller_.OnJointState(state);
    if (teleop) controller_.OnTeleop(*teleop);
    const joint_cmd_t cmd = controller_.Tick(n, SimMicros(sim_.time_s()), n);
    status_ = controller_.Status();
    if (controller_.started()) {
      ASSERT_EQ(cmd.state_tick, n);
      ASSERT_NE(sim_.ApplyCommand(FromLcm(cmd)), CommandResult::kRejected);
    }
    sim_.StepPeriod();
  }

  /// Sends the same driving command for one tick (a new seq each tick, as teleop does).
  void Drive(double vx, double vy, double yaw_rate) {
    teleop_cmd_t t{};
    t.sender = "walking-test";
    t.seq = ++seq_;
    t.utime = SimMicros(sim_.time_s());
    t.walk_m[0] = vx;
    t.walk_m[1] = vy;
    t.yaw_rate = yaw_rate;
    t.mode_request = teleop_cmd_t::MODE_NONE;
    Step(&t);
  }

  Simulator& sim() { return sim_; }
  const gait::ControllerLcm& controller() const { return controller_; }
  const gait_status_t& status() const { return status_; }

 private:
  Simulator sim_;
  gait::ControllerLcm controller_;
  gait_status_t status_{};
  int64_t seq_ = 0;
};

double Yaw(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

constexpr double kAirborneM = 1e-3;  // m of clearance above which a foot counts as in the air

struct WalkResult {
  Eigen::Vector2d displacement = Eigen::Vector2d::Zero();  // m, in the start body frame
  double heading_change = 0;                               // rad, + counter-clockwise
  int swings = 0;
  double cycle_s = 0;  // s, one gait cycle
  double swing_s = 0;  // s, one swing (k = 0..k_max)
  int64_t swing_ticks = 0;
  // Contact against the controller's `lifted`, counted per leg-tick while walking:
  int64_t lifted_touching = 0;  // a lifted foot on the ground
  int64_t stance_in_air = 0;    // a foot neither lifted now nor in the previous swing, in the air
  int64_t landing_in_air = 0;   // a foot of the previous swing, commanded down, still in the air
  int64_t not_exactly_lifted = 0;  // ticks at which the feet off the ground != the lifted pair
  std::array<int, 32> landing_late_by_k{};  // landing_in_air per sub-step k of the next swing
  double max_tilt = 0;
  int64_t non_foot_contact_steps = 0;  // physics steps in which a link or the body touched
};

// Stands (measured home pose, arms with a neutral command), walks for `cycles` gait cycles
// with the given command, stops with 1 s of neutral commands so the last swing lands, and
// measures what the body did. Contact is judged at the end of each control period (the
// contact of its last physics step) against the `lifted` flags of the command for it.
WalkResult Walk(double vx, double vy, double yaw_rate, int cycles) {
  Lockstep rig;
  for (int i = 0; i < 10; ++i) rig.Drive(0, 0, 0);  // start standing, arm the driver
  EXPECT_TRUE(rig.controller().started());
  EXPECT_EQ(rig.status().mode, gait_status_t::MODE_STANDING);
  const Pose start = rig.sim().observation().truth.body;

  WalkResult r;
  const int target_swings = cycles * rig.status().num_phases;
  double yaw_prev = Yaw(start.orientation);
  int last_k = -1;
  std::array<bool, kNumLegs> previous_swing{};  // legs of the swing before the current one
  std::array<bool, kNumLegs> current_swing{};
  auto track_yaw = [&](const Observation& o) {
    const double yaw = Yaw(o.truth.body.orientation);
    r.heading_change += std::remainder(yaw - yaw_prev, 2 * std::numbers::pi);
    yaw_prev = yaw;
  };
  for (int guard = 0; r.swings < target_swings && guard < 100000; ++guard) {
    rig.Drive(vx, vy, yaw_rate);
    const gait_status_t& st = rig.status();
    const Observation& o = rig.sim().observation();  // the end of the period just commanded
    track_yaw(o);
    if (!st.walking) continue;
    if (st.k == 0) {  // a new swing: the one before becomes "previous"
      previous_swing = current_swing;
      for (int leg = 0; leg < kNumLegs; ++leg) current_swing[leg] = st.lifted[leg];
    }
    if (st.k == st.k_max && last_k != st.k_max) ++r.swings;
    last_k = st.k;
    ++r.swing_ticks;
    bool exact = true;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      // "Touching": the simulator's contact flag. "In the air": the foot's underside more
      // than 1 mm above the ground. In between, a planted foot of the statically
      // indeterminate four-foot stance may unload and hover a few tenths of a millimetre
      // while the body rocks; that is standing, not stepping.
      const double clearance = o.truth.foot_position[leg].z() - Robot().foot_radius_m;
      const bool lifted = st.lifted[leg], touching = o.truth.foot_contact[leg];
      const bool in_air = !touching && clearance > kAirborneM;
      if (lifted ? (!in_air && !st.awaiting_touchdown) : in_air) exact = false;
      if (lifted && touching && !st.awaiting_touchdown) ++r.lifted_touching;
      if (!lifted && in_air && !previous_swing[leg]) ++r.stance_in_air;
      if (!lifted && in_air && previous_swing[leg]) {
        ++r.landing_in_air;
        ++r.landing_late_by_k[std::min(st.k, 31)];
      }
    }
    if (!exact) ++r.not_exactly_lifted;
  }
  EXPECT_EQ(r.swings, target_swings);
  r.swing_s = (rig.status().k_max + 1) * rig.sim().period_s();
  r.cycle_s = rig.status().num_phases * r.swing_s;
  for (int i = 0; i < 50; ++i) {
    rig.Drive(0, 0, 0);
    track_yaw(rig.sim().observation());
  }
  const Pose end = rig.sim().observation().truth.body;
  r.displacement = (start.orientation.conjugate() * (end.position - start.position)).head<2>();
  r.max_tilt = rig.sim().statistics().max_tilt_rad;
  r.non_foot_contact_steps = rig.sim().statistics().non_foot_contact_steps;
  for (int leg = 0; leg < kNumLegs; ++leg)
    EXPECT_TRUE(rig.sim().observation().truth.foot_contact[leg]) << leg + 1;
  return r;
}

void PrintContact(const char* name, const WalkResult& r) {
  std::printf(
      "%s: %lld walking ticks, not exactly the lifted pair off the ground in %lld; lifted feet "
      "touching %lld, "
      "stance feet in the air %lld, landing feet still in the air %lld (by sub-step k of the next "
      "swing:",
      name, static_cast<long long>(r.swing_ticks), static_cast<long long>(r.not_exactly_lifted),
      static_cast<long long>(r.lifted_touching), static_cast<long long>(r.stance_in_air),
      static_cast<long long>(r.landing_in_air));
  for (int k = 0; k < 12; ++k) std::printf(" %d", r.landing_late_by_k[k]);
  std::printf(")\n");
}

void ExpectWalk(const char* name, double vx, double vy) {
  const int cycles = 20;
  const WalkResult r = Walk(vx, vy, 0.0, cycles);
  const Eigen::Vector2d expected = Eigen::Vector2d(vx, vy) * 1.5 * cycles;  // 1.5 V per cycle
  std::printf(
      "%s: displacement %.4f %.4f m (expected %.4f %.4f, error %.1f%%), heading %+.4f rad, tilt "
      "%.4f rad\n",
      name, r.displacement.x(), r.displacement.y(), expected.x(), expected.y(),
      100 * (r.displacement - expected).norm() / expected.norm(), r.heading_change, r.max_tilt);
  PrintContact(name, r);
  // Within 15% of the kinematic expectation, in the commanded direction.
  EXPECT_LT((r.displacement - expected).norm(), 0.15 * expected.norm()) << name;
  // Straight means straight: less than 0.1 rad (6 degrees) of heading change over 1.2 m.
  EXPECT_LT(std::abs(r.heading_change), 0.1) << name;
  EXPECT_LT(r.max_tilt, 0.05) << name;
  // Exactly the lifted pair is out of contact. At every walking tick the feet of the
  // swing are off the ground (from the end of their lift-off tick until their touch-down is
  // confirmed) and every other foot is on it; only the feet touch the ground.
  EXPECT_EQ(r.not_exactly_lifted, 0) << name;
  EXPECT_EQ(r.lifted_touching, 0) << name;
  EXPECT_EQ(r.stance_in_air, 0) << name;
  EXPECT_EQ(r.landing_in_air, 0) << name;
  EXPECT_EQ(r.non_foot_contact_steps, 0) << name;
}

TEST(WalkingTest, ForwardTwentyCycles) { ExpectWalk("forward", 0.04, 0.0); }

TEST(WalkingTest, SidewaysTwentyCycles) { ExpectWalk("sideways", 0.0, 0.04); }

TEST(WalkingTest, DiagonalTwentyCycles) {
  const double v = 0.04 / std::sqrt(2.0);
  ExpectWalk("diagonal", v, -v);  // forward and to the right
}

TEST(WalkingTest, TurningChangesTheHeadingInTheCommandedSense) {
  for (double rate : {0.3, -0.3}) {
    const int cycles = 5;
    const WalkResult r = Walk(0.0, 0.0, rate, cycles);
    // Kinematic expectation (gait_controller/README.md): a swing turns the lifted feet by
    // psi = rate * swing duration, the body turns psi / 2 per phase of the pair gait, 1.5 psi
    // per cycle.
    const double expected = 1.5 * rate * r.swing_s * cycles;
    std::printf(
        "turn %+.1f rad/s: heading change %+.4f rad (expected %+.4f), displacement %.4f %.4f m\n",
        rate, r.heading_change, expected, r.displacement.x(), r.displacement.y());
    EXPECT_GT(r.heading_change * rate, 0.0) << "yaw rate " << rate;
    EXPECT_NEAR(r.heading_change, expected, 0.15 * std::abs(expected)) << "yaw rate " << rate;
    EXPECT_LT(r.displacement.norm(), 0.02) << "turning on the spot";
    EXPECT_EQ(r.not_exactly_lifted, 0);
    EXPECT_EQ(r.landing_in_air, 0);
    EXPECT_EQ(r.non_foot_contact_steps, 0);
  }
}

TEST(WalkingTest, DemoMissionFromRest) {
  // The main job's mission (missions/demo.txt) from the rest pose: stand up, walk, change
  // direction mid-step, turn, the body poses of Figs. 5-7, sit down. Played as teleop does
  // with --sim-clock (the command in force at each tick's sim time, a new seq per tick).
  const teleop::CommandScript script =
      teleop::LoadCommandScript(std::string(HEXAPOD_SOURCE_DIR) + "/missions/demo.txt");
  Simulator sim(Robot(), LoadSimConfig(DefaultSimConfigPath()), StartPose::kRest);
  gait::ControllerLcm controller(Robot(), gait::ControllerConfig::FromDescription(Robot()));
  const double rest_height = sim.observation().truth.body.position.z();
  const double home_height = StandingHeight(Robot(), UniformPose(Robot().home_rad));
  double max_height = 0, x_at_4s = 0, x_at_9s = 0;
  int64_t rejected = 0;
  while (sim.time_s() < script.end_s) {
    const int64_t n = sim.tick();
    joint_state_t state = ToJointState(sim.observation());
    state.seq = n;
    controller.OnJointState(state);
    teleop_cmd_t t = teleop::CommandAt(script, sim.time_s());
    t.seq = n + 1;
    t.sender = "script";
    t.utime = SimMicros(sim.time_s());
    controller.OnTeleop(t);
    const joint_cmd_t cmd = controller.Tick(n, t.utime, n);
    if (controller.started() && sim.ApplyCommand(FromLcm(cmd)) == CommandResult::kRejected)
      ++rejected;
    sim.StepPeriod();
    const Observation& o = sim.observation();
    max_height = std::max(max_height, o.truth.body.position.z());
    if (std::abs(sim.time_s() - 4.0) < 1e-9) x_at_4s = o.truth.body.position.x();
    if (std::abs(sim.time_s() - 9.1) < 1e-9) x_at_9s = o.truth.body.position.x();
  }
  const Statistics& st = sim.statistics();
  std::printf(
      "demo mission: %.1f s, height %.4f .. %.4f m, forward %.4f m in 4.0..9.1 s, distance %.3f m, "
      "heading %+.3f rad, max tilt %.3f rad, clamped %lld\n",
      st.sim_time_s, st.min_height_m, st.max_height_m, x_at_9s - x_at_4s, st.distance_m,
      st.heading_change_rad, st.max_tilt_rad,
      static_cast<long long>(sim.counters().clamped_joints));
  EXPECT_EQ(rejected, 0);
  EXPECT_GT(max_height, home_height - 0.01);  // it stood up (and up 1 cm more in Fig. 5)
  // 4.0 .. 9.1 s forward at V = 0.04: 5.1 s / 0.66 s = 7.7 cycles of 6 cm, minus the start-up.
  EXPECT_GT(x_at_9s - x_at_4s, 0.3);
  EXPECT_LT(st.max_tilt_rad, 0.35);  // the 0.2 rad tilts of Fig. 6, nothing more
  EXPECT_NEAR(sim.observation().truth.body.position.z(), rest_height, 0.01);  // sat down again
}

}  // namespace
}  // namespace hexapod::sim
