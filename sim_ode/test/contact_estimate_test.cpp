// Touch-down by load: the contact estimator (gait_controller/contact_estimator.h) fed the
// simulator's joint states while the controller walks it in lockstep, against the contacts
// of the simulator's ground truth; and the controller publishes the same estimate.

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "gait_controller/contact_estimator.h"
#include "gait_controller/controller_lcm.h"
#include "sim_ode/lockstep_walk.h"
#include "sim_ode/sim_lcm.h"
#include "sim_ode/simulator.h"

namespace hexapod::sim {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return d;
}

struct Record {
  std::vector<std::array<bool, kNumLegs>> truth, estimate;
  std::vector<std::array<double, kNumLegs>> share;
};

Record Walk(double seconds, const Terrain& terrain = {}, double foot_height_m = 0) {
  const RobotDescription& robot = Robot();
  Simulator sim(robot, LoadSimConfig(DefaultSimConfigPath()), StartPose::kHome, terrain);
  gait::ControllerLcm controller(robot, gait::ControllerConfig::FromDescription(robot));
  const RobotKinematics kin(robot);
  gait::ContactEstimator estimator(kin, gait::ContactConfig{});
  Record r;
  int64_t rejected = 0;
  const int64_t end = std::llround(seconds * robot.gait.control_rate_hz);
  for (int64_t n = 0; n < end; ++n) {
    const gait::JointMeasurement m = gait::FromLcm(ToJointState(sim.observation()));
    estimator.Update(m.position, m.effort, m.valid);
    r.truth.push_back(sim.observation().truth.foot_contact);
    r.estimate.push_back(estimator.contacts());
    r.share.push_back(estimator.shares());
    teleop_cmd_t t{};
    t.sender = "contact";
    t.walk_m[0] = n >= 10 ? robot.gait.stride_m : 0;
    t.foot_height_m = foot_height_m;  // 0: keep the description's
    LockstepTick(sim, controller, n, t, &rejected);
    // The controller's own estimator, fed the same state, says the same.
    const gait_status_t st = controller.Status();
    for (int leg = 0; leg < kNumLegs; ++leg)
      EXPECT_EQ(st.foot_contact[leg] != 0, r.estimate.back()[leg]);
  }
  EXPECT_EQ(rejected, 0);
  return r;
}

struct Agreement {
  int touchdowns = 0, within_one = 0, liftoffs = 0, lift_within_one = 0, false_events = 0;
};

// Touch-downs and lift-offs of the truth matched by the estimate within one tick, and
// estimated events with no true one within two, after the first second.
Agreement Score(const Record& r, const char* what) {
  int touchdowns = 0, within_one = 0, liftoffs = 0, lift_within_one = 0, false_events = 0;
  int64_t disagree_ticks = 0, ticks = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    auto event = [&](const std::vector<std::array<bool, kNumLegs>>& s, size_t n, bool down) {
      return n > 0 && s[n][leg] == down && s[n - 1][leg] != down;
    };
    auto near = [&](const std::vector<std::array<bool, kNumLegs>>& s, size_t n, bool down,
                    int reach) {
      for (int d = -reach; d <= reach; ++d) {
        const int64_t k = static_cast<int64_t>(n) + d;
        if (k > 0 && k < static_cast<int64_t>(s.size()) && event(s, k, down)) return true;
      }
      return false;
    };
    for (size_t n = 50; n < r.truth.size(); ++n) {  // after the first second
      ++ticks;
      disagree_ticks += r.truth[n][leg] != r.estimate[n][leg];
      for (bool down : {true, false}) {
        if (event(r.truth, n, down)) {
          (down ? touchdowns : liftoffs) += 1;
          if (near(r.estimate, n, down, 1)) (down ? within_one : lift_within_one) += 1;
        }
        if (event(r.estimate, n, down) && !near(r.truth, n, down, 2)) ++false_events;
      }
    }
  }
  std::printf(
      "%s: touch-downs %d, by load within one tick %d; lift-offs %d, within one tick %d; "
      "false events %d; ticks disagreeing %lld of %lld\n",
      what, touchdowns, within_one, liftoffs, lift_within_one, false_events,
      static_cast<long long>(disagree_ticks), static_cast<long long>(ticks));
  return {touchdowns, within_one, liftoffs, lift_within_one, false_events};
}

TEST(ContactEstimateTest, TouchDownByLoadAgreesWithTheTruth) {
  const Agreement a = Score(Walk(12.0), "flat");
  EXPECT_GT(a.touchdowns, 50);
  EXPECT_GE(a.within_one, 0.99 * a.touchdowns);  // the done-when of touch-down by load
  EXPECT_GE(a.lift_within_one, 0.95 * a.liftoffs);
  EXPECT_LE(a.false_events, 1);
}

TEST(ContactEstimateTest, OnRoughGroundToo) {
  const Terrain rough =
      LoadTerrain(std::string(HEXAPOD_SOURCE_DIR) + "/missions/terrain/rough.toml");
  const Agreement a = Score(Walk(14.0, rough, 0.035), "rough");
  EXPECT_GT(a.touchdowns, 50);
  // Measured: 98 of 124 (the true contact flickers on the bumps; 35 estimated events have no
  // true one near). A floor against regressions, not the goal.
  EXPECT_GE(a.within_one, 0.7 * a.touchdowns);
}

}  // namespace
}  // namespace hexapod::sim
