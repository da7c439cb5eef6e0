// Tests sweep/axis.cpp: --axis flags and axis files become (key, TOML literal) axes in order,
// and every malformed one is refused with a message naming the flag or the file and key.

#include "sweep/axis.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

#include "sweep/sweep_error.h"

namespace hexapod::sweep {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const SweepError& e) {
    return e.what();
  }
  return "";
}

TEST(AxisFlagTest, KeyAndValuesAsGiven) {
  const Axis a = ParseAxisFlag("gait.stride=0.02,0.04");
  EXPECT_EQ(a.key, "gait.stride");
  EXPECT_THAT(a.values, ElementsAre("0.02", "0.04"));
  EXPECT_THAT(ParseAxisFlag("sim.physics.rate=100,1e3").values, ElementsAre("100", "1e3"));
  EXPECT_THAT(ParseAxisFlag("controller.recentre=true,false").values, ElementsAre("true", "false"));
}

TEST(AxisFlagTest, ABareWordIsAString) {
  EXPECT_THAT(ParseAxisFlag("gait.name=pair,tripod").values, ElementsAre("\"pair\"", "\"tripod\""));
  EXPECT_THAT(ParseAxisFlag("gait.name=\"wave\"").values, ElementsAre("\"wave\""));
  EXPECT_EQ(DisplayValue("\"pair\""), "pair");
  EXPECT_EQ(DisplayValue("0.02"), "0.02");
}

TEST(AxisFlagTest, MalformedFlagsNameTheFlag) {
  EXPECT_THAT(ErrorOf([] { ParseAxisFlag("gait.stride"); }), HasSubstr("--axis 'gait.stride'"));
  EXPECT_THAT(ErrorOf([] { ParseAxisFlag("stride=0.02"); }), HasSubstr("not a section.key"));
  EXPECT_THAT(ErrorOf([] { ParseAxisFlag("Gait.stride=0.02"); }), HasSubstr("not a section.key"));
  EXPECT_THAT(ErrorOf([] { ParseAxisFlag("gait..stride=0.02"); }), HasSubstr("not a section.key"));
  EXPECT_THAT(ErrorOf([] { ParseAxisFlag("gait.stride="); }), HasSubstr("an empty value"));
  EXPECT_THAT(ErrorOf([] { ParseAxisFlag("gait.stride=0.02,,0.04"); }),
              HasSubstr("an empty value"));
  EXPECT_THAT(ErrorOf([] { ParseAxisFlag("gait.stride=0.02,"); }), HasSubstr("an empty value"));
}

TEST(AxisFileTest, EveryArrayIsAnAxisInFileOrder) {
  const std::vector<Axis> axes = ParseAxisFile(
      "[sim.physics]\nrate = [250, 500]\n[gait]\nstride = [0.02, 0.0175, 1.0]\n"
      "name = ['pair', \"tripod\"]\n",
      "axes.toml");
  ASSERT_EQ(axes.size(), 3u);
  EXPECT_EQ(axes[0].key, "sim.physics.rate");
  EXPECT_THAT(axes[0].values, ElementsAre("250", "500"));
  EXPECT_EQ(axes[1].key, "gait.stride");
  EXPECT_THAT(axes[1].values, ElementsAre("0.02", "0.0175", "1.0"));  // floats stay floats
  EXPECT_EQ(axes[2].key, "gait.name");
  EXPECT_THAT(axes[2].values, ElementsAre("\"pair\"", "\"tripod\""));
}

TEST(AxisFileTest, MalformedFilesNameTheFileAndKey) {
  EXPECT_THAT(ErrorOf([] { ParseAxisFile("[gait]\nstride = 0.02\n", "a.toml"); }),
              HasSubstr("a.toml: key 'gait.stride': must be an array"));
  EXPECT_THAT(ErrorOf([] { ParseAxisFile("[gait]\nstride = []\n", "a.toml"); }),
              HasSubstr("a.toml: key 'gait.stride': has no values"));
  EXPECT_THAT(ErrorOf([] { ParseAxisFile("stride = [1]\n", "a.toml"); }), HasSubstr("section.key"));
  EXPECT_THAT(ErrorOf([] { ParseAxisFile("[gait\n", "a.toml"); }), HasSubstr("a.toml:1"));
  EXPECT_THAT(ErrorOf([] { ParseAxisFile("# nothing\n", "a.toml"); }), HasSubstr("no axis"));
  EXPECT_THAT(ErrorOf([] { LoadAxisFile("/nonexistent/axes.toml"); }), HasSubstr("cannot open"));
}

TEST(AxisTest, AKeyMayBeSweptOnce) {
  EXPECT_THAT(ErrorOf([] {
                CheckDistinctKeys({ParseAxisFlag("gait.stride=1"), ParseAxisFlag("gait.stride=2")});
              }),
              HasSubstr("'gait.stride' is given twice"));
  EXPECT_EQ(ErrorOf([] { CheckDistinctKeys({ParseAxisFlag("gait.stride=1")}); }), "");
}

}  // namespace
}  // namespace hexapod::sweep
