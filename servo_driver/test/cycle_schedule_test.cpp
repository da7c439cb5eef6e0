// CycleSchedule: a command starts a cycle at once; timed cycles fill in between and keep out
// of the way of the next command; without commands they run every period.

#include "servo_driver/cycle_schedule.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace hexapod::servo {
namespace {

struct Bus {
  int64_t plain_us = 100;    // a cycle's cost
  int64_t slow_us = 100;     // a cycle with the slow reads
  int slow_every = 1000000;  // every n-th cycle is slow (the driver's --status-every)
};

// Runs the schedule from 0 to `until_us`, with commands at `commands`; returns the cycles'
// start times.
std::vector<int64_t> CycleStarts(CycleSchedule* s, const std::vector<int64_t>& commands,
                                 const Bus& bus, int64_t until_us) {
  std::vector<int64_t> starts;
  size_t next_command = 0;
  int64_t now = 0;
  auto slow = [&](size_t n) { return (n + 1) % bus.slow_every == 0; };  // cycle n, 0-based
  while (now < until_us) {
    // Wait until the cycle is due or a command comes, whichever is first.
    const int64_t due = s->NextDue(slow(starts.size()));
    if (next_command < commands.size() && commands[next_command] <= std::max(due, now)) {
      now = std::max(now, commands[next_command++]);
      s->OnCommand(now);
      continue;
    }
    now = std::max(now, due);
    if (now >= until_us) break;
    const bool is_slow = slow(starts.size());
    starts.push_back(now);
    const int64_t cost = is_slow ? bus.slow_us : bus.plain_us;
    s->OnCycle(now, now + cost, is_slow);
    now += cost;
  }
  return starts;
}

std::vector<int64_t> Every(int64_t first_us, int64_t interval_us, int n) {
  std::vector<int64_t> t;
  for (int i = 0; i < n; ++i) t.push_back(first_us + interval_us * i);
  return t;
}

bool Has(const std::vector<int64_t>& v, int64_t x) {
  return std::count(v.begin(), v.end(), x) == 1;
}

TEST(CycleSchedule, ACommandStartsACycleAtOnce) {
  CycleSchedule s(10000);
  s.OnCycle(0, 100, false);
  EXPECT_EQ(s.NextDue(false), 10000);
  s.OnCommand(3700);
  EXPECT_EQ(s.NextDue(false), 3700);
  s.OnCycle(3700, 3800, false);
  EXPECT_EQ(s.NextDue(false), 13700);  // the timer restarts from the command's cycle
}

TEST(CycleSchedule, CommandsAt50HzGetACycleEachAndOneTimedCycleBetween) {
  // 100 Hz cycles, commands every 20 ms at a phase of 9.3 ms; on a 1 Mbps bus a cycle of 18
  // servos costs 5.1 ms, with the slow reads every 10th cycle 12.9 ms (servo_driver/README).
  const std::vector<int64_t> commands = Every(9300, 20000, 50);
  CycleSchedule s(10000);
  const std::vector<int64_t> starts = CycleStarts(&s, commands, {5100, 12900, 10}, 1009300);
  // Every command is on the bus the moment it arrives: a cycle starts at its arrival.
  for (size_t i = 2; i < commands.size(); ++i) EXPECT_TRUE(Has(starts, commands[i])) << i;
  // And a cycle comes between two commands, for the feedback: half-way, 10 ms after the
  // first, except after a slow cycle (it ends at 12.9 ms) and where a slow cycle would still
  // be on the bus when the next command comes (it waits for the command).
  int half_way = 0, between = 0;
  for (size_t i = 2; i + 1 < commands.size(); ++i) {
    half_way += Has(starts, commands[i] + 10000);
    const auto n = std::count_if(starts.begin(), starts.end(),
                                 [&](int64_t t) { return t > commands[i] && t < commands[i + 1]; });
    EXPECT_LE(n, 1) << i;  // the period is 10 ms: no room for two
    between += n == 1;
  }
  EXPECT_GE(half_way, 36);
  EXPECT_GE(between, 44);  // of 47
}

TEST(CycleSchedule, ATimedCycleThatWouldStillBeOnTheBusWaitsForTheCommand) {
  // 50 Hz commands, 11 ms a cycle: a cycle 10 ms after a command would run into the next.
  const std::vector<int64_t> commands = Every(0, 20000, 20);
  CycleSchedule s(10000);
  const std::vector<int64_t> starts = CycleStarts(&s, commands, {11000, 11000, 10}, 400000);
  for (size_t i = 2; i < commands.size(); ++i) {
    EXPECT_TRUE(Has(starts, commands[i])) << "command " << i << " waited";
    EXPECT_FALSE(Has(starts, commands[i] + 10000)) << i;
  }
}

TEST(CycleSchedule, ATimedCycleOnTheNextCommandWaitsForIt) {
  // 100 Hz cycles and 100 Hz commands: each timed cycle would fall on the next command.
  CycleSchedule s(10000);
  for (int64_t t = 0; t < 100000; t += 10000) {
    s.OnCommand(t);
    s.OnCycle(t, t + 3000, false);
  }
  // The last command came at 90 ms; the next is expected at 100 ms, when the timer is due.
  EXPECT_EQ(s.NextDue(false), 105000) << "waits for the command, up to half a period past it";
  s.OnCommand(100200);
  EXPECT_EQ(s.NextDue(false), 100200);
}

TEST(CycleSchedule, WithoutCommandsCyclesComeEveryPeriod) {
  CycleSchedule s(10000);
  const std::vector<int64_t> starts = CycleStarts(&s, {}, {}, 100000);
  ASSERT_EQ(starts.size(), 10u);
  for (size_t i = 0; i < starts.size(); ++i) EXPECT_EQ(starts[i], static_cast<int64_t>(i) * 10000);
}

TEST(CycleSchedule, WhenTheControllerStopsTheTimedCyclesGoOn) {
  CycleSchedule s(10000);
  const std::vector<int64_t> starts = CycleStarts(&s, Every(0, 20000, 10), {}, 400000);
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

TEST(CycleSchedule, BackToBackAsFastAsTheBusAllowsButCommandsFirst) {
  // --rate 0: a cycle as soon as the last ended, 6 ms each; one that would still be on the
  // bus when the next 50 Hz command comes waits for it.
  const std::vector<int64_t> commands = Every(3000, 20000, 20);
  CycleSchedule s(0);
  const std::vector<int64_t> starts = CycleStarts(&s, commands, {6000, 6000, 10}, 400000);
  for (size_t i = 2; i < commands.size(); ++i) EXPECT_TRUE(Has(starts, commands[i])) << i;
  for (size_t i = 1; i < starts.size(); ++i) EXPECT_GE(starts[i] - starts[i - 1], 6000);
  EXPECT_GE(starts.size(), 50u);  // about three cycles a command
}

TEST(CycleSchedule, TheExpectedPeriodIgnoresALateCommandABurstAndAPause) {
  CycleSchedule s(10000);
  int64_t t = 0;
  for (int i = 0; i < 20; ++i, t += 20000) s.OnCommand(t);
  t -= 20000;
  EXPECT_EQ(s.command_interval_us(), 20000);
  s.OnCommand(t += 28000);  // late
  EXPECT_EQ(s.command_interval_us(), 20000);
  s.OnCommand(t += 50);  // a second one right behind it
  EXPECT_EQ(s.command_interval_us(), 20000);
  s.OnCommand(t += 900000);  // the controller paused, then goes on at 50 Hz
  EXPECT_EQ(s.command_interval_us(), 20000);
  s.OnCommand(t += 5000000);  // a pause of seconds is not an interval at all
  for (int i = 0; i < 3; ++i) s.OnCommand(t += 20000);
  EXPECT_EQ(s.command_interval_us(), 20000);
}

TEST(CycleSchedule, ALongFirstIntervalIsForgotten) {
  CycleSchedule s(10000);
  int64_t t = 0;
  s.OnCommand(t);
  s.OnCommand(t += 400000);
  EXPECT_EQ(s.command_interval_us(), 400000);
  for (int i = 0; i < 4; ++i) s.OnCommand(t += 20000);
  EXPECT_EQ(s.command_interval_us(), 20000);
}

TEST(CycleSchedule, ASlowCycleThatWouldRunIntoTheNextCommandWaitsForIt) {
  // A 1 Mbps bus: 5.1 ms a plain cycle, 12.9 ms with the slow reads. 10 ms after a command,
  // a plain cycle ends before the next command; one with the slow reads would not.
  CycleSchedule s(10000);
  int64_t t = 0;
  for (int i = 0; i < 10; ++i, t += 20000) {
    s.OnCommand(t);
    s.OnCycle(t, t + 5100, false);
  }
  t -= 20000;
  s.OnCycle(t + 10000, t + 22900, true);  // a slow one, measured
  s.OnCommand(t += 20000);
  s.OnCycle(t, t + 5100, false);
  EXPECT_EQ(s.NextDue(false), t + 10000);
  EXPECT_EQ(s.NextDue(true), t + 20000 + 5000);
}

}  // namespace
}  // namespace hexapod::servo
