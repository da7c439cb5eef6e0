// Tests launch/profile.cpp: profile parsing, placeholders, stop order and back-off.

#include "launch/profile.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

namespace hexapod::launch {
namespace {

constexpr const char* kProfile = R"(
description = "test"
[vars]
script = "default.txt"
[[process]]
name = "logger"
command = ["hexapod-log", "record"]
stop_last = true
[[process]]
name = "sim"
command = ["hexapod-sim", "--speed", "{speed}"]
restart = "always"
backoff_initial = 0.25
backoff_max = 1.0
[[process]]
name = "teleop"
command = ["hexapod-teleop", "--script={script}"]
restart = "no"
exit_stops_all = true
lcm_url = false
)";

std::string ErrorOf(std::string_view text,
                    std::map<std::string, std::string> vars = {{"speed", "1"}}) {
  try {
    ParseProfile(text, "p.toml", vars);
  } catch (const ProfileError& e) {
    return e.what();
  }
  return "";
}

TEST(ProfileTest, ParsesProcessesAndSubstitutesVariables) {
  Profile p = ParseProfile(kProfile, "p.toml", {{"speed", "0"}});
  ASSERT_EQ(p.processes.size(), 3u);
  EXPECT_EQ(p.processes[1].command, (std::vector<std::string>{"hexapod-sim", "--speed", "0"}));
  EXPECT_EQ(p.processes[2].command[1], "--script=default.txt");
  EXPECT_TRUE(p.processes[0].stop_last);
  EXPECT_EQ(p.processes[1].restart, RestartPolicy::kAlways);
  EXPECT_EQ(p.processes[0].restart, RestartPolicy::kOnFailure);
  EXPECT_FALSE(p.processes[2].pass_lcm_url);
  EXPECT_TRUE(p.processes[2].exit_stops_all);
  // --var overrides [vars].
  Profile q = ParseProfile(kProfile, "p.toml", {{"speed", "1"}, {"script", "m.txt"}});
  EXPECT_EQ(q.processes[2].command[1], "--script=m.txt");
}

TEST(ProfileTest, AVariableTheProfileDoesNotHaveIsRefused) {
  // "prot" for "port" must not leave the robot on the default port.
  EXPECT_THAT(ErrorOf(kProfile, {{"speed", "1"}, {"scirpt", "m.txt"}}),
              ::testing::HasSubstr("--var scirpt: the profile has no variable {scirpt} (it has: "
                                   "script, speed)"));
  // A placeholder the profile uses without a default is a variable too.
  EXPECT_EQ(ErrorOf(kProfile, {{"speed", "1"}}), "");
}

TEST(ProfileTest, BuiltinsFillCommandsAndVariableDefaults) {
  constexpr const char* kText = R"(
[vars]
script = "{data_dir}/missions/demo.txt"
[[process]]
name = "teleop"
command = ["hexapod-teleop", "--script", "{script}", "--config", "{data_dir}/config/x.toml"]
)";
  const std::map<std::string, std::string> builtins = {{"data_dir", "/usr/share/hexapod"}};
  Profile p = ParseProfile(kText, "p.toml", {}, builtins);
  EXPECT_EQ(p.processes[0].command,
            (std::vector<std::string>{"hexapod-teleop", "--script",
                                      "/usr/share/hexapod/missions/demo.txt", "--config",
                                      "/usr/share/hexapod/config/x.toml"}));
  // --var replaces the default whole; a builtin is not a --var variable.
  p = ParseProfile(kText, "p.toml", {{"script", "m.txt"}}, builtins);
  EXPECT_EQ(p.processes[0].command[2], "m.txt");
  try {
    ParseProfile(kText, "p.toml", {{"data_dir", "/x"}}, builtins);
    ADD_FAILURE() << "--var data_dir accepted";
  } catch (const ProfileError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("(it has: script)"));
  }
  // Without the builtin the placeholder is undefined.
  EXPECT_THAT(ErrorOf(kText, {}), ::testing::HasSubstr("undefined variable {data_dir}"));
}

TEST(ProfileTest, PublishersStopBeforeTheLogger) {
  Profile p = ParseProfile(kProfile, "p.toml", {{"speed", "1"}});
  EXPECT_EQ(StopOrder(p), (std::vector<size_t>{2, 1, 0}));
}

TEST(ProfileTest, BackoffDoublesUpToTheMaximum) {
  Profile p = ParseProfile(kProfile, "p.toml", {{"speed", "1"}});
  const ProcessSpec& sim = p.processes[1];
  EXPECT_DOUBLE_EQ(RestartDelay(sim, true, 1), 0.25);
  EXPECT_DOUBLE_EQ(RestartDelay(sim, true, 2), 0.5);
  EXPECT_DOUBLE_EQ(RestartDelay(sim, true, 3), 1.0);
  EXPECT_DOUBLE_EQ(RestartDelay(sim, true, 10), 1.0);
  EXPECT_DOUBLE_EQ(RestartDelay(sim, false, 0), 0.25);  // "always" restarts a clean exit too
  const ProcessSpec& logger = p.processes[0];           // "on-failure"
  EXPECT_LT(RestartDelay(logger, false, 0), 0);
  EXPECT_DOUBLE_EQ(RestartDelay(logger, true, 1), 0.5);
  EXPECT_LT(RestartDelay(p.processes[2], true, 1), 0);  // "no"
}

