// Tests gait_controller/gait_shell.cpp: in lockstep a tick waits (bounded) for a teleop on the
// simulator's clock that fell behind, and never for one on the wall clock.

#include "gait_controller/gait_shell.h"

#include <gtest/gtest.h>

#include <memory>

#include "robot_model/description.h"

namespace hexapod::gait {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return d;
}

constexpr int64_t kPeriodUs = 20000;
constexpr int64_t kSimStartUs = 5000000;

joint_state_t SimState(int64_t tick) {
  joint_state_t s{};
  s.seq = tick;
  s.tick = tick;
  s.utime = kSimStartUs + tick * kPeriodUs;
  s.source = joint_state_t::SOURCE_SIM;
  for (int j = 0; j < kNumJoints; ++j) {
    s.position[j] = Robot().home_rad[j % 3];
    s.valid[j] = 1;
  }
  return s;
}

teleop_cmd_t Teleop(int64_t seq, int64_t utime) {
  teleop_cmd_t t{};
  t.sender = "script";
  t.seq = seq;
  t.utime = utime;
  return t;
}

class GaitShellTest : public ::testing::Test {
 protected:
  lcm::LCM lcm_{"memq://"};
  ControllerLcm controller_{Robot(), ControllerConfig::FromDescription(Robot())};
  GaitShell shell_{
      lcm_, controller_, gait_config_t{}, /*lockstep=*/true, bus::RobotChannels(), bus::BusAuth{}};
};

// Ticks states 0..5 with the teleop answering only state 0: within the allowed lag (0.1 s).
void StartLagging(GaitShell& shell, int64_t now) {
  shell.OnJointState(SimState(0), now);
  shell.OnTeleop(Teleop(1, SimState(0).utime));
  for (int k = 1; k <= 5; ++k) shell.OnJointState(SimState(k), now);
}

TEST_F(GaitShellTest, LockstepTickWaitsForASimClockTeleopThatFellBehind) {
  const int64_t now = 1000000;  // monotonic µs
  StartLagging(shell_, now);
  EXPECT_EQ(shell_.ticks(), 6) << "a teleop 0.1 s behind is not waited for";
  shell_.OnJointState(SimState(6), now);
  EXPECT_TRUE(shell_.tick_pending()) << "0.12 s behind";
  EXPECT_EQ(shell_.ticks(), 6);
  shell_.Poll(now + GaitShell::kTeleopWaitUs - 1);
  EXPECT_EQ(shell_.ticks(), 6) << "still within the wait";
  shell_.OnTeleop(Teleop(2, SimState(5).utime));
  EXPECT_EQ(shell_.ticks(), 7) << "caught up: ticks";
  EXPECT_FALSE(shell_.tick_pending());
}

TEST_F(GaitShellTest, ASilentTeleopIsWaitedForOnceThenNotUntilItSpeaks) {
  const int64_t now = 1000000;
  StartLagging(shell_, now);
  shell_.OnJointState(SimState(6), now);
  shell_.Poll(now + GaitShell::kTeleopWaitUs);
  EXPECT_EQ(shell_.ticks(), 7) << "the wait ran out";
  shell_.OnJointState(SimState(7), now + 60000);
  EXPECT_EQ(shell_.ticks(), 8) << "a teleop that stopped answering is not waited for again";
  shell_.OnTeleop(Teleop(2, SimState(1).utime));  // speaks again, still behind
  shell_.OnJointState(SimState(8), now + 80000);
  EXPECT_TRUE(shell_.tick_pending()) << "it spoke again: waited for";
}

TEST_F(GaitShellTest, AWallClockTeleopIsNeverWaitedFor) {
  const int64_t now = 1000000;
  shell_.OnJointState(SimState(0), now);
  shell_.OnTeleop(Teleop(1, 1797603793402990));  // µs since 1970: a gamepad's teleop
  for (int k = 1; k <= 10; ++k) shell_.OnJointState(SimState(k), now);
  EXPECT_EQ(shell_.ticks(), 11);
}

TEST_F(GaitShellTest, ANewStateTicksTheOneStillWaiting) {
  const int64_t now = 1000000;
  StartLagging(shell_, now);
  shell_.OnJointState(SimState(6), now);
  ASSERT_TRUE(shell_.tick_pending());
  shell_.OnJointState(SimState(7), now + 1000);  // the simulator went on (its own timeout)
  EXPECT_EQ(shell_.ticks(), 7) << "state 6 ticked before state 7 waits";
  EXPECT_TRUE(shell_.tick_pending());
}

}  // namespace
}  // namespace hexapod::gait
