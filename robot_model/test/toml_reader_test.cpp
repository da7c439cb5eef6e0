// Tests robot_model/toml_reader.cpp: every getter's value, its fallback when the key is
// absent, and its error, which names the source, the (prefixed) key and the value.

#include "robot_model/toml_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <string>

namespace hexapod {
namespace {

using ::testing::HasSubstr;

constexpr std::array<std::string_view, 3> kGaits = {"pair", "tripod", "wave"};
constexpr std::array<std::string_view, 2> kSticks = {"left", "right"};

// The message of the ConfigError `f` throws, or "" when it throws none.
std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TomlReaderTest, ParseErrorNamesSourceLineAndColumn) {
  EXPECT_THAT(ErrorOf([] { TomlDocument::Parse("a = 1\n[b\n", "t.toml"); }),
              HasSubstr("t.toml:2:"));
  EXPECT_THAT(ErrorOf([] { TomlDocument::Parse("a = \n", "t.toml"); }),
              HasSubstr("TOML syntax error"));
}

TEST(TomlReaderTest, ReadConfigFile) {
  EXPECT_EQ(ErrorOf([] { ReadConfigFile("/nonexistent/x.toml", "thing file"); }),
            "/nonexistent/x.toml: cannot open the thing file");
  const std::string text = ReadConfigFile(HEXAPOD_DEFAULT_CONFIG, "robot description");
  EXPECT_THAT(text, HasSubstr("[geometry]"));
}

TEST(TomlReaderTest, FormatConfigNumber) {
  EXPECT_EQ(FormatConfigNumber(-0.045), "-0.045");
  EXPECT_EQ(FormatConfigNumber(1e12), "1e+12");
  EXPECT_EQ(FormatConfigNumber(5), "5");
}

TEST(TomlReaderTest, NumbersAreRead) {
  const TomlDocument doc = TomlDocument::Parse("a = 1.5\ni = 3\n[t]\nb = -2.0\n", "t.toml");
  TomlReader r = doc.Root();
  EXPECT_EQ(r.Number("a"), 1.5);
  EXPECT_EQ(r.Number("i"), 3.0);  // an integer is a number
  EXPECT_EQ(r.Number("t.b"), -2.0);
  EXPECT_EQ(r.Positive("a"), 1.5);
  EXPECT_EQ(r.NonNegative("i"), 3.0);
  EXPECT_EQ(r.InRange("a", 0, 1.5), 1.5);  // both ends closed
  EXPECT_EQ(r.InRange("i", 3, 4), 3.0);
  EXPECT_EQ(r.InRange("a", 0, 2, TomlReader::Interval::kOpenBelow), 1.5);
  EXPECT_EQ(r.InRangeOr("a", 0, 2, 0.25), 1.5);
  EXPECT_EQ(r.InRangeOr("absent", 0, 1, 0.25), 0.25);  // the fallback, even outside the range
  EXPECT_EQ(r.InRangeOr("t.absent", 0, 1, 7), 7.0);
}

TEST(TomlReaderTest, OtherTypesAreRead) {
  const TomlDocument doc = TomlDocument::Parse(
      "n = 4096\nb = true\ns = \"XL430\"\ng = \"wave\"\nv = [0.5, -1, 2.0]\n"
      "w = [0.5, 1, 2.0]\n",
      "t.toml");
  TomlReader r = doc.Root();
  EXPECT_EQ(r.Int("n", 1, 1000000), 4096);
  EXPECT_EQ(r.IntOr("n", 1, 1000000, 7), 4096);
  EXPECT_EQ(r.IntOr("absent", 1, 10, 70), 70);
  EXPECT_TRUE(r.Bool("b"));
  EXPECT_TRUE(r.BoolOr("b", false));
  EXPECT_FALSE(r.BoolOr("absent", false));
  EXPECT_EQ(r.String("s"), "XL430");
  EXPECT_EQ(r.StringOr("s", "x"), "XL430");
  EXPECT_EQ(r.StringOr("absent", "x"), "x");
  EXPECT_EQ(r.Choice("g", kGaits), 2u);
  EXPECT_EQ(r.ChoiceOr("g", kGaits, 0), 2u);
  EXPECT_EQ(r.ChoiceOr("absent", kGaits, 1), 1u);
  EXPECT_EQ(r.Numbers<3>("v"), (std::array<double, 3>{0.5, -1.0, 2.0}));
  EXPECT_EQ(r.PositiveNumbers<3>("w"), (std::array<double, 3>{0.5, 1.0, 2.0}));
}

// One bad value of key x, the getter that reads it, and what the error says after
// "t.toml: key 'x': ".
struct ErrorCase {
  const char* toml;
  std::function<void(TomlReader&)> read;
  const char* what;
};

TEST(TomlReaderTest, EveryGetterNamesKeyAndValueInItsError) {
  using Interval = TomlReader::Interval;
  using R = TomlReader&;
  const ErrorCase cases[] = {
      {"", [](R r) { r.Number("x"); }, "missing"},
      {"x = \"x\"", [](R r) { r.Number("x"); }, "must be a number"},
      {"x = true", [](R r) { r.Number("x"); }, "must be a number"},
      {"x = nan", [](R r) { r.Number("x"); }, "must be finite, got nan"},
      {"x = -inf", [](R r) { r.Number("x"); }, "must be finite, got -inf"},
      {"", [](R r) { r.Positive("x"); }, "missing"},
      {"x = 0", [](R r) { r.Positive("x"); }, "must be > 0, got 0"},
      {"x = -0.045", [](R r) { r.Positive("x"); }, "must be > 0, got -0.045"},
      {"x = -0.5", [](R r) { r.NonNegative("x"); }, "must be >= 0, got -0.5"},
      {"x = []", [](R r) { r.NonNegative("x"); }, "must be a number"},
      {"", [](R r) { r.InRange("x", 0, 1); }, "missing"},
      {"x = 1.5", [](R r) { r.InRange("x", 0, 0.95); }, "must be in [0, 0.95], got 1.5"},
      {"x = -5.0", [](R r) { r.InRangeOr("x", 10, 1e5, 1000); }, "must be in [10, 100000], got -5"},
      {"x = 0", [](R r) { r.InRange("x", 0, 2, Interval::kOpenBelow); },
       "must be in (0, 2], got 0"},
      {"x = nan", [](R r) { r.InRangeOr("x", 0, 10, 1); }, "must be finite, got nan"},
      {"x = \"fast\"", [](R r) { r.InRangeOr("x", 0, 10, 1); }, "must be a number"},
      {"", [](R r) { r.Int("x", 1, 64); }, "missing"},
      {"x = \"ten\"", [](R r) { r.Int("x", 1, 10); }, "must be an integer"},
      {"x = 2.0", [](R r) { r.IntOr("x", 1, 10, 1); }, "must be an integer"},
      {"x = 0", [](R r) { r.IntOr("x", 1, 64, 4); }, "must be in 1..64, got 0"},
      {"x = 65", [](R r) { r.Int("x", 1, 64); }, "must be in 1..64, got 65"},
      {"", [](R r) { r.Bool("x"); }, "missing"},
      {"x = 1", [](R r) { r.BoolOr("x", false); }, "must be true or false"},
      {"x = \"yes\"", [](R r) { r.Bool("x"); }, "must be true or false"},
      {"", [](R r) { r.String("x"); }, "missing"},
      {"x = 3", [](R r) { r.String("x"); }, "must be a string"},
      {"x = [\"a\"]", [](R r) { r.StringOr("x", ""); }, "must be a string"},
      {"", [](R r) { r.Choice("x", kGaits); }, "missing"},
      {"x = \"gallop\"", [](R r) { r.Choice("x", kGaits); },
       "must be \"pair\", \"tripod\" or \"wave\", got \"gallop\""},
      {"x = \"up\"", [](R r) { r.ChoiceOr("x", kSticks, 0); },
       "must be \"left\" or \"right\", got \"up\""},
      {"x = 1", [](R r) { r.ChoiceOr("x", kSticks, 0); }, "must be \"left\" or \"right\""},
      {"", [](R r) { r.Numbers<3>("x"); }, "missing"},
      {"x = [1.0, 2.0]", [](R r) { r.Numbers<3>("x"); }, "must be an array of 3 numbers"},
      {"x = [1, 2, 3, 4]", [](R r) { r.Numbers<3>("x"); }, "must be an array of 3 numbers"},
      {"x = 1.0", [](R r) { r.Numbers<2>("x"); }, "must be an array of 2 numbers"},
      {"x = [1.0, \"x\", 2.0]", [](R r) { r.Numbers<3>("x"); }, "element 1 must be a number"},
      {"x = [1.0, 2.0, inf]", [](R r) { r.Numbers<3>("x"); }, "element 2 must be finite"},
      {"x = [1, 0, -2]", [](R r) { r.PositiveNumbers<3>("x"); }, "element 1 must be > 0, got 0"},
      // Every element is checked to be a finite number before any is checked to be > 0.
      {"x = [-1, nan, 1]", [](R r) { r.PositiveNumbers<3>("x"); }, "element 1 must be finite"},
      {"x = 3", [](R r) { r.Table("x"); }, "must be a table"},
  };
  for (const ErrorCase& c : cases) {
    std::string error;
    try {
      const TomlDocument doc = TomlDocument::Parse(c.toml, "t.toml");
      TomlReader r = doc.Root();
      c.read(r);
    } catch (const ConfigError& e) {
      error = e.what();
    }
    EXPECT_EQ(error, std::string("t.toml: key 'x': ") + c.what) << "reading: " << c.toml;
  }
}

TEST(TomlReaderTest, HasAndFail) {
  const TomlDocument doc = TomlDocument::Parse("[a]\nb = 1\n", "t.toml");
  TomlReader r = doc.Root();
  EXPECT_TRUE(r.Has("a.b"));
  EXPECT_TRUE(r.Has("a"));
  EXPECT_FALSE(r.Has("a.c"));
  EXPECT_FALSE(r.Has("b"));
  EXPECT_EQ(r.Path("a.b"), "a.b");
  EXPECT_EQ(ErrorOf([&] { r.Fail("a.b", "must differ from a.c"); }),
            "t.toml: key 'a.b': must differ from a.c");
}

TEST(TomlReaderTest, TableNamesItsKeysWithThePrefix) {
  const TomlDocument doc = TomlDocument::Parse("[sim.sensors.accel]\nnoise = -1.0\n", "t.toml");
  TomlReader sensors = doc.Root().Table("sim").Table("sensors");
  TomlReader accel = sensors.Table("accel");
  EXPECT_EQ(accel.Path("noise"), "sim.sensors.accel.noise");
  EXPECT_EQ(ErrorOf([&] { accel.InRangeOr("noise", 0, 1e6, 0); }),
            "t.toml: key 'sim.sensors.accel.noise': must be in [0, 1e+06], got -1");
  EXPECT_EQ(ErrorOf([&] { accel.Number("bias"); }),
            "t.toml: key 'sim.sensors.accel.bias': missing");
}

TEST(TomlReaderTest, AbsentTableReadsAsEmpty) {
  const TomlDocument doc = TomlDocument::Parse("", "t.toml");
  TomlReader gyro = doc.Root().Table("sim").Table("gyro");
  EXPECT_EQ(gyro.InRangeOr("noise", 0, 1, 0.001), 0.001);
  EXPECT_FALSE(gyro.Has("noise"));
  EXPECT_EQ(ErrorOf([&] { gyro.Number("noise"); }), "t.toml: key 'sim.gyro.noise': missing");
  EXPECT_EQ(ErrorOf([&] { gyro.RejectUnknownKeys(); }), "");
}

TEST(TomlReaderTest, SubTableThatIsNotATable) {
  const TomlDocument doc = TomlDocument::Parse("[sim]\nphysics = 1\n", "t.toml");
  TomlReader sim = doc.Root().Table("sim");
  EXPECT_EQ(ErrorOf([&] { sim.Table("physics"); }), "t.toml: key 'sim.physics': must be a table");
}

TEST(TomlReaderTest, RejectUnknownKeysOfATable) {
  const TomlDocument doc =
      TomlDocument::Parse("[sim.contact]\nstiffness = 5.0\nstifness = 5.0\n", "t.toml");
  TomlReader contact = doc.Root().Table("sim").Table("contact");
  contact.InRangeOr("stiffness", 0, 1e12, 1);
  EXPECT_EQ(ErrorOf([&] { contact.RejectUnknownKeys(); }),
            "t.toml: key 'sim.contact.stifness': unknown key");
}

TEST(TomlReaderTest, RejectUnknownKeysPassesWhenAllAreRead) {
  const TomlDocument doc = TomlDocument::Parse("a = 1\nb = true\n[t]\nc = 2\n", "t.toml");
  TomlReader r = doc.Root();
  r.Number("a");
  r.BoolOr("b", false);
  r.Has("absent");
  TomlReader t = r.Table("t");
  EXPECT_EQ(ErrorOf([&] { r.RejectUnknownKeys(); }), "");  // t is known; t checks itself
  EXPECT_EQ(ErrorOf([&] { t.RejectUnknownKeys(); }), "t.toml: key 't.c': unknown key");
  t.Int("c", 0, 5);
  EXPECT_EQ(ErrorOf([&] { t.RejectUnknownKeys(); }), "");
}

TEST(TomlReaderTest, RejectUnknownKeysNamesAnUnknownTable) {
  const TomlDocument doc = TomlDocument::Parse("a = 1\n[wlak]\nstick = \"left\"\n", "t.toml");
  TomlReader r = doc.Root();
  r.Number("a");
  r.StringOr("walk.stick", "");
  EXPECT_EQ(ErrorOf([&] { r.RejectUnknownKeys(); }), "t.toml: key 'wlak': unknown table");
}

TEST(TomlReaderTest, RejectUnknownKeysLooksInsideTablesReadByDottedPath) {
  const TomlDocument doc =
      TomlDocument::Parse("[walk]\nstick = \"left\"\ndeadzone = 0.2\n[body]\nramp = 1\n", "t.toml");
  TomlReader r = doc.Root();
  r.ChoiceOr("walk.stick", kSticks, 0);
  r.InRangeOr("walk.dead_zone", 0, 1, 0);
  r.InRangeOr("body.ramp", 0, 10, 0);
  EXPECT_EQ(ErrorOf([&] { r.RejectUnknownKeys(); }), "t.toml: key 'walk.deadzone': unknown key");
}

TEST(TomlReaderTest, RejectUnknownKeysWantsATableWhereADottedPathLeads) {
  const TomlDocument doc = TomlDocument::Parse("walk = 3\n", "t.toml");
  TomlReader r = doc.Root();
  EXPECT_EQ(r.InRangeOr("walk.dead_zone", 0, 1, 0.5), 0.5);  // not there: walk is no table
  EXPECT_EQ(ErrorOf([&] { r.RejectUnknownKeys(); }), "t.toml: key 'walk': must be a table");
}

}  // namespace
}  // namespace hexapod
