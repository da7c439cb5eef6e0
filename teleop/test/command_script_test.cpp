// Tests teleop/command_script.cpp: the command script format.

#include "teleop/command_script.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

namespace hexapod::teleop {
namespace {

std::string ErrorOf(std::string_view text) {
  try {
    ParseCommandScript(text, "s.txt");
  } catch (const ScriptError& e) {
    return e.what();
  }
  return "";
}

TEST(CommandScriptTest, ValuesHoldUntilChanged) {
  auto s = ParseCommandScript(R"(# a mission
0.0 stand
2.0 walk vx=0.04          # forward
3.5 walk vy=0.01
4.0 body z=0.01 roll=0.1
5.0 gait name=tripod k_max=12
6.0 turn rate=-0.3
7.0 neutral
8.0 sit
9.0 end
10.0 walk vx=1   # never read
)",
                              "s.txt");
  ASSERT_EQ(s.steps.size(), 8u);
  EXPECT_TRUE(s.has_end);
  EXPECT_EQ(s.end_s, 9.0);
  const auto& at4 = s.steps[3].command;
  EXPECT_EQ(at4.mode_request, teleop_cmd_t::MODE_STAND);
  EXPECT_EQ(at4.walk_m[0], 0.04);
  EXPECT_EQ(at4.walk_m[1], 0.01);
  EXPECT_EQ(at4.body_velocity[2], 0.01);
  EXPECT_EQ(at4.body_angular_rate[0], 0.1);
  const auto& at6 = s.steps[5].command;
  EXPECT_EQ(at6.gait_name, "tripod");
  EXPECT_EQ(at6.k_max, 12);
  EXPECT_EQ(at6.yaw_rate, -0.3);
  EXPECT_EQ(at6.body_velocity[2], 0.01);
  const auto& at7 = s.steps[6].command;
  EXPECT_EQ(at7.walk_m[0], 0.0);
  EXPECT_EQ(at7.yaw_rate, 0.0);
  EXPECT_EQ(at7.body_angular_rate[0], 0.0);
  EXPECT_EQ(at7.gait_name, "tripod");  // gait parameters are not rates: kept
  EXPECT_EQ(s.steps[7].command.mode_request, teleop_cmd_t::MODE_SIT);
  EXPECT_EQ(s.steps[7].line, 9);  // "# a mission" is line 1
}

TEST(CommandScriptTest, CommandAt) {
  auto s = ParseCommandScript("1 walk vx=0.02\n2 walk vx=0.03\n", "s");
  EXPECT_EQ(CommandAt(s, 0.5).walk_m[0], 0.0);
  EXPECT_EQ(CommandAt(s, 1.0).walk_m[0], 0.02);
  EXPECT_EQ(CommandAt(s, 1.99).walk_m[0], 0.02);
  EXPECT_EQ(CommandAt(s, 5).walk_m[0], 0.03);
  EXPECT_FALSE(s.has_end);
  EXPECT_EQ(s.end_s, 2.0);
}

TEST(CommandScriptTest, SameTimeLinesMerge) {
  auto s = ParseCommandScript("0 stand\n0 walk vx=0.01\n", "s");
  ASSERT_EQ(s.steps.size(), 1u);
  EXPECT_EQ(s.steps[0].command.mode_request, teleop_cmd_t::MODE_STAND);
  EXPECT_EQ(s.steps[0].command.walk_m[0], 0.01);
}

TEST(CommandScriptTest, ErrorsNameLineAndText) {
  EXPECT_THAT(ErrorOf("0 stand\n1 fly\n"), ::testing::HasSubstr("s.txt:2: unknown command 'fly'"));
  EXPECT_THAT(ErrorOf("0 walk vz=1\n"), ::testing::HasSubstr("unknown key 'vz'"));
  EXPECT_THAT(ErrorOf("0 walk vx=abc\n"), ::testing::HasSubstr("bad number 'abc'"));
  EXPECT_THAT(ErrorOf("0 walk vx=nan\n"), ::testing::HasSubstr("non-finite"));
  EXPECT_THAT(ErrorOf("2 stand\n1 sit\n"), ::testing::HasSubstr("s.txt:2: time goes backwards"));
  EXPECT_THAT(ErrorOf("0 gait name=gallop\n"), ::testing::HasSubstr("unknown gait"));
  EXPECT_THAT(ErrorOf("0 gait k_max=2.5\n"), ::testing::HasSubstr("k_max"));
  EXPECT_THAT(ErrorOf("0 stand now\n"), ::testing::HasSubstr("takes no arguments"));
  EXPECT_THAT(ErrorOf("stand\n"), ::testing::HasSubstr("expected '<time> <command>"));
  EXPECT_THAT(ErrorOf("-1 stand\n"), ::testing::HasSubstr("negative time"));
}

}  // namespace
}  // namespace hexapod::teleop

