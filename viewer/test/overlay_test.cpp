// Tests viewer/overlay.cpp: the overlay says what the gait, the body and the bus are doing.

#include "viewer/overlay.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hexapod::viewer {
namespace {

bool Contains(const std::vector<OverlayLine>& lines, const std::string& text) {
  for (const OverlayLine& l : lines) {
    if (l.text.find(text) != std::string::npos) return true;
  }
  return false;
}

const OverlayLine* Find(const std::vector<OverlayLine>& lines, const std::string& text) {
  for (const OverlayLine& l : lines) {
    if (l.text.find(text) != std::string::npos) return &l;
  }
  return nullptr;
}

TEST(RollPitchYawTest, RecoversEachAngle) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX());
  const double a[4] = {q.w(), q.x(), q.y(), q.z()};
  const Eigen::Vector3d rpy = RollPitchYaw(a);
  EXPECT_NEAR(rpy[0], 0.1, 1e-12);
  EXPECT_NEAR(rpy[1], -0.2, 1e-12);
  EXPECT_NEAR(rpy[2], 0.3, 1e-12);
}

TEST(OverlayTest, NamesTheLiftedLegsAndModes) {
  EXPECT_EQ(LiftedLegs({1, 0, 0, 1, 0, 0}), "1 4");
  EXPECT_EQ(LiftedLegs({0, 0, 0, 0, 0, 0}), "none");
  EXPECT_EQ(ModeName(gait_status_t::MODE_STANDING), "STANDING");
  EXPECT_EQ(ModeName(42), "mode 42");
}

TEST(OverlayTest, ShowsTheSimulatorsTime) {
  ViewerState s;
  joint_state_t j{};
  j.source = joint_state_t::SOURCE_SIM;
  j.utime = 2'500'000;
  for (int8_t& v : j.valid) v = 1;
  s.OnJointState(j, 0);
  EXPECT_TRUE(Contains(BuildOverlay(s, 0, OverlayContext{}), "sim time 2.50 s"));
}

