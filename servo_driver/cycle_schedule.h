#pragma once

// When the servo driver runs its next bus cycle (a Sync Write of new goals, a Sync Read of
// the feedback). A command that arrives starts a cycle at once, so that every command reaches
// the servos a short, steady time after it arrives. With a free-running timer that time was
// anywhere within the period, and it jumped by a period whenever the controller's schedule
// and the driver's drifted across each other: the servos then held one command 1.5 periods
// and the next 0.5. Between commands, a cycle comes every period, for the feedback. A timed
// cycle that would still be on the bus when the next command is expected waits for that
// command instead, up to half a period past it. Pure: the shell passes the monotonic times
// (microseconds).

#include <cstdint>

namespace hexapod::servo {

class CycleSchedule {
 public:
  /// `period_us` between timed cycles; 0 = back to back.
  explicit CycleSchedule(int64_t period_us);

  /// A command was accepted at `now_us`: a cycle is due at once.
  void OnCommand(int64_t now_us);
  /// A cycle ran from `start_us` to `end_us`.
  void OnCycle(int64_t start_us, int64_t end_us);
  /// When the next cycle is due (at or before now: run it).
  int64_t NextDue() const;

  /// The commands' period as measured (smoothed), 0 before two commands.
  int64_t command_interval_us() const { return command_interval_us_; }

 private:
  int64_t period_us_;
  int64_t last_start_us_ = -1;
  int64_t cycle_cost_us_ = 0;  // recent peak cost of a cycle, decaying
  bool command_waiting_ = false;
  int64_t last_command_us_ = -1;
  int64_t command_interval_us_ = 0;
};

}  // namespace hexapod::servo
