#include "servo_driver/cycle_schedule.h"

#include <algorithm>

namespace hexapod::servo {
namespace {
// Slack for the commands' arrival jitter (LCM on one host: a few hundred microseconds).
constexpr int64_t kMarginUs = 1000;
// Intervals longer than this are a pause of the controller, not its period.
constexpr int64_t kLongestIntervalUs = 1000000;
}  // namespace

CycleSchedule::CycleSchedule(int64_t period_us) : period_us_(std::max<int64_t>(period_us, 0)) {}

void CycleSchedule::OnCommand(int64_t now_us) {
  const int64_t interval = last_command_us_ < 0 ? -1 : now_us - last_command_us_;
  if (interval > 0 && interval < kLongestIntervalUs) {
    // Smoothed over about eight commands, so that one late arrival hardly moves it.
    command_interval_us_ = command_interval_us_ == 0
                               ? interval
                               : command_interval_us_ + (interval - command_interval_us_) / 8;
  }
  last_command_us_ = now_us;
  command_waiting_ = true;
}

void CycleSchedule::OnCycle(int64_t start_us, int64_t end_us) {
  last_start_us_ = start_us;
  const int64_t cost = std::max<int64_t>(end_us - start_us, 0);
  // A peak that decays over about sixteen cycles: the slow reads' longer cycles count.
  cycle_cost_us_ = std::max(cost, cycle_cost_us_ - (cycle_cost_us_ - cost) / 16);
  command_waiting_ = false;
}

int64_t CycleSchedule::NextDue() const {
  if (command_waiting_) return last_command_us_;
  if (last_start_us_ < 0) return 0;
  const int64_t timed = last_start_us_ + period_us_;
  if (command_interval_us_ > 0) {
    const int64_t expected = last_command_us_ + command_interval_us_;
    const bool expected_after_last_cycle = expected > last_start_us_;
    const bool would_overlap =
        timed < expected + kMarginUs && timed + cycle_cost_us_ + kMarginUs > expected;
    if (expected_after_last_cycle && would_overlap) return expected + period_us_ / 2;
  }
  return timed;
}

}  // namespace hexapod::servo
