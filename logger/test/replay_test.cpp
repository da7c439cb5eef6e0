// Tests logger/replay.cpp on logs written here the way hexapod-gait's shell would write
// them (the controller core in-process, every input and output logged), in lockstep and in
// wall-clock style. These are tests of the replay logic; the golden logs recorded from the
// real processes are replayed by tests/data (see logger/README.md).

#include <gtest/gtest.h>

#include "bus/channels.h"
#include "logger/log_files.h"
#include "logger/log_reader.h"
#include "logger/test/controller_run.h"
#include "logger/test/log_test_util.h"

namespace hexapod::logger {
namespace {

using testing::RawEvent;
using testing::RecordRun;

RobotDescription Robot() { return LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG); }

class ReplayTest : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    robot_ = Robot();
    config_ = DefaultReplayConfig(robot_);
    log_ = RecordRun(robot_, GetParam());
    testing::WriteLog(path_ = dir_.File("run.lcmlog"), log_);
  }
  ReplayResult Run(const std::string& path, ReplayOptions options = {},
                   const std::string& write_path = "") {
    return ReplayLog(LoadLog(path), robot_, config_, options, write_path);
  }
  // Index of the n-th joint command event.
  size_t CommandEvent(int n) const {
    for (size_t i = 0; i < log_.size(); ++i) {
      if (log_[i].channel == channels::kJointCmd && n-- == 0) return i;
    }
    return log_.size();
  }
  RobotDescription robot_;
  gait::ControllerConfig config_;
  testing::TempDir dir_;
  std::vector<RawEvent> log_;
  std::string path_;
};

TEST_P(ReplayTest, ReplaysEveryCommandBitForBit) {
  const ReplayResult r = Run(path_);
  EXPECT_TRUE(r.ok()) << FormatReplay(r);
  EXPECT_EQ(r.commands, 260);
  EXPECT_EQ(r.identical, 260);
  EXPECT_GT(r.teleop_fed, 100);
  EXPECT_EQ(r.startup_ticks, 0) << "a joint state precedes the first command";
}

TEST_P(ReplayTest, ACommandOfAnotherProgramBeforeTheControllersFirstIsLeftOut) {
  // hexapod-pose-cmd or a played-back log on the bus: joint commands of another controller id,
  // and no status. The controller replayed is the one whose status the log has.
  const size_t first = CommandEvent(0);
  joint_cmd_t intruder{};
  intruder.controller_id = 999;
  intruder.tick = 0;
  log_.insert(log_.begin() + static_cast<std::ptrdiff_t>(first),
              testing::Encode(log_[first].utime - 1, channels::kJointCmd, intruder));
  testing::WriteLog(path_, log_);
  const ReplayResult r = Run(path_);
  EXPECT_TRUE(r.ok()) << FormatReplay(r);
  EXPECT_EQ(r.identical, 260);
  EXPECT_EQ(r.other_controller_cmds, 1);
}

TEST_P(ReplayTest, WalkingReallyHappensInTheLog) {
  // Guards the test itself: a run that never walks would replay trivially.
  int lifted_ticks = 0;
  for (const RawEvent& e : log_) {
    if (e.channel != channels::kGaitStatus) continue;
    gait_status_t s;
    ASSERT_GT(s.decode(e.data.data(), 0, static_cast<int>(e.data.size())), 0);
    int lifted = 0;
    for (int leg = 0; leg < 6; ++leg) lifted += s.lifted[leg];
    if (lifted == 2) ++lifted_ticks;
  }
  EXPECT_GT(lifted_ticks, 100);
}

TEST_P(ReplayTest, OneFlippedByteInALoggedCommandIsReported) {
  const size_t i = CommandEvent(120);
  joint_cmd_t cmd;
  ASSERT_GT(cmd.decode(log_[i].data.data(), 0, static_cast<int>(log_[i].data.size())), 0);
  // The last byte of position[7] (a knee): flips the least significant mantissa bits.
  const size_t after_position = 1 /*torque*/ + 3 * 8 + 32 /*auth envelope*/;
  const size_t position_7_end = log_[i].data.size() - after_position - 8 * (17 - 7) - 1;
  log_[i].data[position_7_end] ^= 0x01;
  testing::WriteLog(path_, log_);
  const ReplayResult r = Run(path_);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.diverged, 1);
  ASSERT_TRUE(r.first.has_value());
  EXPECT_EQ(r.first->tick, cmd.tick);
  EXPECT_EQ(r.first->joint, 7);
  EXPECT_EQ(r.first->field, "position_leg3_knee");
  EXPECT_NE(r.first->what.find("position_leg3_knee"), std::string::npos) << r.first->what;
  EXPECT_NE(FormatReplay(r).find("first divergence: tick " + std::to_string(cmd.tick)),
            std::string::npos);
  // ... and within a tolerance of 1e-9 rad it is accepted (one ulp of ~1 rad is 2e-16).
  ReplayOptions loose;
  loose.tolerance_rad = 1e-9;
  EXPECT_TRUE(Run(path_, loose).ok()) << FormatReplay(Run(path_, loose));
}

