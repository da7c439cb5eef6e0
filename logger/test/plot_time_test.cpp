// Tests the time axis of `hexapod-log plot` (plot_time.h): lockstep logs at their control
// length, and wall-clock sources placed on the controller's sim-time clock.

#include "logger/plot_time.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "bus/channels.h"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/sim_truth_t.hpp"
#include "logger/log_files.h"
#include "logger/plot.h"
#include "logger/test/log_test_util.h"

namespace hexapod::logger {
namespace {

constexpr int64_t kLogStart = 1'797'591'343'000'000;  // the logger's wall clock, µs
constexpr int64_t kLogStepUs = 6000;                  // lockstep: a tick every 6 ms of log time
constexpr int64_t kTickUs = 20000;                    // 20 ms of control time per tick

// A lockstep run of `ticks`: the simulator's state and truth, the controller's command, all
// stamped with sim time; with `hardware`, a servo driver's state stamped with the wall clock
// 1 ms (log time) after each command.
std::vector<testing::RawEvent> LockstepLog(int ticks, bool hardware) {
  std::vector<testing::RawEvent> log;
  for (int64_t tick = 0; tick < ticks; ++tick) {
    const int64_t log_us = kLogStart + tick * kLogStepUs;
    joint_state_t sim{};
    sim.utime = tick * kTickUs;
    sim.source = joint_state_t::SOURCE_SIM;
    sim.tick = tick;
    log.push_back(testing::Encode(log_us, channels::kJointState, sim));
    sim_truth_t truth{};
    truth.utime = tick * kTickUs;
    log.push_back(testing::Encode(log_us + 100, channels::kSimTruth, truth));
    joint_cmd_t cmd{};
    cmd.utime = tick * kTickUs;
    cmd.tick = tick;
    log.push_back(testing::Encode(log_us + 500, channels::kJointCmd, cmd));
    if (hardware) {
      joint_state_t hw{};
      hw.utime = log_us + 1400;  // the driver's wall clock, 100 µs before the logger's
      hw.source = joint_state_t::SOURCE_HARDWARE;
      hw.tick = -1;
      log.push_back(testing::Encode(log_us + 1500, channels::kJointState, hw));
    }
  }
  return log;
}

PlotData Build(const std::vector<testing::RawEvent>& log, TimeBase base) {
  PlotDataBuilder builder(base);
  testing::Feed(builder, log);
  return builder.Finish();
}

TEST(PlotTimeTest, LockstepIsDrawnOverItsControlTime) {
  const PlotData d = Build(LockstepLog(146, false), TimeBase::kUtime);
  ASSERT_EQ(d.joint_cmd.size(), 146u);
  EXPECT_EQ(d.time_reference, channels::kJointCmd);
  EXPECT_DOUBLE_EQ(d.joint_cmd.front().t_s, 0.0);
  EXPECT_DOUBLE_EQ(d.joint_cmd.back().t_s, 145 * 0.02);  // 2.9 s, not 0.87 s of log time
  // Every channel of the simulator's tick is at the same time as its command.
  ASSERT_EQ(d.joint_state.size(), 1u);
  for (size_t i = 0; i < 146; ++i) {
    EXPECT_DOUBLE_EQ(d.joint_state[0].samples[i].t_s, d.joint_cmd[i].t_s);
    EXPECT_DOUBLE_EQ(d.body_pose[i].t_s, d.joint_cmd[i].t_s);
  }
  // --time log: the receive times, compressed.
  const PlotData by_log = Build(LockstepLog(146, false), TimeBase::kLog);
  EXPECT_NEAR(by_log.joint_cmd.back().t_s, 145 * 0.006 + 0.0005, 1e-9);
}

TEST(PlotTimeTest, WallClockSourceIsPlacedOnTheControllersSimClock) {
  const PlotData d = Build(LockstepLog(100, true), TimeBase::kUtime);
  ASSERT_EQ(d.joint_state.size(), 2u);
  EXPECT_EQ(d.joint_state[1].source, "hardware");
  const std::vector<Sample>& hw = d.joint_state[1].samples;
  ASSERT_EQ(hw.size(), 100u);
  // Logged 1 ms after the command of its tick, 5 ms before the next: 1/6 of a tick later.
  for (size_t i = 0; i + 1 < hw.size(); ++i) {
    EXPECT_NEAR(hw[i].t_s, d.joint_cmd[i].t_s + 0.02 / 6, 1e-6) << i;
  }
  EXPECT_LT(hw.back().t_s, 100 * 0.02);  // not 1.8e9 s of wall clock
}

TEST(PlotTimeTest, ReferenceClockMapsLogTimeBetweenAndBeyondItsSamples) {
  const ReferenceClock sim({1000, 2000, 4000}, {0, 20000, 40000});
  EXPECT_EQ(sim.MapLogTime(1500), 10000);
  EXPECT_EQ(sim.MapLogTime(3000), 30000);
  EXPECT_EQ(sim.MapLogTime(500), -500);          // slope 1 before the first sample
  EXPECT_EQ(sim.MapLogTime(5000), 41000);        // and after the last
  EXPECT_EQ(sim.Place(3000, 31000), 31000);      // sim time near its log time stays as it is
  EXPECT_EQ(sim.Place(3000, kLogStart), 30000);  // the wall clock is placed by log time
  const ReferenceClock wall({kLogStart}, {kLogStart - 300});
  EXPECT_EQ(wall.Place(kLogStart + 7000, 60000), kLogStart + 6700);  // sim time on the wall
  EXPECT_EQ(wall.Place(kLogStart + 7000, kLogStart + 6900), kLogStart + 6900);
}

TEST(PlotTimeTest, StrayReferenceMessagesDoNotBendTheClock) {
  // Damaged commands with huge and very negative utimes among 20 ticks of a lockstep
  // controller: the map follows the controller, and the strays go by their log time.
  std::vector<int64_t> log_us, utime_us;
  for (int64_t tick = 0; tick < 20; ++tick) {
    log_us.push_back(kLogStart + tick * kLogStepUs);
    utime_us.push_back(tick * kTickUs);
  }
  log_us.insert(log_us.begin() + 5, kLogStart + 5 * kLogStepUs - 10);
  utime_us.insert(utime_us.begin() + 5, int64_t{1} << 62);
  log_us.insert(log_us.begin() + 12, kLogStart + 11 * kLogStepUs + 10);
  utime_us.insert(utime_us.begin() + 12, -(int64_t{1} << 62));
  // A stray at each end of the run: a very early utime first, a huge one last.
  log_us.insert(log_us.begin(), kLogStart - 10);
  utime_us.insert(utime_us.begin(), -(int64_t{1} << 61));
  log_us.push_back(kLogStart + 20 * kLogStepUs);
  utime_us.push_back(int64_t{1} << 61);
  const ReferenceClock clock(log_us, utime_us);
  EXPECT_EQ(clock.MapLogTime(kLogStart + 10 * kLogStepUs + kLogStepUs / 2), 10 * kTickUs + 10000);
  EXPECT_EQ(clock.MapLogTime(kLogStart - 5), -5);
  EXPECT_EQ(clock.MapLogTime(kLogStart + 20 * kLogStepUs), 19 * kTickUs + kLogStepUs);
  EXPECT_EQ(clock.Place(kLogStart + 5 * kLogStepUs, int64_t{1} << 62), 5 * kTickUs);
}

TEST(PlotTimeTest, GoldenWalkStraightSpansItsTicks) {
  const std::string log = std::string(HEXAPOD_SOURCE_DIR) + "/tests/data/walk_straight.lcmlog";
  const PlotData d = ExtractPlotData(log, TimeBase::kUtime);
  ASSERT_EQ(d.joint_cmd.size(), 146u);
  EXPECT_NEAR(d.joint_cmd.back().t_s, 2.9, 1e-9);
  EXPECT_NEAR(d.foot_height.back().t_s, 2.9, 1e-9);
  EXPECT_NEAR(d.body_pose.back().t_s, 2.9, 1e-9);
  // The command line's default is this axis too (not the 0.85 s of log time).
  testing::TempDir dir;
  const std::string command = std::string(HEXAPOD_BIN_DIR) + "/hexapod-log plot " + log +
                              " --out " + dir.path() + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream cmd(dir.File("joint_cmd.dat"));
  std::string line, last;
  while (std::getline(cmd, line)) last = line;
  EXPECT_EQ(last.substr(0, last.find(' ')), "2.900000");
}

}  // namespace
}  // namespace hexapod::logger
