// Replays the golden logs of tests/data/ (recorded from the real hexapod-gait by
// logger/record_golden.sh) through the gait controller core: every joint command must come
// out byte for byte. And the check can fail: one flipped byte in a logged command, or a
// changed gait parameter, is reported as a divergence at the right tick.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "bus/channels.h"
#include "logger/log_files.h"
#include "logger/log_reader.h"
#include "logger/test/log_test_util.h"

namespace hexapod::logger {
namespace {

const std::string kData = std::string(HEXAPOD_SOURCE_DIR) + "/tests/data/";

class GoldenLogTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::string Path() const { return kData + GetParam() + ".lcmlog"; }
  RobotDescription robot_ = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
};

TEST_P(GoldenLogTest, ReplaysBitForBit) {
  ASSERT_TRUE(std::filesystem::exists(Path())) << Path();
  // With the settings the log records (HEXAPOD_GAIT_CONFIG), as `hexapod-log replay` does.
  RobotDescription robot = robot_;
  const RecordedSettings settings = RecordedConfig(LoadLog(Path()).input, &robot, 0);
  EXPECT_TRUE(settings.from_log) << settings.warning;
  const ReplayResult r = ReplayLog(LoadLog(Path()), robot, settings.config, {});
  EXPECT_TRUE(r.ok()) << FormatReplay(r);
  EXPECT_GT(r.commands, 100);
  EXPECT_EQ(r.identical, r.commands);
  EXPECT_TRUE(r.read_issues.empty());
}

TEST_P(GoldenLogTest, OneFlippedByteInACommandIsADivergence) {
  // Flip the lowest mantissa byte of position[4] in the 60th joint command.
  testing::TempDir dir;
  auto bytes = testing::ReadBytes(Path());
  LogReader reader(Path());
  int n = 0;
  int64_t flip_at = -1, tick = -1;
  while (const Event* ev = reader.Next()) {
    if (ev->channel != channels::kJointCmd || n++ != 60) continue;
    joint_cmd_t cmd;
    ASSERT_EQ(cmd.decode(ev->data, 0, ev->size), ev->size);
    tick = cmd.tick;
    const int64_t data_at = ev->offset + 28 + static_cast<int64_t>(ev->channel.size());
    const int after_position = 1 /*torque_enable*/ + 3 * 8 + 32 /*auth envelope*/;
    flip_at = data_at + ev->size - after_position - 8 * (17 - 4) - 1;
  }
  ASSERT_GE(flip_at, 0);
  bytes[flip_at] ^= 0x01;
  testing::WriteBytes(dir.File("flipped.lcmlog"), bytes);
  RobotDescription robot = robot_;
  const RecordedSettings settings =
      RecordedConfig(LoadLog(dir.File("flipped.lcmlog")).input, &robot, 0);
  const ReplayResult r = ReplayLog(LoadLog(dir.File("flipped.lcmlog")), robot, settings.config, {});
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.diverged, 1);
  ASSERT_TRUE(r.first.has_value());
  EXPECT_EQ(r.first->tick, tick);
  EXPECT_EQ(r.first->joint, 4);
  EXPECT_NE(r.first->what.find("position_leg2_knee"), std::string::npos) << r.first->what;
}

INSTANTIATE_TEST_SUITE_P(TestsData, GoldenLogTest,
                         ::testing::Values("walk_straight", "turn", "body_manipulation",
                                           "direction_change", "deadman", "wall_clock",
                                           "paper_flags", "levelling", "adaptive"),
                         [](const auto& info) { return info.param; });

TEST(GoldenLogNegativeTest, TheSettingsComeFromTheLog) {
  // paper_flags was recorded with hexapod-gait --ik-mode open --no-recentre
  // --touchdown-timeout 0: the log says so, and hexapod-gait's defaults do not replay it.
  const std::string path = kData + "paper_flags.lcmlog";
  RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  const RecordedSettings s = RecordedConfig(LoadLog(path).input, &robot, 0);
  ASSERT_TRUE(s.from_log);
  EXPECT_EQ(s.config.core.ik_mode, gait::IkMode::kOpenLoop);
  EXPECT_FALSE(s.config.core.recentre);
  EXPECT_EQ(s.config.core.touchdown_timeout_ticks, 0);
  EXPECT_TRUE(s.message->lockstep);
  EXPECT_EQ(s.message->description_hash, FileHash(HEXAPOD_DEFAULT_CONFIG));
  const ReplayResult r = ReplayLog(LoadLog(path), robot, DefaultReplayConfig(robot), {});
  EXPECT_FALSE(r.ok());
  EXPECT_GT(r.diverged, 0);
}

