// Tests sweep/foot_slip.cpp, sweep/metrics.cpp and sweep/mission.cpp: slide without rolling,
// and a short simulated walk whose figures say what the robot did, the same bits on every run
// (the margin's geometry: gait_controller/test/static_stability_test.cpp).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim_ode/sim_config.h"
#include "sweep/foot_slip.h"
#include "sweep/mission.h"

namespace hexapod::sweep {
namespace {

using Eigen::Vector2d;

TEST(FootSlipTest, RollingIsNoSlide) {
  // A ball of radius r rolling along +x: its centre moves r * angle, turning about +y.
  const double r = 0.02;
  FootSlipTracker t(r);
  for (int i = 0; i <= 10; ++i) {
    const double angle = 0.05 * i;
    t.Sample(0, true, {r * angle, 0, r},
             Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY())));
  }
  EXPECT_LT(t.max_stance_slide_m(), 1e-6);
}

TEST(FootSlipTest, SlidingIsTheCentresMotionAndANewStanceStartsAtZero) {
  FootSlipTracker t(0.02);
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  t.Sample(1, true, {0, 0, 0.02}, q);
  t.Sample(1, true, {0.003, 0.004, 0.02}, q);
  EXPECT_NEAR(t.max_stance_slide_m(), 0.005, 1e-12);
  t.Sample(1, false, {0.1, 0, 0.05}, q);  // lifted and moved
  t.Sample(1, true, {0.1, 0, 0.02}, q);
  t.Sample(1, true, {0.1, 0.001, 0.02}, q);
  EXPECT_NEAR(t.max_stance_slide_m(), 0.005, 1e-12);  // the first stance's is still the largest
  EXPECT_NEAR(t.total_slide_m(), 0.006, 1e-12);
}

MissionSetup Walk(const std::string& script) {
  MissionSetup s;
  s.robot = LoadRobotDescription(DefaultConfigPath());
  s.sim = sim::LoadSimConfig(sim::DefaultSimConfigPath());
  s.controller = gait::ControllerConfig::FromDescription(s.robot);
  s.script = teleop::ParseCommandScript(script, "test");
  return s;
}

TEST(MissionTest, AStraightWalkGoesStraightAndStaysBalanced) {
  const MissionMetrics m = RunMission(Walk("0 neutral\n0.2 walk vx=0.04\n6.2 neutral\n7.2 end\n"));
  EXPECT_DOUBLE_EQ(m.duration_s, 7.2);
  // 1.5 V per cycle of three swings, the walk test's expectation, within 15%.
  const double expected = 0.06 * static_cast<double>(m.swings) / 3;
  EXPECT_GT(m.swings, 15);
  EXPECT_NEAR(m.distance_m, expected, 0.15 * expected);
  // The path sways a little beyond the distance: the servos give under the shifting weight.
  EXPECT_NEAR(m.path_length_m, m.distance_m, 0.02);
  EXPECT_NEAR(m.speed_m_s, m.distance_m / m.walking_time_s, 0.005);
  EXPECT_LT(std::abs(m.heading_change_rad), 0.05);
  EXPECT_EQ(m.heading_error_rad, std::abs(m.heading_change_rad));  // no turn commanded
  EXPECT_LT(m.max_tilt_rad, 0.05);
  EXPECT_GT(m.roll_rms_rad, 0);
  EXPECT_LT(m.roll_rms_rad, m.max_tilt_rad);
  EXPECT_LT(m.pitch_rms_rad, m.max_tilt_rad);
  EXPECT_GT(m.height_swing_m, 0);
  EXPECT_LT(m.height_swing_m, 0.005);
  // Four feet down around the centre of mass: several centimetres inside the polygon.
  EXPECT_GT(m.min_stability_margin_m, 0.02);
  EXPECT_LT(m.foot_slip_m, 0.01);
  EXPECT_GT(m.energy_j, 0);
  EXPECT_GT(m.cost_of_transport, 0.1);
  EXPECT_LT(m.cost_of_transport, 10);
  EXPECT_GT(m.touchdown_wait_ticks, 0);
  EXPECT_EQ(m.not_lifted_pair_ticks, 0);
  EXPECT_EQ(m.standing_foot_up_ticks, 0);
  EXPECT_EQ(m.link_contact_steps, 0);
  EXPECT_EQ(m.rejected_commands, 0);
}

TEST(MissionTest, HeadingErrorIsTheTurnNotCommanded) {
  const MissionMetrics m = RunMission(Walk("0 neutral\n0.2 turn rate=0.3\n3.2 neutral\n4.2 end\n"));
  EXPECT_GT(m.heading_change_rad, 0.1);
  EXPECT_LT(m.heading_error_rad, 0.1 * m.heading_change_rad);
}

TEST(MissionTest, StandingHasNothingToMeasureWhileWalking) {
  const MissionMetrics m = RunMission(Walk("0 neutral\n2 end\n"));
  EXPECT_EQ(m.swings, 0);
  EXPECT_EQ(m.walking_time_s, 0);
  EXPECT_TRUE(std::isnan(m.speed_m_s));
  EXPECT_TRUE(std::isnan(m.roll_rms_rad));
  EXPECT_TRUE(std::isnan(m.min_stability_margin_m));
  EXPECT_TRUE(std::isnan(m.cost_of_transport));
  EXPECT_LT(m.distance_m, 1e-3);
  EXPECT_EQ(m.standing_foot_up_ticks, 0);  // six feet down throughout
}

TEST(MissionTest, TheSameSetupGivesTheSameBits) {
  const MissionSetup s = Walk("0 neutral\n0.2 walk vx=0.03 vy=0.01\n2.2 end\n");
  const auto a = NamedMetrics(RunMission(s)), b = NamedMetrics(RunMission(s));
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i)
    EXPECT_TRUE(a[i].second == b[i].second || (std::isnan(a[i].second) && std::isnan(b[i].second)))
        << a[i].first;
}

TEST(MissionTest, TheDurationCutsOrExtendsTheScript) {
  MissionSetup s = Walk("0 neutral\n0.2 walk vx=0.04\n1 end\n");
  s.duration_s = 3;  // the last command (walking) holds beyond the script's end
  const MissionMetrics m = RunMission(s);
  EXPECT_DOUBLE_EQ(m.duration_s, 3.0);
  EXPECT_GT(m.walking_time_s, 2.0);
}

TEST(MetricNamesTest, HoldTheColumnsOtherToolsRead) {
  const std::vector<std::string> names = MetricNames();
  EXPECT_THAT(names, ::testing::Contains("distance_m"));
  EXPECT_THAT(names, ::testing::Contains("max_tilt_rad"));
  EXPECT_EQ(names.size(), NamedMetrics(MissionMetrics{}).size());
}

}  // namespace
}  // namespace hexapod::sweep
