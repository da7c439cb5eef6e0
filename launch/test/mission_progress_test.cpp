// Tests launch/mission_progress.cpp: one line per period of sim time, naming where the robot
// is and what the controller does.

#include "launch/mission_progress.h"

#include <gtest/gtest.h>

namespace hexapod::launch {
namespace {

sim_truth_t At(double t_s, double x) {
  sim_truth_t m{};
  m.utime = 1000000 + static_cast<int64_t>(t_s * 1e6);
  m.position[0] = x;
  m.orientation[0] = 1;
  return m;
}

TEST(MissionProgressTest, OneLinePerPeriodOfSimTime) {
  MissionProgress p(5.0);
  EXPECT_EQ(p.Line(), "");
  auto first = p.OnTruth(At(0, 0));
  ASSERT_TRUE(first);
  EXPECT_EQ(*first,
            "t 0.0 s: 0.000 m from the start (path 0.000 m), no controller status yet, "
            "max tilt 0.000 rad, 0 rejected");
  gait_status_t s{};
  s.mode = gait_status_t::MODE_STANDING;
  s.walking = true;
  s.gait_name = "pair";
  s.phase = 1;
  s.num_phases = 2;
  s.awaiting_touchdown = 1;
  s.num_rejects = 1;
  s.reject_reason = {"stale"};
  s.reject_count = {4};
  p.OnStatus(s);
  int lines = 0;
  std::string last;
  for (int i = 1; i <= 120; ++i) {  // 12 s at 10 Hz
    if (auto line = p.OnTruth(At(0.1 * i, 0.01 * i))) {
      ++lines;
      last = *line;
    }
  }
  EXPECT_EQ(lines, 2) << "at 5 s and 10 s";
  EXPECT_EQ(last,
            "t 10.0 s: 1.000 m from the start (path 1.000 m), standing, walking (pair gait, "
            "phase 2 of 2), waiting for touch-down, max tilt 0.000 rad, 4 rejected");
  EXPECT_NE(p.Line().find("t 12.0 s: 1.200 m"), std::string::npos) << p.Line();
}

}  // namespace
}  // namespace hexapod::launch
