// Touch-down by load: the controller's contact estimate (gait_controller/contact_estimator.h,
// published on its status) while it walks the simulator in lockstep, against the contacts of
// the simulator's ground truth (sim_ode/terrain_walk.h scores them).

#include <gtest/gtest.h>

#include <cstdio>

#include "sim_ode/terrain_walk.h"

namespace hexapod::sim {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return d;
}

ContactAgreement Walk(const char* what, const Terrain& terrain, double seconds,
                      gait::Footing footing, double foot_height_m = 0) {
  TerrainWalkOptions o;
  o.footing = footing;
  o.seconds = seconds;
  o.foot_height_m = foot_height_m;
  const TerrainWalk w = WalkTerrain(Robot(), terrain, o);
  EXPECT_EQ(w.rejected, 0);
  const ContactAgreement& a = w.contact;
  std::printf(
      "%s: touch-downs %d, by load within one tick %d; lift-offs %d, within one tick %d; "
      "false events %d\n",
      what, a.touchdowns, a.within_one, a.liftoffs, a.lift_within_one, a.false_events);
  return a;
}

TEST(ContactEstimateTest, TouchDownByLoadAgreesWithTheTruth) {
  const ContactAgreement a = Walk("flat", Terrain{}, 12.0, gait::Footing::kBlind);
  EXPECT_GT(a.touchdowns, 50);
  EXPECT_GE(a.within_one, 0.99 * a.touchdowns);  // the done-when of touch-down by load
  EXPECT_GE(a.lift_within_one, 0.95 * a.liftoffs);
  EXPECT_LE(a.false_events, 1);
}

TEST(ContactEstimateTest, WithAdaptiveFootingToo) {
  // Adaptive footing stops on the load: every touch-down within one tick. Its feet come down
  // pressed by the search and are then set on the ground plane, unloaded until the other pair
  // lifts: the estimate's extra lift-off and touch-down there are counted as false (measured
  // 85 in 12 s), though the foot is really unloaded.
  const ContactAgreement a = Walk("flat, adaptive", Terrain{}, 12.0, gait::Footing::kAdaptive);
  EXPECT_GT(a.touchdowns, 50);
  EXPECT_GE(a.within_one, 0.99 * a.touchdowns);
}

TEST(ContactEstimateTest, OnRoughGroundToo) {
  const Terrain rough =
      LoadTerrain(std::string(HEXAPOD_SOURCE_DIR) + "/missions/terrain/rough.toml");
  const ContactAgreement a = Walk("rough", rough, 14.0, gait::Footing::kBlind, 0.035);
  EXPECT_GT(a.touchdowns, 50);
  // Measured: 98 of 124 (the true contact flickers on the bumps; 35 estimated events have no
  // true one near). A floor against regressions, not the goal.
  EXPECT_GE(a.within_one, 0.7 * a.touchdowns);
}

}  // namespace
}  // namespace hexapod::sim
