// Adaptive footing (hexapod-gait --footing adaptive) walking the simulator in lockstep, against
// the paper's blind footing and the simulator's ground truth: flat ground as before, a 3 cm
// step up and down, the 10 degree slope levelled, rough ground. The figures of the terrain
// benchmark (sim_ode/bench/terrain_bench) for one case each; every run repeats bit for bit.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sim_ode/terrain_walk.h"

namespace hexapod::sim {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return d;
}

TerrainWalk Walk(const Terrain& terrain, TerrainWalkOptions o) {
  const TerrainWalk w = WalkTerrain(Robot(), terrain, o);
  EXPECT_EQ(w.rejected, 0);
  EXPECT_EQ(WalkTerrain(Robot(), terrain, o).truth_hash, w.truth_hash) << "repeat differs";
  return w;
}

TerrainWalkOptions Options(gait::Footing footing, double seconds) {
  TerrainWalkOptions o;
  o.footing = footing;
  o.seconds = seconds;
  return o;
}

TEST(AdaptiveFootingTest, OnFlatGroundItWalksAsTheBlindFootingDoes) {
  const TerrainWalk blind = Walk(Terrain{}, Options(gait::Footing::kBlind, 12));
  const TerrainWalk adaptive = Walk(Terrain{}, Options(gait::Footing::kAdaptive, 12));
  std::printf("flat: blind %.3f m, adaptive %.3f m (tilt %.4f, slip %.4f m, waits %lld)\n",
              blind.travelled_m, adaptive.travelled_m, adaptive.max_tilt_rad, adaptive.max_slip_m,
              static_cast<long long>(adaptive.search_ticks));
  // Measured: 0.960 m against 1.042 m; the feet wait for their load, about two ticks a swing.
  EXPECT_GT(adaptive.travelled_m, 0.85 * blind.travelled_m);
  EXPECT_LT(adaptive.max_tilt_rad, 0.01);
  EXPECT_LT(adaptive.max_slip_m, 0.002);
  EXPECT_EQ(adaptive.link_contact_steps, 0);
  EXPECT_EQ(adaptive.search_limits, 0);
  EXPECT_NEAR(adaptive.ground_height_m, 0, 0.001);  // no drift of the ground it stands on
}

TEST(AdaptiveFootingTest, TheSlipMeasureLeavesOutTheRollingOfTheBallFoot) {
  // Standing and walking on flat ground the ball feet roll (their centres move several mm in
  // each contact) but do not slide.
  const TerrainWalk w = Walk(Terrain{}, Options(gait::Footing::kBlind, 6));
  EXPECT_LT(w.max_slip_m, 0.0005);
  EXPECT_GT(w.max_slip_m, 0.0);
}

TEST(AdaptiveFootingTest, StepsUpAndDownA3cmStepLevelled) {
  // The near edge at x = 0.485 m (one of the terrain benchmark's ten places), 0.8 m deep; swing
  // apex 4.5 cm, body levelled from the IMU. Up, across and down with no link touching.
  const Terrain step =
      ParseTerrain("[[box]]\ncenter = [0.885, 0.0, 0.015]\nsize = [0.8, 2.0, 0.03]\n", "step");
  TerrainWalkOptions o = Options(gait::Footing::kAdaptive, 45);
  o.level = gait::LevelMode::kLevel;
  o.foot_height_m = 0.045;
  o.stop_after_m = 1.8;
  const TerrainWalk w = Walk(step, o);
  std::printf("step: reached %.3f m, tilt %.3f rad, link contact steps %lld, early %lld\n",
              w.reached_m, w.max_tilt_rad, static_cast<long long>(w.link_contact_steps),
              static_cast<long long>(w.early_touchdowns));
  EXPECT_GE(w.reached_m, 1.8);
  EXPECT_FALSE(w.fell);
  EXPECT_LE(w.max_tilt_rad, 0.15);
  EXPECT_EQ(w.link_contact_steps, 0);
  EXPECT_GT(w.early_touchdowns, 0);          // feet stopped on the platform
  EXPECT_NEAR(w.ground_height_m, 0, 0.015);  // down again
}

TEST(AdaptiveFootingTest, LevelledUpTheSlopeWithoutSlipping) {
  const Terrain slope = ParseTerrain("[slope]\npitch_deg = 10.0\n", "slope");
  TerrainWalkOptions o = Options(gait::Footing::kAdaptive, 18);
  o.level = gait::LevelMode::kLevel;
  const TerrainWalk w = Walk(slope, o);
  std::printf("slope, levelled: steady roll %.4f pitch %.4f rad, slip %.4f m, %.3f m\n",
              w.steady_roll_pitch_worst[0], w.steady_roll_pitch_worst[1], w.max_slip_m,
              w.travelled_m);
  EXPECT_LT(w.steady_roll_pitch_worst[0], 0.02);
  EXPECT_LT(w.steady_roll_pitch_worst[1], 0.02);
  EXPECT_LT(w.max_slip_m, 0.01);
  EXPECT_GT(w.travelled_m, 0.7);
  EXPECT_GT(w.ground_height_m, 0.1);  // the ground it stands on rose with the slope
}

TEST(AdaptiveFootingTest, CrossesRoughGround) {
  for (int seed : {1, 2, 3}) {
    const Terrain rough =
        ParseTerrain("[rough]\namplitude = 0.015\ncell = 0.05\nseed = " + std::to_string(seed) +
                         "\nx_range = [-0.6, 2.0]\ny_range = [-1.0, 1.0]\n",
                     "rough");
    TerrainWalkOptions o = Options(gait::Footing::kBlind, 30);
    o.foot_height_m = 0.035;
    o.stop_after_m = 1.0;
    const TerrainWalk blind = Walk(rough, o);
    o.footing = gait::Footing::kAdaptive;
    const TerrainWalk adaptive = Walk(rough, o);
    std::printf("rough seed %d: max tilt blind %.3f, adaptive %.3f rad\n", seed, blind.max_tilt_rad,
                adaptive.max_tilt_rad);
    // The body parallel to the feet on the ground: it tilts with the bumps about as much as the
    // blind gait's does (measured 0.083 / 0.082 / 0.093 rad against 0.103 / 0.103 / 0.076).
    EXPECT_GE(adaptive.reached_m, 1.0) << seed;
    EXPECT_FALSE(adaptive.fell) << seed;
    EXPECT_LT(adaptive.max_tilt_rad, 0.15) << seed;
    EXPECT_GT(adaptive.early_touchdowns + adaptive.search_ticks, 0) << seed;
  }
}

}  // namespace
}  // namespace hexapod::sim