TEST(ProfileTest, ErrorsNameTheKey) {
  EXPECT_THAT(ErrorOf(kProfile, {}), ::testing::HasSubstr("undefined variable {speed}"));
  EXPECT_THAT(ErrorOf("[[process]]\nname = \"a\"\n"), ::testing::HasSubstr("process[0].command"));
  EXPECT_THAT(ErrorOf("[[process]]\nname = \"a\"\ncommand = [\"x\"]\nrestart = \"sometimes\"\n"),
              ::testing::HasSubstr("process[0].restart"));
  EXPECT_THAT(ErrorOf("[[process]]\nname = \"a\"\ncommand = [\"x\"]\n[[process]]\nname = "
                      "\"a\"\ncommand = [\"y\"]\n"),
              ::testing::HasSubstr("duplicate name"));
  EXPECT_THAT(ErrorOf("description = \"x\"\n"), ::testing::HasSubstr("process: missing"));
  EXPECT_THAT(ErrorOf("[[process]]\nname = \"a\"\ncommand = [\"x\"]\nbackoff_max = -1\n"),
              ::testing::HasSubstr("process[0].backoff_max"));
}

TEST(ProfileTest, TeleopChoiceReplacesTheProfilesInput) {
  Profile p = ParseProfile(R"(
[[process]]
name = "sim"
command = ["hexapod-sim", "--lockstep"]
[[process]]
name = "teleop"
command = ["hexapod-teleop", "--rate", "50"]
)",
                           "t.toml", {});
  Profile keyboard = p;
  ChooseTeleop("keyboard", &keyboard);
  EXPECT_THAT(keyboard.processes[1].command,
              testing::ElementsAre("hexapod-teleop", "--rate", "50", "--keyboard"));
  Profile script = keyboard;
  ChooseTeleop("script=/m.txt", &script);  // the keyboard gives way; lockstep: sim clock
  EXPECT_THAT(
      script.processes[1].command,
      testing::ElementsAre("hexapod-teleop", "--rate", "50", "--script", "/m.txt", "--sim-clock"));
  Profile gamepad = script;
  ChooseTeleop("gamepad", &gamepad);
  EXPECT_THAT(gamepad.processes[1].command, testing::ElementsAre("hexapod-teleop", "--rate", "50"));
  EXPECT_THROW(ChooseTeleop("joystick", &p), ProfileError);
  EXPECT_THROW(ChooseTeleop("script=", &p), ProfileError);
  Profile no_teleop =
      ParseProfile("[[process]]\nname = \"sim\"\ncommand = [\"x\"]\n", "n.toml", {});
  EXPECT_THROW(ChooseTeleop("keyboard", &no_teleop), ProfileError);
}

TEST(ProfileTest, EveryShippedProfileIsListedWithItsDescription) {
  const auto profiles = ProfileDescriptions(HEXAPOD_PROFILES_DIR);
  for (const char* name : {"robot", "sim", "sim-mission", "station", "twin", "twin-emu"}) {
    ASSERT_EQ(profiles.count(name), 1u) << name;
    EXPECT_FALSE(profiles.at(name).empty()) << name;
  }
}

TEST(ProfileTest, SimProfilesPassTheTerrainToTheSimulator) {
  // --var terrain=FILE reaches hexapod-sim --terrain; the default "" is flat ground.
  const std::map<std::string, std::string> builtins = {{"data_dir", "/usr/share/hexapod"}};
  for (const char* name : {"sim", "sim-mission"}) {
    const std::string path = std::string(HEXAPOD_PROFILES_DIR) + "/" + name + ".toml";
    auto sim_command = [&](const Profile& p) {
      for (const ProcessSpec& s : p.processes)
        if (s.name == "sim") return s.command;
      return std::vector<std::string>{};
    };
    const std::vector<std::string> course =
        sim_command(LoadProfile(path, {{"terrain", "/c/step.toml"}}, builtins));
    const auto at = std::find(course.begin(), course.end(), "--terrain");
    ASSERT_NE(at, course.end()) << name;
    ASSERT_NE(at + 1, course.end()) << name;
    EXPECT_EQ(*(at + 1), "/c/step.toml") << name;
    const std::vector<std::string> flat = sim_command(LoadProfile(path, {}, builtins));
    const auto flat_at = std::find(flat.begin(), flat.end(), "--terrain");
    ASSERT_NE(flat_at, flat.end()) << name;
    EXPECT_EQ(*(flat_at + 1), "") << name;
  }
}

TEST(ProfileTest, SimProfilesPassTheFootingAndLevellingToTheController) {
  // --var footing=adaptive and --var level=level reach hexapod-gait; the paper's by default.
  const std::map<std::string, std::string> builtins = {{"data_dir", "/usr/share/hexapod"}};
  for (const char* name : {"sim", "sim-mission"}) {
    const std::string path = std::string(HEXAPOD_PROFILES_DIR) + "/" + name + ".toml";
    auto flag = [&](const Profile& p, const std::string& which) {
      for (const ProcessSpec& s : p.processes) {
        if (s.name != "gait") continue;
        const auto at = std::find(s.command.begin(), s.command.end(), which);
        if (at != s.command.end() && at + 1 != s.command.end()) return *(at + 1);
      }
      return std::string("(missing)");
    };
    const Profile defaults = LoadProfile(path, {}, builtins);
    EXPECT_EQ(flag(defaults, "--footing"), "blind") << name;
    EXPECT_EQ(flag(defaults, "--level"), "off") << name;
    const Profile adaptive =
        LoadProfile(path, {{"footing", "adaptive"}, {"level", "level"}}, builtins);
    EXPECT_EQ(flag(adaptive, "--footing"), "adaptive") << name;
    EXPECT_EQ(flag(adaptive, "--level"), "level") << name;
  }
}

}  // namespace
}  // namespace hexapod::launch