TEST_P(ReplayTest, ChangedGaitParameterIsADivergence) {
  config_.core.gait.foot_height_m *= 1.1;
  const ReplayResult r = Run(path_);
  EXPECT_FALSE(r.ok());
  ASSERT_TRUE(r.first.has_value());
  EXPECT_GE(r.first->joint, 0) << r.first->what;
  EXPECT_GE(r.first->tick, 10) << "diverges once walking starts (tick 10), not before";
}

TEST_P(ReplayTest, ATeleopMessageMissingFromTheLogIsReported) {
  // Drop the pad's message that the command of tick 100 names.
  const size_t i = CommandEvent(100);
  joint_cmd_t cmd;
  cmd.decode(log_[i].data.data(), 0, static_cast<int>(log_[i].data.size()));
  for (size_t k = 0; k < log_.size(); ++k) {
    teleop_cmd_t t;
    if (log_[k].channel == channels::kTeleop &&
        t.decode(log_[k].data.data(), 0, static_cast<int>(log_[k].data.size())) > 0 &&
        t.sender == "pad" && t.seq == cmd.teleop_seq) {
      log_.erase(log_.begin() + static_cast<std::ptrdiff_t>(k));
      break;
    }
  }
  testing::WriteLog(path_, log_);
  const ReplayResult r = Run(path_);
  EXPECT_FALSE(r.ok());
  ASSERT_FALSE(r.problems.empty());
  EXPECT_NE(r.problems[0].find("teleop seq " + std::to_string(cmd.teleop_seq) +
                               " from 'pad' named by the command is not in the log"),
            std::string::npos)
      << r.problems[0];
}

TEST_P(ReplayTest, WriteProducesALogThatReplaysAndRepairsADamagedOne) {
  const size_t i = CommandEvent(50);
  // A byte of position[15]: replay copies the auth envelope after the positions as logged.
  log_[i].data[log_[i].data.size() - (1 + 3 * 8 + 32) - 20] ^= 0x40;
  testing::WriteLog(path_, log_);
  const std::string fixed = dir_.File("fixed.lcmlog");
  EXPECT_FALSE(Run(path_, {}, fixed).ok());
  const ReplayResult again = Run(fixed);
  EXPECT_TRUE(again.ok()) << FormatReplay(again);
  // Its joint commands are the original, undamaged run's, byte for byte. (Gait status is
  // recomputed too, but an ignored message's reject count may land one tick later: replay
  // feeds teleop up to the message each command names.)
  const std::vector<RawEvent> original = RecordRun(robot_, GetParam());
  LogReader written(fixed);
  size_t k = 0;
  int commands = 0;
  while (const Event* ev = written.Next()) {
    ASSERT_LT(k, original.size());
    EXPECT_EQ(ev->channel, original[k].channel);
    EXPECT_EQ(ev->log_utime, original[k].utime);
    if (ev->channel == channels::kJointCmd) {
      EXPECT_EQ(std::vector<uint8_t>(ev->data, ev->data + ev->size), original[k].data) << k;
      ++commands;
    }
    ++k;
  }
  EXPECT_EQ(k, original.size());
  EXPECT_EQ(commands, 260);
}

TEST_P(ReplayTest, DamagedLogFileIsReportedNotCrashed) {
  auto bytes = testing::ReadBytes(path_);
  bytes.resize(bytes.size() * 2 / 3);
  testing::WriteBytes(path_, bytes);
  const ReplayResult r = Run(path_);
  EXPECT_FALSE(r.read_issues.empty());
  EXPECT_EQ(r.diverged, 0) << FormatReplay(r) << "the readable part still replays";
}

INSTANTIATE_TEST_SUITE_P(LockstepAndWallClock, ReplayTest, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "Lockstep" : "WallClock"; });

TEST(ReplayStartupTest, StartFromRestAfterTheStartupWindowIsReproduced) {
  // No joint state at all: the controller starts from the rest pose after its window and
  // publishes nothing before; auto stand so the run moves.
  const RobotDescription robot = Robot();
  gait::ControllerConfig config = DefaultReplayConfig(robot);
  config.auto_stand = true;
  gait::ControllerLcm c(robot, config);
  std::vector<RawEvent> log;
  for (int64_t tick = 1000; tick < 1200; ++tick) {
    const joint_cmd_t cmd = c.Tick(tick, tick * 20000, -1);
    if (c.started()) log.push_back(testing::Encode(tick * 20000, channels::kJointCmd, cmd));
  }
  ASSERT_EQ(log.size(), 200u - config.startup_window_ticks);
  testing::TempDir dir;
  testing::WriteLog(dir.File("rest.lcmlog"), log);
  const ReplayResult r = ReplayLog(LoadLog(dir.File("rest.lcmlog")), robot, config, {});
  EXPECT_TRUE(r.ok()) << FormatReplay(r);
  EXPECT_EQ(r.startup_ticks, config.startup_window_ticks);
  config.auto_stand = false;
  EXPECT_FALSE(ReplayLog(LoadLog(dir.File("rest.lcmlog")), robot, config, {}).ok())
      << "config matters";
}

}  // namespace
}  // namespace hexapod::logger

