// Tests viewer/viewer_state.cpp: what the viewer accepts from the bus, what it rejects and
// counts, and the message rates of the overlay.

#include "viewer/viewer_state.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>

namespace hexapod::viewer {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

joint_state_t State(int8_t source, double value) {
  joint_state_t m{};
  m.source = source;
  for (int i = 0; i < 18; ++i) {
    m.position[i] = value + 0.01 * i;
    m.valid[i] = 1;
  }
  return m;
}

sim_truth_t Truth() {
  sim_truth_t t{};
  t.orientation[0] = 1;
  t.position[2] = 0.126;
  return t;
}

TEST(RateMeterTest, CountsArrivalsOverTheLastSecond) {
  RateMeter r;
  for (int i = 0; i < 100; ++i) r.Add(i * 20'000);  // 50 Hz for 2 s
  EXPECT_DOUBLE_EQ(r.RateHz(99 * 20'000), 50.0);
  // Half a second after the last message only the last half second of arrivals counts.
  EXPECT_DOUBLE_EQ(r.RateHz(99 * 20'000 + 500'000), 25.0);
  EXPECT_DOUBLE_EQ(r.RateHz(99 * 20'000 + 1'000'000), 0.0);
}

TEST(ViewerStateTest, KeepsSimAndHardwareApart) {
  ViewerState s;
  EXPECT_TRUE(s.OnJointState(State(joint_state_t::SOURCE_SIM, 0.1), 1000));
  EXPECT_TRUE(s.OnJointState(State(joint_state_t::SOURCE_HARDWARE, 0.2), 2000));
  ASSERT_TRUE(s.sim_joints());
  ASSERT_TRUE(s.hardware_joints());
  EXPECT_DOUBLE_EQ(s.sim_joints()->position[0], 0.1);
  EXPECT_DOUBLE_EQ(s.hardware_joints()->position[0], 0.2);
  EXPECT_EQ(s.stats(Channel::kJointStateSim).received, 1);
  EXPECT_EQ(s.stats(Channel::kJointStateHardware).received, 1);
  EXPECT_EQ(s.stats(Channel::kJointStateHardware).last_us, 2000);
}

TEST(ViewerStateTest, RejectsUnknownSourceAndCountsIt) {
  ViewerState s;
  EXPECT_FALSE(s.OnJointState(State(7, 0.1), 1000));
  EXPECT_FALSE(s.sim_joints());
  EXPECT_FALSE(s.hardware_joints());
  EXPECT_EQ(s.TotalRejected(), 1);
  EXPECT_EQ(s.rejected(RejectReason::kBadSource), 1);
}

TEST(ViewerStateTest, RejectsNonFiniteValidJointAndKeepsThePreviousState) {
  ViewerState s;
  ASSERT_TRUE(s.OnJointState(State(joint_state_t::SOURCE_SIM, 0.1), 1000));
  joint_state_t bad = State(joint_state_t::SOURCE_SIM, 0.5);
  bad.position[4] = kNaN;
  EXPECT_FALSE(s.OnJointState(bad, 2000));
  EXPECT_DOUBLE_EQ(s.sim_joints()->position[0], 0.1);
  EXPECT_EQ(s.stats(Channel::kJointStateSim).rejected, 1);
  EXPECT_EQ(s.stats(Channel::kJointStateSim).last_us, 1000);
}

TEST(ViewerStateTest, InvalidJointKeepsItsLastAngle) {
  ViewerState s;
  ASSERT_TRUE(s.OnJointState(State(joint_state_t::SOURCE_SIM, 0.1), 1000));
  joint_state_t partial = State(joint_state_t::SOURCE_SIM, 0.5);
  partial.valid[3] = 0;
  partial.position[3] = kNaN;  // unread joint: its value means nothing
  EXPECT_TRUE(s.OnJointState(partial, 2000));
  EXPECT_DOUBLE_EQ(s.sim_joints()->position[3], 0.1 + 0.03);
  EXPECT_DOUBLE_EQ(s.sim_joints()->position[2], 0.5 + 0.02);
}

TEST(ViewerStateTest, NormalisesTheTruthQuaternionAndRejectsGarbage) {
  ViewerState s;
  sim_truth_t t = Truth();
  t.orientation[0] = 1.05;  // rounding drift
  EXPECT_TRUE(s.OnSimTruth(t, 1000));
  EXPECT_NEAR(s.sim_truth()->orientation[0], 1.0, 1e-15);
  sim_truth_t zero = Truth();
  zero.orientation[0] = 0;
  EXPECT_FALSE(s.OnSimTruth(zero, 2000));
  sim_truth_t nan = Truth();
  nan.foot_position[7] = kNaN;
  EXPECT_FALSE(s.OnSimTruth(nan, 3000));
  EXPECT_EQ(s.rejected(RejectReason::kBadQuaternion), 1);
  EXPECT_EQ(s.rejected(RejectReason::kNonFinite), 1);
  EXPECT_EQ(s.stats(Channel::kSimTruth).received, 1);
}

TEST(ViewerStateTest, RejectsNonFiniteCommandsAndGaitStatus) {
  ViewerState s;
  joint_cmd_t cmd{};
  cmd.position[17] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(s.OnJointCmd(cmd, 1000));
  EXPECT_FALSE(s.joint_cmd());
  cmd.position[17] = 0;
  EXPECT_TRUE(s.OnJointCmd(cmd, 1000));
  gait_status_t g{};
  g.stride_m = kNaN;
  EXPECT_FALSE(s.OnGaitStatus(g, 1000));
  g.stride_m = 0.04;
  EXPECT_TRUE(s.OnGaitStatus(g, 1000));
  EXPECT_EQ(s.TotalRejected(), 2);
}

TEST(ViewerStateTest, RejectsANonFiniteOrOutOfRangeTwinDivergence) {
  ViewerState s;
  twin_divergence_t d{};
  d.worst_joint = 17;
  EXPECT_TRUE(s.OnTwinDivergence(d, 0));
  twin_divergence_t bad = d;
  bad.rms_per_joint_rad[3] = std::nan("");
  EXPECT_FALSE(s.OnTwinDivergence(bad, 1));
  bad = d;
  bad.lag_s = INFINITY;
  EXPECT_FALSE(s.OnTwinDivergence(bad, 1));
  bad = d;
  bad.worst_joint = 18;
  EXPECT_FALSE(s.OnTwinDivergence(bad, 1));
  EXPECT_EQ(s.stats(Channel::kTwinDivergence).rejected, 3);
  EXPECT_EQ(s.rejected(RejectReason::kNonFinite), 2);
  EXPECT_EQ(s.rejected(RejectReason::kOutOfRange), 1);
  EXPECT_EQ(s.twin_divergence()->worst_joint, 17);  // the last good one stays
}

TEST(ViewerStateTest, UndecodableMessagesAreCounted) {
  ViewerState s;
  s.OnUndecodable(Channel::kImu);
  EXPECT_EQ(s.stats(Channel::kImu).rejected, 1);
  EXPECT_EQ(s.rejected(RejectReason::kMalformed), 1);
}

TEST(ViewerStateTest, KeepsTheSimSettingsAndRejectsGarbage) {
  ViewerState s;
  sim_settings_t m{};
  m.terrain_hash = 7;
  m.physics_rate_hz = 100;
  EXPECT_TRUE(s.OnSimSettings(m));
  m.terrain_hash = 8;
  m.physics_rate_hz = NAN;
  EXPECT_FALSE(s.OnSimSettings(m));
  ASSERT_TRUE(s.sim_settings());
  EXPECT_EQ(s.sim_settings()->terrain_hash, 7);  // the last good one stays
  s.OnUndecodableSettings();
  EXPECT_EQ(s.TotalRejected(), 2);
}

TEST(ViewerStateTest, FreshUntilOneSecondAfterTheLastMessage) {
  ViewerState s;
  EXPECT_FALSE(s.Fresh(Channel::kJointCmd, 0));
  ASSERT_TRUE(s.OnJointCmd(joint_cmd_t{}, 5'000'000));
  EXPECT_TRUE(s.Fresh(Channel::kJointCmd, 5'999'999));
  EXPECT_FALSE(s.Fresh(Channel::kJointCmd, 6'000'000));
}

RC_GTEST_PROP(ViewerStateProperty, NeverStoresANonFiniteAngle, ()) {
  ViewerState s;
  const auto values = *rc::gen::container<std::vector<double>>(
      18, rc::gen::oneOf(rc::gen::arbitrary<double>(), rc::gen::element(kNaN, -kNaN, 1e308)));
  const auto valid = *rc::gen::container<std::vector<bool>>(18, rc::gen::arbitrary<bool>());
  joint_state_t m = State(joint_state_t::SOURCE_HARDWARE, 0);
  for (int i = 0; i < 18; ++i) {
    m.position[i] = values[i];
    m.valid[i] = valid[i];
  }
  s.OnJointState(m, 1);
  if (s.hardware_joints()) {
    for (double q : s.hardware_joints()->position) RC_ASSERT(std::isfinite(q));
  } else {
    RC_ASSERT(s.TotalRejected() == 1);
  }
}

}  // namespace
}  // namespace hexapod::viewer