TEST(OverlayTest, ShowsGaitPhaseSafetyAndRates) {
  ViewerState s;
  gait_status_t g{};
  g.mode = gait_status_t::MODE_STANDING;
  g.gait_name = "pair";
  g.phase = 2;
  g.num_phases = 3;
  g.k = 4;
  g.k_max = 10;
  g.walking = 1;
  g.lifted[2] = g.lifted[5] = 1;
  g.stride_m = 0.04;
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(s.OnGaitStatus(g, i * 20'000));
  const int64_t now = 49 * 20'000;
  auto lines = BuildOverlay(s, now, OverlayContext{});
  EXPECT_TRUE(Contains(lines, "STANDING  gait pair  phase 2/3  k 4/10  walking"));
  g.k = -1;  // between swings: no k
  ASSERT_TRUE(s.OnGaitStatus(g, now));
  EXPECT_TRUE(
      Contains(BuildOverlay(s, now, OverlayContext{}), "STANDING  gait pair  phase 2/3  walking"));
  g.k = 18;
  ASSERT_TRUE(s.OnGaitStatus(g, now));
  EXPECT_FALSE(Contains(BuildOverlay(s, now, OverlayContext{}), "k 18/10"));
  g.k = 4;
  EXPECT_TRUE(Contains(lines, "lifted legs: 3 6"));
  EXPECT_TRUE(Contains(lines, "deadman ok"));
  const OverlayLine* rate = Find(lines, "GAIT_STATUS");
  ASSERT_NE(rate, nullptr);
  EXPECT_NE(rate->text.find("50.0 Hz"), std::string::npos) << rate->text;
  EXPECT_NE(Find(lines, "JOINT_CMD")->text.find("--"), std::string::npos);

  g.deadman = 1;
  ASSERT_TRUE(s.OnGaitStatus(g, now));
  lines = BuildOverlay(s, now, OverlayContext{});
  const OverlayLine* dm = Find(lines, "DEADMAN");
  ASSERT_NE(dm, nullptr);
  EXPECT_GT(dm->colour.r, dm->colour.g);  // shown as an alarm
  g.estop = 1;
  ASSERT_TRUE(s.OnGaitStatus(g, now));
  EXPECT_TRUE(Contains(BuildOverlay(s, now, OverlayContext{}), "E-STOP latched"));
}

TEST(OverlayTest, WarnsWhenTheDrawnTerrainIsNotTheSimulators) {
  ViewerState s;
  OverlayContext ctx;
  EXPECT_FALSE(TerrainLine(s, ctx));  // no simulator settings: nothing to compare
  EXPECT_FALSE(Contains(BuildOverlay(s, 0, ctx), "errain"));
  sim_settings_t m{};
  m.terrain_path = "missions/terrain/step.toml";
  m.terrain_hash = 1234;
  ASSERT_TRUE(s.OnSimSettings(m));
  // Drawn flat, the simulator on the step: a warning naming the file to give.
  std::optional<OverlayLine> line = TerrainLine(s, ctx);
  ASSERT_TRUE(line);
  EXPECT_EQ(line->text,
            "TERRAIN: the simulator runs on missions/terrain/step.toml, drawn is flat (give "
            "--terrain missions/terrain/step.toml)");
  EXPECT_GT(line->colour.r, line->colour.b + 0.5f);  // the warning colour
  EXPECT_TRUE(Contains(BuildOverlay(s, 0, ctx), "TERRAIN: the simulator runs on"));
  // The same file (by its hash, wherever it lies): a plain line.
  ctx.terrain_path = "/elsewhere/step.toml";
  ctx.terrain_hash = 1234;
  line = TerrainLine(s, ctx);
  ASSERT_TRUE(line);
  EXPECT_EQ(line->text, "terrain missions/terrain/step.toml");
  // Both flat.
  m.terrain_path = "";
  m.terrain_hash = 0;
  ASSERT_TRUE(s.OnSimSettings(m));
  ctx = OverlayContext{};
  EXPECT_EQ(TerrainLine(s, ctx)->text, "terrain flat");
}

TEST(OverlayTest, ShowsSpeedHeightAndAttitudeFromTruth) {
  ViewerState s;
  sim_truth_t t{};
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
  t.orientation[0] = q.w();
  t.orientation[1] = q.x();
  t.position[2] = 0.126;
  t.linear_velocity[0] = 0.03;
  t.linear_velocity[1] = 0.04;
  t.foot_contact[0] = t.foot_contact[1] = t.foot_contact[2] = t.foot_contact[3] = 1;
  ASSERT_TRUE(s.OnSimTruth(t, 0));
  const auto lines = BuildOverlay(s, 0, OverlayContext{});
  EXPECT_TRUE(Contains(lines, "speed 0.050 m/s  height 0.126 m  feet down 4/6"));
  EXPECT_TRUE(Contains(lines, "roll +5.7"));
}

TEST(OverlayTest, ShowsTheTwinsDivergenceAndWhetherItAgrees) {
  ViewerState s;
  EXPECT_FALSE(Contains(BuildOverlay(s, 0, OverlayContext{}), "twin"));
  EXPECT_FALSE(Contains(BuildOverlay(s, 0, OverlayContext{}), "TWIN_DIVERGENCE"));
  twin_divergence_t d{};
  d.window_s = 5;
  d.rms_rad = 0.0068;
  d.max_abs_rad = 0.247;
  d.worst_joint = 4;  // leg 2, knee
  d.lag_s = -0.0008;
  d.run_rms_rad = 0.0071;
  d.run_max_abs_rad = 0.25;
  ASSERT_TRUE(s.OnTwinDivergence(d, 0));
  auto lines = BuildOverlay(s, 0, OverlayContext{});
  const OverlayLine* line = Find(lines, "twin, last 5 s");
  ASSERT_NE(line, nullptr);
  EXPECT_EQ(line->text, "twin, last 5 s: rms 0.0068 rad  max 0.247 rad (leg2_knee)  lag -0.8 ms");
  const Rgba warn = line->colour;
  EXPECT_TRUE(Contains(lines, "twin, whole run: rms 0.0071 rad  max 0.250 rad"));
  EXPECT_TRUE(Contains(lines, "TWIN_DIVERGENCE"));
  // Within the goals it is drawn in another colour; stale, dimmed.
  d.rms_rad = 0.004;
  d.max_abs_rad = 0.02;
  ASSERT_TRUE(s.OnTwinDivergence(d, 0));
  const Rgba good = Find(BuildOverlay(s, 0, OverlayContext{}), "twin, last")->colour;
  EXPECT_NE(good.g, warn.g);
  const Rgba stale = Find(BuildOverlay(s, 2'000'000, OverlayContext{}), "twin, last")->colour;
  EXPECT_NE(stale.g, good.g);
}

TEST(OverlayTest, SaysWhatIsMissingAndWhatIsStale) {
  ViewerState s;
  auto lines = BuildOverlay(s, 0, OverlayContext{});
  EXPECT_TRUE(Contains(lines, "no HEXAPOD_GAIT_STATUS"));
  EXPECT_TRUE(Contains(lines, "n/a"));
  ASSERT_TRUE(s.OnJointCmd(joint_cmd_t{}, 0));
  lines = BuildOverlay(s, 2'500'000, OverlayContext{});
  EXPECT_NE(Find(lines, "JOINT_CMD")->text.find("stale 2.5 s"), std::string::npos);
  OverlayContext paused;
  paused.paused = true;
  paused.show_rates = false;
  lines = BuildOverlay(s, 0, paused);
  EXPECT_NE(lines[0].text.find("[PAUSED]"), std::string::npos);
  EXPECT_FALSE(Contains(lines, " Hz"));
}

}  // namespace
}  // namespace hexapod::viewer