namespace hexapod::logger {
namespace {

TEST(ReplayStartupTest, WallClockTeleopLoggedBeforeTheControllerRanIsNotFed) {
  // The teleop sends neutral commands for a second before hexapod-gait starts, then walking
  // ones. The controller never saw a neutral command, so it must not walk; feeding the
  // early messages would arm it and the replay would walk.
  const RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  const gait::ControllerConfig config = DefaultReplayConfig(robot);
  gait::ControllerLcm c(robot, config);
  std::vector<RawEvent> log;
  const int64_t t0 = 1'700'000'000'000'000;
  int64_t seq = 0;
  for (int i = 0; i < 25; ++i) {  // 1 s of neutral commands nobody receives
    log.push_back(testing::Encode(t0 + i * 40000, channels::kTeleop,
                                  testing::Teleop("pad", seq++, t0 + i * 40000, 0, 0, 0)));
  }
  const int64_t start = t0 + 1'000'000;
  const joint_state_t home = testing::HomeState(robot, 0, -1, start);
  log.push_back(testing::Encode(start, channels::kJointState, home));
  c.OnJointState(home);
  int walking_ticks = 0;
  for (int64_t tick = 0; tick < 60; ++tick) {
    const int64_t now = start + 20000 + tick * 20000;
    if (tick % 2 == 0) {
      const teleop_cmd_t m = testing::Teleop("pad", seq++, now - 500, 0.04, 0, 0);
      log.push_back(testing::Encode(now - 400, channels::kTeleop, m));
      c.OnTeleop(m);
    }
    const joint_cmd_t cmd = c.Tick(tick, now, -1);
    log.push_back(testing::Encode(now + 100, channels::kJointCmd, cmd));
    const gait_status_t status = c.Status();
    walking_ticks += status.walking;
    log.push_back(testing::Encode(now + 150, channels::kGaitStatus, status));
  }
  ASSERT_EQ(walking_ticks, 0) << "the recorded controller was never armed";
  testing::TempDir dir;
  testing::WriteLog(dir.File("late.lcmlog"), log);
  const ReplayResult r = ReplayLog(LoadLog(dir.File("late.lcmlog")), robot, config, {});
  EXPECT_TRUE(r.ok()) << FormatReplay(r);
  EXPECT_EQ(r.teleop_skipped, 25);
}

TEST(ReplayWallClockTest, AStateLoggedBeforeACommandButReceivedAfterItsTickWaitsForTheNext) {
  // On the wall clock a servo state can reach the logger before the controller's command of
  // a tick and the controller only after that tick (it was busy ticking). The states drive
  // touch-down confirmation, so replay must feed what the command says the controller had
  // received (hw_state_seq), not what the log holds before it. Here every state is logged
  // before the command it came after; the servo lags the commands by three ticks, so swings
  // wait for their feet and the exact state matters.
  const RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  const gait::ControllerConfig config = DefaultReplayConfig(robot);
  gait::ControllerLcm c(robot, config);
  std::vector<RawEvent> log;
  const int64_t t0 = 1'700'000'000'000'000;
  joint_state_t state = testing::HomeState(robot, 0, -1, t0);
  state.source = joint_state_t::SOURCE_HARDWARE;
  log.push_back(testing::Encode(t0, channels::kJointState, state));
  c.OnJointState(state);
  std::vector<joint_cmd_t> sent;
  int64_t seq = 0, waits = 0;
  for (int64_t tick = 0; tick < 150; ++tick) {
    const int64_t now = t0 + 20000 + tick * 20000;
    const teleop_cmd_t m = testing::Teleop("pad", seq++, now - 500, tick < 3 ? 0 : 0.04, 0, 0);
    log.push_back(testing::Encode(now - 400, channels::kTeleop, m));
    c.OnTeleop(m);
    const joint_cmd_t cmd = c.Tick(tick, now, -1);
    sent.push_back(cmd);
    waits = c.Status().touchdown_wait_count;
    // The servo's state after this tick: the command of three ticks ago.
    const joint_cmd_t& lagged = sent[sent.size() > 3 ? sent.size() - 4 : 0];
    state.seq = tick + 1;
    state.utime = now + 50;
    for (int j = 0; j < kNumJoints; ++j) state.position[j] = lagged.position[j];
    log.push_back(testing::Encode(now + 50, channels::kJointState, state));  // logged first,
    log.push_back(testing::Encode(now + 100, channels::kJointCmd, cmd));     // then the command
    c.OnJointState(state);  // the controller gets it after its tick
  }
  ASSERT_GT(waits, 0) << "no touch-down waits: the test does not exercise the states";
  testing::TempDir dir;
  testing::WriteLog(dir.File("race.lcmlog"), log);
  const ReplayResult r = ReplayLog(LoadLog(dir.File("race.lcmlog")), robot, config, {});
  EXPECT_TRUE(r.ok()) << FormatReplay(r);
  EXPECT_EQ(r.identical, 150);
}

}  // namespace
}  // namespace hexapod::logger
