// CycleSchedule: a command starts a cycle at once; timed cycles fill in between and keep out
// of the way of the next command; without commands they run every period.

#include "servo_driver/cycle_schedule.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace hexapod::servo {
namespace {

// Runs the schedule from 0 to `until_us`, with commands at `commands` and every cycle
// costing `cost_us`; returns the cycles' start times.
std::vector<int64_t> CycleStarts(CycleSchedule* s, const std::vector<int64_t>& commands,
                                 int64_t cost_us, int64_t until_us) {
  std::vector<int64_t> starts;
  size_t next_command = 0;
  int64_t now = 0;
  while (now < until_us) {
    // Wait until the cycle is due or a command comes, whichever is first.
    const int64_t due = s->NextDue();
    if (next_command < commands.size() && commands[next_command] <= std::max(due, now)) {
      now = std::max(now, commands[next_command++]);
      s->OnCommand(now);
      continue;
    }
    now = std::max(now, due);
    if (now >= until_us) break;
    starts.push_back(now);
    s->OnCycle(now, now + cost_us);
    now += cost_us;
  }
  return starts;
}

TEST(CycleSchedule, ACommandStartsACycleAtOnce) {
  CycleSchedule s(10000);
  s.OnCycle(0, 100);
  EXPECT_EQ(s.NextDue(), 10000);
  s.OnCommand(3700);
  EXPECT_EQ(s.NextDue(), 3700);
  s.OnCycle(3700, 3800);
  EXPECT_EQ(s.NextDue(), 13700);  // the timer restarts from the command's cycle
}

TEST(CycleSchedule, CommandsAt50HzGetACycleEachAndOneTimedCycleBetween) {
  // 100 Hz cycles, commands every 20 ms starting at a phase of 9.3 ms, 6 ms a cycle (the
  // wire time of 18 servos at 1 Mbps).
  std::vector<int64_t> commands;
  for (int i = 0; i < 50; ++i) commands.push_back(9300 + 20000 * i);
  CycleSchedule s(10000);
  const std::vector<int64_t> starts = CycleStarts(&s, commands, 6000, commands.back() + 1);
  // Every command is on the bus the moment it arrives: a cycle starts at its arrival.
  for (size_t i = 2; i < commands.size(); ++i) {
    EXPECT_TRUE(std::count(starts.begin(), starts.end(), commands[i]) == 1) << "command " << i;
  }
  // And the cycle between two commands starts half-way, 10 ms after the first.
  for (size_t i = 2; i + 1 < commands.size(); ++i) {
    EXPECT_TRUE(std::count(starts.begin(), starts.end(), commands[i] + 10000) == 1) << i;
  }
  EXPECT_LE(starts.size(), 2 * commands.size() + 2);
}

TEST(CycleSchedule, ATimedCycleThatWouldHoldUpTheNextCommandWaitsForIt) {
  // 100 Hz cycles and 100 Hz commands: each timed cycle would fall on the next command.
  CycleSchedule s(10000);
  int64_t t = 0;
  for (int i = 0; i < 10; ++i, t += 10000) {
    s.OnCommand(t);
    s.OnCycle(t, t + 3000);
  }
  // The last command came at 90 ms; the next is expected at 100 ms, when the timer is due.
  EXPECT_EQ(s.NextDue(), 105000) << "waits for the command, up to half a period past it";
  s.OnCommand(100200);
  EXPECT_EQ(s.NextDue(), 100200);
}

TEST(CycleSchedule, WithoutCommandsCyclesComeEveryPeriod) {
  CycleSchedule s(10000);
  const std::vector<int64_t> starts = CycleStarts(&s, {}, 500, 100000);
  ASSERT_EQ(starts.size(), 10u);
  for (size_t i = 0; i < starts.size(); ++i) EXPECT_EQ(starts[i], static_cast<int64_t>(i) * 10000);
}

TEST(CycleSchedule, WhenTheControllerStopsTheTimedCyclesGoOn) {
  CycleSchedule s(10000);
  std::vector<int64_t> commands;
  for (int i = 0; i < 10; ++i) commands.push_back(20000 * i);
  const std::vector<int64_t> starts = CycleStarts(&s, commands, 500, 400000);
  // After the last command (180 ms) the one expected at 200 ms is waited for until 205 ms,
  // then the timer goes on every period.
  std::vector<int64_t> after;
  for (int64_t t : starts) {
    if (t > 180000) after.push_back(t);
  }
  ASSERT_GE(after.size(), 3u);
  EXPECT_EQ(after[0], 190000);
  EXPECT_EQ(after[1], 205000);
  for (size_t i = 2; i < after.size(); ++i) EXPECT_EQ(after[i] - after[i - 1], 10000);
}

TEST(CycleSchedule, BackToBackWithoutAPeriod) {
  CycleSchedule s(0);
  s.OnCycle(5000, 5080);
  EXPECT_EQ(s.NextDue(), 5000);  // due already
}

TEST(CycleSchedule, OneLateCommandHardlyMovesTheExpectedPeriod) {
  CycleSchedule s(10000);
  for (int i = 0; i < 20; ++i) s.OnCommand(20000 * i);
  EXPECT_EQ(s.command_interval_us(), 20000);
  s.OnCommand(20000 * 19 + 28000);
  EXPECT_NEAR(s.command_interval_us(), 21000, 1);
  s.OnCommand(20000 * 19 + 28000 + 5000000);  // a pause is not a period
  EXPECT_NEAR(s.command_interval_us(), 21000, 1);
}

}  // namespace
}  // namespace hexapod::servo
