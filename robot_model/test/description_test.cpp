// Tests robot_model/description.cpp: the loader accepts the shipped TigerBug file and
// rejects bad ones with a message that names the key and the value.

#include "robot_model/description.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace hexapod {
namespace {

std::string ShippedText() {
  std::ifstream in(HEXAPOD_DEFAULT_CONFIG);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Replaces the first line that starts with `start` by `replacement` (or deletes it).
std::string WithLine(const std::string& text, const std::string& start,
                     const std::string& replacement) {
  const size_t pos = text.find("\n" + start);
  EXPECT_NE(pos, std::string::npos) << "no line starts with " << start << " in the shipped file";
  if (pos == std::string::npos) return text;
  size_t end = text.find('\n', pos + 1);
  return text.substr(0, pos + 1) + replacement + text.substr(end);
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseRobotDescription(text, "test.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(DescriptionTest, ShippedFileLoads) {
  RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  EXPECT_EQ(d.name, "TigerBug");
  EXPECT_DOUBLE_EQ(d.L(1), 0.100);
  EXPECT_DOUBLE_EQ(d.L(6), 0.015);
  EXPECT_DOUBLE_EQ(d.gait.stride_m, 0.04);         // the paper's best stride
  EXPECT_DOUBLE_EQ(d.gait.foot_height_m, 0.0175);  // and foot height
  EXPECT_EQ(d.gait.k_max, 10);
  EXPECT_EQ(d.servo.ticks_per_revolution, 4096);
  EXPECT_NEAR(d.servo.ResolutionRad(), 0.0015340, 1e-7);
  EXPECT_NEAR(d.TotalMassKg(), 0.80 + 6 * 0.19, 1e-12);
  // XL430 at 57 rpm and 50 Hz: 0.119 rad per tick.
  EXPECT_NEAR(d.MaxJointStepRad(), 5.969 / 50.0, 1e-12);
}

TEST(DescriptionTest, ServoSectionHoldsTheXl430sControlTableValues) {
  const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  EXPECT_EQ(d.servo.position_p_gain, 1600);  // 2.5 x the factory 640 (tigerbug.toml)
  EXPECT_EQ(d.servo.position_i_gain, 0);
  EXPECT_EQ(d.servo.position_d_gain, 4000);
  EXPECT_EQ(d.servo.pwm_limit, 885);
  EXPECT_GT(d.servo.control_rate_hz, 1000.0);
  EXPECT_THAT(ErrorOf(WithLine(ShippedText(), "pwm_limit", "pwm_limit = 886")),
              ::testing::HasSubstr("servo.pwm_limit"));
  EXPECT_THAT(ErrorOf(WithLine(ShippedText(), "position_p_gain", "position_p_gain = -1")),
              ::testing::HasSubstr("servo.position_p_gain"));
  EXPECT_THAT(ErrorOf(WithLine(ShippedText(), "backlash", "backlash = 1.0")),
              ::testing::HasSubstr("servo.backlash"));
}

TEST(DescriptionTest, NegativeLengthNamesKeyAndValue) {
  std::string err = ErrorOf(WithLine(ShippedText(), "L3", "L3 = -0.045"));
  EXPECT_THAT(err, ::testing::HasSubstr("test.toml"));
  EXPECT_THAT(err, ::testing::HasSubstr("geometry.L3"));
  EXPECT_THAT(err, ::testing::HasSubstr("-0.045"));
}

TEST(DescriptionTest, MissingKeyIsNamed) {
  std::string err = ErrorOf(WithLine(ShippedText(), "foot_height", ""));
  EXPECT_THAT(err, ::testing::HasSubstr("gait.foot_height"));
  EXPECT_THAT(err, ::testing::HasSubstr("missing"));
}

TEST(DescriptionTest, WrongTypeIsNamed) {
  std::string err = ErrorOf(WithLine(ShippedText(), "k_max", "k_max = \"ten\""));
  EXPECT_THAT(err, ::testing::HasSubstr("gait.k_max"));
  EXPECT_THAT(err, ::testing::HasSubstr("integer"));
}

TEST(DescriptionTest, UnknownGaitNameIsNamed) {
  std::string err = ErrorOf(WithLine(ShippedText(), "name = \"pair\"", "name = \"gallop\""));
  EXPECT_THAT(err, ::testing::HasSubstr("gait.name"));
  EXPECT_THAT(err, ::testing::HasSubstr("gallop"));
}

TEST(DescriptionTest, UnknownKeyIsRejected) {
  // "kmax" for "k_max": refused, as the sim config refuses its typos, instead of running with
  // the value it meant to change.
  std::string err = ErrorOf(WithLine(ShippedText(), "k_max", "k_max = 10\nkmax = 12"));
  EXPECT_THAT(err, ::testing::HasSubstr("key 'gait.kmax': unknown key"));
}

TEST(DescriptionTest, HomeOutsideLimitsIsRejected) {
  std::string err = ErrorOf(WithLine(ShippedText(), "home", "home = [0.0, 2.5, -0.35]"));
  EXPECT_THAT(err, ::testing::HasSubstr("joints.home"));
  EXPECT_THAT(err, ::testing::HasSubstr("2.5"));
}

TEST(DescriptionTest, InvertedLimitsAreRejected) {
  std::string err = ErrorOf(WithLine(ShippedText(), "min", "min = [0.8, -1.2, -2.0]"));
  EXPECT_THAT(err, ::testing::HasSubstr("joints.min"));
}

TEST(DescriptionTest, SyntaxErrorGivesLine) {
  std::string err = ErrorOf("name = \"x\"\n[geometry\n");
  EXPECT_THAT(err, ::testing::HasSubstr("test.toml:2"));
}

TEST(DescriptionTest, UnreadableFile) {
  EXPECT_THROW(LoadRobotDescription("/nonexistent/robot.toml"), ConfigError);
}

}  // namespace
}  // namespace hexapod
