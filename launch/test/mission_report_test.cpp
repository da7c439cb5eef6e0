// Tests launch/mission_report.cpp: distance, tilt, feet down during poses, tick gaps.

#include "launch/mission_report.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hexapod::launch {
namespace {

sim_truth_t Truth(double t_s, double x, double y, double tilt_about_x, int feet_down) {
  sim_truth_t m{};
  m.utime = static_cast<int64_t>(t_s * 1e6);
  m.position[0] = x;
  m.position[1] = y;
  m.orientation[0] = std::cos(tilt_about_x / 2);
  m.orientation[1] = std::sin(tilt_about_x / 2);
  for (int i = 0; i < 6; ++i) m.foot_contact[i] = i < feet_down;
  return m;
}

TEST(MissionReportTest, DistanceSpeedTiltAndPoses) {
  MissionReporter r;
  gait_status_t walking{};
  walking.mode = gait_status_t::MODE_STANDING;
  walking.walking = true;
  r.OnStatus(walking);
  r.OnTruth(Truth(0, 0, 0, 0, 4));
  r.OnTruth(Truth(1, 0.3, 0, 0.05, 4));
  r.OnTruth(Truth(2, 0.3, 0.4, 0, 4));
  gait_status_t posing{};
  posing.mode = gait_status_t::MODE_STANDING;
  posing.body_offset[3] = 0.1;
  posing.num_rejects = 1;
  posing.reject_reason = {"non_finite"};
  posing.reject_count = {3};
  r.OnStatus(posing);
  r.OnTruth(Truth(3, 0.3, 0.4, 0.1, 6));
  r.OnTruth(Truth(4, 0.3, 0.4, 0.1, 5));
  MissionReport m = r.Report();
  EXPECT_NEAR(m.distance_m, 0.5, 1e-12);
  EXPECT_NEAR(m.path_length_m, 0.7, 1e-12);
  EXPECT_NEAR(m.walking_time_s, 2.0, 1e-12);
  EXPECT_NEAR(m.walking_speed_m_s, 0.35, 1e-12);
  EXPECT_NEAR(m.max_tilt_rad, 0.1, 1e-9);
  EXPECT_EQ(m.pose_samples, 2);
  EXPECT_EQ(m.pose_samples_all_feet_down, 1);
  EXPECT_EQ(m.min_feet_down_in_poses, 5);
  EXPECT_EQ(m.rejects.at("non_finite"), 3);
}

TEST(MissionReportTest, CountsMissingTicks) {
  MissionReporter r;
  for (int64_t t : {5, 6, 7, 10, 11}) {
    joint_cmd_t c{};
    c.tick = t;
    r.OnJointCmd(c);
  }
  EXPECT_EQ(r.Report().joint_cmds, 5);
  EXPECT_EQ(r.Report().tick_gaps, 2);
}

TEST(MissionReportTest, CountsWalkingSwingsAndTouchdownWaits) {
  MissionReporter r;
  gait_status_t s{};
  s.mode = gait_status_t::MODE_STANDING;
  s.gait_name = "pair";
  // Phases 0, 0 (waiting), 1, 2, 0 while walking; then a stop and a phase change that is a
  // re-placement (not walking): 3 walking swings completed.
  for (int32_t phase : {0, 0, 1, 2, 0}) {
    s.walking = true;
    s.phase = phase;
    r.OnStatus(s);
  }
  s.walking = false;
  r.OnStatus(s);
  s.phase = 1;
  s.touchdown_wait_count = 17;
  s.touchdown_timeout_count = 1;
  r.OnStatus(s);
  EXPECT_EQ(r.Report().walking_swings, 3);
  EXPECT_EQ(r.Report().touchdown_wait_ticks, 17);
  EXPECT_EQ(r.Report().touchdown_timeouts, 1);
  EXPECT_NE(ReportJson(r.Report()).find("\"walking_swings\": 3"), std::string::npos);
  // The blind gait: no adaptive-footing line.
  EXPECT_EQ(FormatReport(r.Report()).find("adaptive footing"), std::string::npos);
  s.early_touchdown_count = 4;
  s.search_limit_count = 1;
  s.ground_height_m = 0.03;
  r.OnStatus(s);
  const std::string text = FormatReport(r.Report());
  EXPECT_NE(text.find("adaptive footing          4 feet stopped early, 0 found stopped, 1 at the "
                      "search depth; body raised 0.030 m with the ground"),
            std::string::npos)
      << text;
  EXPECT_NE(ReportJson(r.Report()).find("\"early_touchdowns\": 4"), std::string::npos);
}

}  // namespace
}  // namespace hexapod::launch
