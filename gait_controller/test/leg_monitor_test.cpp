// Tests gait_controller/leg_monitor.cpp: when a leg counts as lost, and when it does not.

#include "gait_controller/leg_monitor.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hexapod::gait {
namespace {

struct Feed {
  LegJointArray cmd{};
  std::array<double, kNumJoints> pos{};
  std::array<bool, kNumJoints> valid{};
  Feed() {
    for (auto& v : cmd) v = JointVector(0, 0.35, -0.35);
    for (int j = 0; j < kNumJoints; ++j) {
      pos[j] = cmd[j / 3][j % 3];
      valid[j] = true;
    }
  }
};

TEST(LegMonitorTest, AJointOffTrackForNStatesFailsItsLeg) {
  LegMonitorConfig c;
  LegMonitor m(c);
  Feed f;
  f.pos[JointIndex(2, 1)] += c.tracking_error_rad + 0.01;  // leg 3's knee
  for (int n = 1; n < c.tracking_states; ++n) {
    m.Observe(f.cmd, f.pos, f.valid);
    ASSERT_FALSE(m.any_failed()) << n;
  }
  m.Observe(f.cmd, f.pos, f.valid);
  EXPECT_TRUE(m.failed()[2]);
  EXPECT_EQ(std::count(m.failed().begin(), m.failed().end(), true), 1);
  EXPECT_NE(m.reason(2).find("cannot track"), std::string::npos) << m.reason(2);
  EXPECT_EQ(m.reason(0), "");
  m.Clear();
  EXPECT_FALSE(m.any_failed());
  EXPECT_EQ(m.reason(2), "");
}

TEST(LegMonitorTest, OneStateOnTrackRestartsTheCount) {
  LegMonitorConfig c;
  LegMonitor m(c);
  Feed off, on;
  off.pos[JointIndex(4, 0)] -= c.tracking_error_rad * 2;
  for (int round = 0; round < 5; ++round) {
    for (int n = 1; n < c.tracking_states; ++n) m.Observe(off.cmd, off.pos, off.valid);
    m.Observe(on.cmd, on.pos, on.valid);
  }
  EXPECT_FALSE(m.any_failed());
  // An error just at the threshold is on track.
  Feed edge;
  edge.pos[JointIndex(4, 0)] += c.tracking_error_rad;
  for (int n = 0; n < 3 * c.tracking_states; ++n) m.Observe(edge.cmd, edge.pos, edge.valid);
  EXPECT_FALSE(m.any_failed());
}

TEST(LegMonitorTest, ALegThatStopsAnsweringIsLost) {
  LegMonitorConfig c;
  LegMonitor m(c);
  Feed f;
  f.valid[JointIndex(5, 2)] = false;  // leg 6's ankle: the driver's NaN
  f.pos[JointIndex(5, 2)] = std::nan("");
  for (int n = 1; n < c.unanswered_states; ++n) m.Observe(f.cmd, f.pos, f.valid);
  EXPECT_FALSE(m.any_failed());
  m.Observe(f.cmd, f.pos, f.valid);
  EXPECT_TRUE(m.failed()[5]);
  EXPECT_NE(m.reason(5).find("not answering"), std::string::npos) << m.reason(5);
}

TEST(LegMonitorTest, TwoLegsOffTrackAtOnceAreTheRobotHeldNotALeg) {
  // A driver holding every servo while the gait swings a pair: both swinging legs lag.
  LegMonitorConfig c;
  LegMonitor m(c);
  Feed f;
  f.pos[JointIndex(0, 1)] += 1;
  f.pos[JointIndex(3, 1)] += 1;
  for (int n = 0; n < 10 * c.tracking_states; ++n) m.Observe(f.cmd, f.pos, f.valid);
  EXPECT_FALSE(m.any_failed());
}

TEST(LegMonitorTest, ALostPortFailsNoLeg) {
  // Every joint invalid (the port is gone), or two legs at once: the bus, not a leg.
  LegMonitorConfig c;
  LegMonitor m(c);
  Feed all, two;
  all.valid.fill(false);
  two.valid[JointIndex(0, 0)] = two.valid[JointIndex(3, 0)] = false;
  for (int n = 0; n < 10 * c.unanswered_states; ++n) {
    m.Observe(all.cmd, all.pos, all.valid);
    m.Observe(two.cmd, two.pos, two.valid);
  }
  EXPECT_FALSE(m.any_failed());
}

}  // namespace
}  // namespace hexapod::gait