TEST(GoldenLogNegativeTest, LevellingNeedsTheLoggedImu) {
  // levelling was recorded with hexapod-gait --level level: without its IMU samples the
  // replayed controller never corrects the body, and the commands diverge.
  LoadedLog log = LoadLog(kData + "levelling.lcmlog");
  RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  const RecordedSettings s = RecordedConfig(log.input, &robot, 0);
  ASSERT_EQ(s.config.levelling.mode, gait::LevelMode::kLevel);
  ASSERT_GT(log.input.imus.size(), 100u);
  log.input.imus.clear();
  const ReplayResult r = ReplayLog(log, robot, s.config, {});
  EXPECT_FALSE(r.ok());
  EXPECT_GT(r.diverged, 0);
}

TEST(GoldenLogNegativeTest, AdaptiveFootingIsInTheLogAndMatters) {
  // adaptive was recorded with hexapod-gait --footing adaptive up a 2 cm step: the log says
  // so, feet stopped early on the step, and the paper's blind footing does not replay it.
  LoadedLog log = LoadLog(kData + "adaptive.lcmlog");
  RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  const RecordedSettings s = RecordedConfig(log.input, &robot, 0);
  ASSERT_EQ(s.config.core.footing, gait::Footing::kAdaptive);
  gait::ControllerConfig blind = s.config;
  blind.core.footing = gait::Footing::kBlind;
  const ReplayResult r = ReplayLog(log, robot, blind, {});
  EXPECT_FALSE(r.ok());
  EXPECT_GT(r.diverged, 0);
}

TEST(GoldenLogNegativeTest, ChangedGaitParameterIsADivergence) {
  RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  for (const char* name : {"walk_straight", "turn", "direction_change", "deadman", "wall_clock"}) {
    RobotDescription changed = robot;
    changed.gait.foot_height_m += 0.002;  // 2 mm higher swing apex
    const ReplayResult r =
        ReplayLog(LoadLog(kData + name + ".lcmlog"), changed, DefaultReplayConfig(changed), {});
    EXPECT_FALSE(r.ok()) << name;
    ASSERT_TRUE(r.first.has_value()) << name;
    EXPECT_GE(r.first->joint, 0) << name << ": " << r.first->what;
  }
  RobotDescription slower = robot;
  slower.gait.k_max = 12;
  EXPECT_FALSE(
      ReplayLog(LoadLog(kData + "walk_straight.lcmlog"), slower, DefaultReplayConfig(slower), {})
          .ok());
}

TEST(GoldenLogNegativeTest, TheRecordedRunsDoWhatTheirNamesSay) {
  // Guards the golden logs themselves: walking logs have swings (commands change), the
  // deadman log ends with all feet down and the commands frozen.
  const std::string path = kData + "deadman.lcmlog";
  LogReader reader(path);
  std::vector<joint_cmd_t> cmds;
  while (const Event* ev = reader.Next()) {
    joint_cmd_t c;
    if (ev->channel == channels::kJointCmd && c.decode(ev->data, 0, ev->size) == ev->size) {
      cmds.push_back(c);
    }
  }
  ASSERT_GT(cmds.size(), 100u);
  double early_motion = 0, late_motion = 0;
  for (size_t i = 1; i < cmds.size(); ++i) {
    double d = 0;
    for (int j = 0; j < 18; ++j) d += std::abs(cmds[i].position[j] - cmds[i - 1].position[j]);
    if (i > 15 && i < 60) early_motion += d;
    if (i + 20 >= cmds.size()) late_motion += d;
  }
  EXPECT_GT(early_motion, 0.1) << "walking before the teleop stops";
  // Frozen after the deadman, up to the closed-loop IK's rounding residue (~1e-14 rad).
  EXPECT_LT(late_motion, 1e-9) << "frozen after the deadman";
}

}  // namespace
}  // namespace hexapod::logger
