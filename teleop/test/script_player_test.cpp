// Tests teleop/script_player.cpp: which commands a script publishes at each script time.

#include "teleop/script_player.h"

#include <gtest/gtest.h>

namespace hexapod::teleop {
namespace {

constexpr double kPeriod = 0.02;

CommandScript Script() {
  return ParseCommandScript("0.0 stand\n0.5 walk vx=0.01\n0.51 walk vx=0.02\n1.0 end\n", "s");
}

TEST(ScriptPlayerTest, FirstCallPublishesTheCommandInForce) {
  const CommandScript s = Script();
  ScriptPlayer p(s, kPeriod);
  const auto out = p.Advance(0.0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].mode_request, teleop_cmd_t::MODE_STAND);
  EXPECT_FALSE(p.done());
}

TEST(ScriptPlayerTest, BeforeTheFirstStepItIsNeutral) {
  const CommandScript s = ParseCommandScript("1 stand\n2 end\n", "s");
  ScriptPlayer p(s, kPeriod);
  const auto out = p.Advance(0.0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].mode_request, teleop_cmd_t::MODE_NONE);
}

TEST(ScriptPlayerTest, RepeatsTheStepInForceAtTheFixedRateOnly) {
  const CommandScript s = Script();
  ScriptPlayer p(s, kPeriod);
  p.Advance(0.0);
  EXPECT_TRUE(p.Advance(0.01).empty());  // not due
  EXPECT_EQ(p.Advance(0.02).size(), 1u);
  EXPECT_DOUBLE_EQ(p.NextWake(0.02), 0.04);
}

TEST(ScriptPlayerTest, NoStepIsSkippedWhenTwoFallBetweenWakeUps) {
  const CommandScript s = Script();
  ScriptPlayer p(s, kPeriod);
  p.Advance(0.0);
  const auto out = p.Advance(0.52);  // both 0.5 and 0.51 have come
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].walk_m[0], 0.01);
  EXPECT_EQ(out[1].walk_m[0], 0.02);
  EXPECT_DOUBLE_EQ(p.NextWake(0.47), 0.5);  // the next step before the next period
}

TEST(ScriptPlayerTest, EndsAtTheEndAndStillSendsAStepAtTheEndTime) {
  const CommandScript s = ParseCommandScript("0 stand\n1 sit\n1 end\n", "s");
  ScriptPlayer p(s, kPeriod);
  p.Advance(0.0);
  const auto out = p.Advance(1.0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].mode_request, teleop_cmd_t::MODE_SIT);
  EXPECT_TRUE(p.done());
  EXPECT_TRUE(p.Advance(1.02).empty());
}

TEST(ScriptPlayerTest, AtTheEndWithNothingNewItStopsWithoutPublishing) {
  const CommandScript s = Script();
  ScriptPlayer p(s, kPeriod);
  p.Advance(0.0);
  p.Advance(0.52);
  EXPECT_TRUE(p.Advance(1.0).empty());
  EXPECT_TRUE(p.done());
}

}  // namespace
}  // namespace hexapod::teleop
