// Tests gait_controller/gait_shell.cpp: in lockstep a tick waits (bounded) for a teleop that
// follows the simulator's clock, and never for one on the wall clock.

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

TEST_F(GaitShellTest, LockstepTickWaitsForTheSimClockTeleopToAnswerTheState) {
  const int64_t now = 1000000;  // monotonic µs
  shell_.OnJointState(SimState(0), now);
  EXPECT_EQ(shell_.ticks(), 1) << "no teleop seen yet: tick 0 at once";
  shell_.OnTeleop(Teleop(1, SimState(0).utime));  // answers state 0, on the sim clock
  shell_.OnJointState(SimState(1), now);
  EXPECT_TRUE(shell_.tick_pending()) << "the teleop has not answered state 1";
  EXPECT_EQ(shell_.ticks(), 1);
  shell_.Poll(now + GaitShell::kTeleopWaitUs - 1);
  EXPECT_EQ(shell_.ticks(), 1) << "still within the wait";
  shell_.OnTeleop(Teleop(2, SimState(1).utime));
  EXPECT_EQ(shell_.ticks(), 2) << "the answer ticks it";
  EXPECT_FALSE(shell_.tick_pending());
}

TEST_F(GaitShellTest, ASilentTeleopIsWaitedForOnceThenNotUntilItSpeaks) {
  const int64_t now = 1000000;
  shell_.OnJointState(SimState(0), now);
  shell_.OnTeleop(Teleop(1, SimState(0).utime));
  shell_.OnJointState(SimState(1), now);
  shell_.Poll(now + GaitShell::kTeleopWaitUs);
  EXPECT_EQ(shell_.ticks(), 2) << "the wait ran out";
  shell_.OnJointState(SimState(2), now + 60000);
  EXPECT_EQ(shell_.ticks(), 3) << "a teleop that stopped answering is not waited for again";
  shell_.OnTeleop(Teleop(2, SimState(2).utime));
  shell_.OnJointState(SimState(3), now + 80000);
  EXPECT_TRUE(shell_.tick_pending()) << "it spoke again: waited for";
}

TEST_F(GaitShellTest, AWallClockTeleopIsNeverWaitedFor) {
  const int64_t now = 1000000;
  shell_.OnJointState(SimState(0), now);
  shell_.OnTeleop(Teleop(1, 1797603793402990));  // µs since 1970: a gamepad's teleop
  shell_.OnJointState(SimState(1), now);
  EXPECT_EQ(shell_.ticks(), 2);
}

TEST_F(GaitShellTest, ANewStateTicksTheOneStillWaiting) {
  const int64_t now = 1000000;
  shell_.OnJointState(SimState(0), now);
  shell_.OnTeleop(Teleop(1, SimState(0).utime));
  shell_.OnJointState(SimState(1), now);
  ASSERT_TRUE(shell_.tick_pending());
  shell_.OnJointState(SimState(2), now + 1000);  // the simulator went on (its own timeout)
  EXPECT_EQ(shell_.ticks(), 2) << "state 1 ticked before state 2 waits";
  EXPECT_TRUE(shell_.tick_pending());
}

}  // namespace
}  // namespace hexapod::gait
