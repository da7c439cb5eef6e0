#pragma once

// When the servo driver runs its next bus cycle (a Sync Write of new goals, a Sync Read of
// the feedback, every few cycles the slow reads too). A command that arrives starts a cycle
// at once, so that every command reaches the servos a short, steady time after it arrives.
// With a free-running timer that time was anywhere within the period, and it jumped by a
// period whenever the controller's schedule and the driver's drifted across each other: the
// servos then held one command 1.5 periods and the next 0.5. Between commands a cycle comes
// every period, for the feedback. A timed cycle that would still be on the bus when the next
// command is expected waits for that command instead, up to half a period past it (at least
// 2 ms). Pure: the shell passes the monotonic times (microseconds).

#include <array>
#include <cstdint>

namespace hexapod::servo {

class CycleSchedule {
 public:
  /// `period_us` between timed cycles; 0 = back to back.
  explicit CycleSchedule(int64_t period_us);

  /// A command was accepted at `now_us`: a cycle is due at once.
  void OnCommand(int64_t now_us);
  /// A cycle ran from `start_us` to `end_us`; `slow`: it did the slow reads too.
  void OnCycle(int64_t start_us, int64_t end_us, bool slow);
  /// When the next cycle is due (at or before now: run it); `next_is_slow`: that cycle will
  /// do the slow reads (ServoDriver::NextCycleIsSlow), which take longer on the bus.
  int64_t NextDue(bool next_is_slow) const;

  /// The commands' period as measured: the median of the last intervals between commands
  /// (pauses of a second or more left out), 0 before two commands.
  int64_t command_interval_us() const { return command_interval_us_; }

 private:
  int64_t period_us_;
  int64_t last_start_us_ = -1, last_end_us_ = -1;
  // Recent peak cost of a cycle, decaying: plain cycles and those with the slow reads apart.
  int64_t plain_cost_us_ = 0, slow_cost_us_ = 0;
  bool command_waiting_ = false;
  int64_t last_command_us_ = -1;
  std::array<int64_t, 8> intervals_us_{};  // a ring of the last intervals
  int64_t intervals_ = 0;                  // how many were seen (the ring holds up to 8)
  int64_t command_interval_us_ = 0;
};

}  // namespace hexapod::servo