namespace hexapod::teleop {
namespace {

TEST(CommandScriptTest, AMistypedCommandWithArgumentsIsUnknownNotArgumentless) {
  EXPECT_THAT(ErrorOf("3 wlak vx=0.04\n"), ::testing::HasSubstr("s.txt:1: unknown command 'wlak'"));
}

std::vector<std::string> WarningsOf(std::string_view text, bool stand_needed = true) {
  return ScriptWarnings(ParseCommandScript(text, "s.txt"), "s.txt", 0.04, stand_needed);
}

TEST(CommandScriptTest, AValidScriptWithoutSurprisesHasNoWarnings) {
  EXPECT_THAT(WarningsOf("0 stand\n2 walk vx=0.04\n4 gait stride=0.05\n5 walk vx=0.05\n"),
              ::testing::IsEmpty());
}

TEST(CommandScriptTest, WarnsAboutADuplicateKey) {
  EXPECT_THAT(WarningsOf("0 stand\n1 walk vx=0.01 vx=0.02\n"),
              ::testing::ElementsAre("s.txt:2: key 'vx' given twice; the last value (0.02) holds"));
}

TEST(CommandScriptTest, WarnsAboutAWalkLongerThanTheStrideInForce) {
  EXPECT_THAT(WarningsOf("0 stand\n1 walk vx=0.04 vy=0.01\n"),
              ::testing::ElementsAre(::testing::HasSubstr("s.txt:2: walk vector 0.0412311 m is "
                                                          "longer than the stride 0.04 m")));
  // A gait line's stride is the one in force after it.
  EXPECT_THAT(WarningsOf("0 stand\n0 gait stride=0.02\n1 walk vx=0.03\n"),
              ::testing::ElementsAre(::testing::HasSubstr("stride 0.02 m")));
}

TEST(CommandScriptTest, WarnsWhenMotionComesBeforeAnyNeutralCommand) {
  EXPECT_THAT(WarningsOf("0 walk vx=0.02\n0.5 stand\n"),
              ::testing::ElementsAre(::testing::HasSubstr("s.txt:1: motion before any neutral")));
  // The player sends neutral commands before a first line later than 0.
  EXPECT_THAT(WarningsOf("1 walk vx=0.02\n1.5 stand\n"), ::testing::IsEmpty());
}

TEST(CommandScriptTest, WarnsWhenTheScriptNeverStands) {
  EXPECT_THAT(WarningsOf("0 neutral\n1 walk vx=0.02\n"),
              ::testing::ElementsAre("s.txt: the script never stands ('<t> stand'): the robot "
                                     "stays at rest"));
  EXPECT_THAT(WarningsOf("0 neutral\n1 walk vx=0.02\n", false), ::testing::IsEmpty());
}

TEST(CommandScriptTest, NextStepTime) {
  auto s = ParseCommandScript("1 walk vx=0.02\n2 walk vx=0.03\n", "s");
  EXPECT_EQ(NextStepTime(s, 0), 1.0);
  EXPECT_EQ(NextStepTime(s, 1.0), 2.0);  // strictly after
  EXPECT_EQ(NextStepTime(s, 2.0), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace hexapod::teleop
