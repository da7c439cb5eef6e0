// Tests walking on five legs in the simulator (sim_ode/simulator.cpp FailLeg, driven in
// lockstep in one process by the gait controller core: sim_ode/lockstep_walk.h): for each leg
// N = 1..6, walking forward at the paper's stride, leg N's servos lose torque; the controller
// must switch to the five-leg gait within one gait cycle, and from then on the robot must stay
// statically stable by the ground truth (feet in contact, centre of mass of every body), walk
// at half the intact pair gait's speed or more, keep its body off the ground and tilt no more
// than 0.15 rad.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sim_ode/lockstep_walk.h"

namespace hexapod::sim {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(DefaultConfigPath());
  return d;
}

constexpr double kMaxTiltRad = 0.15;

LockstepWalk Walk(int failed_leg) {
  LockstepWalkOptions o;
  o.failed_leg = failed_leg;
  return WalkInLockstep(Robot(), o);
}

const LockstepWalk& Intact() {
  static const LockstepWalk r = Walk(-1);
  return r;
}

class FiveLegsWalkingTest : public ::testing::TestWithParam<int> {};

TEST_P(FiveLegsWalkingTest, SwitchesWithinACycleAndWalksStablyOnFiveLegs) {
  const int leg = GetParam() - 1;
  const LockstepWalk r = Walk(leg);
  std::printf(
      "leg %d: switch after %lld ticks (pair cycle %lld), lowest true margin %.4f m, "
      "speed %.4f m/s (intact %.4f m/s, %.0f %%), max tilt %.3f rad, body %.4f m up, "
      "%lld physics steps with a link on the ground\n",
      leg + 1, static_cast<long long>(r.switch_tick - r.fail_tick),
      static_cast<long long>(Intact().cycle_ticks), r.lowest_margin_m, r.speed_m_s,
      Intact().speed_m_s, 100 * r.speed_m_s / Intact().speed_m_s, r.max_tilt_rad, r.lowest_body_m,
      static_cast<long long>(r.link_contacts));
  ASSERT_GE(r.switch_tick, r.fail_tick) << "never switched to the five-leg gait";
  EXPECT_NE(r.failure.find("cannot track"), std::string::npos) << r.failure;
  EXPECT_EQ(r.gait, "five-" + std::to_string(leg + 1));
  EXPECT_LE(r.switch_tick - r.fail_tick, Intact().cycle_ticks);
  EXPECT_GT(r.lowest_margin_m, 0);
  EXPECT_GE(r.speed_m_s, 0.5 * Intact().speed_m_s);
  EXPECT_GT(r.lowest_body_m, 0);
  EXPECT_LE(r.max_tilt_rad, kMaxTiltRad);
  EXPECT_EQ(r.rejected_commands, 0);
}

TEST(FiveLegsWalkingIntactTest, NoLegFailsWhileTheSixWalk) {
  const LockstepWalk& r = Intact();
  EXPECT_EQ(r.switch_tick, -1);
  EXPECT_EQ(r.gait, "pair");
  EXPECT_GT(r.speed_m_s, 0.04);  // the README's 0.066 m/s, with room
  EXPECT_GT(r.cycle_ticks, 3 * (Robot().gait.k_max + 1) - 1);
}

INSTANTIATE_TEST_SUITE_P(EachLeg, FiveLegsWalkingTest, ::testing::Range(1, 7),
                         [](const auto& info) { return "leg" + std::to_string(info.param); });

}  // namespace
}  // namespace hexapod::sim
