#include "servo_driver/cycle_schedule.h"

#include <algorithm>

namespace hexapod::servo {
namespace {
// Slack for the commands' arrival jitter (LCM on one host: a few hundred microseconds).
constexpr int64_t kMarginUs = 1000;
// Intervals longer than this are a pause of the controller, not its period.
constexpr int64_t kLongestIntervalUs = 1000000;
// A peak that decays over about eight cycles of its kind.
int64_t DecayingPeak(int64_t peak, int64_t cost) {
  return std::max(cost, peak - (peak - cost) / 8);
}
}  // namespace

CycleSchedule::CycleSchedule(int64_t period_us) : period_us_(std::max<int64_t>(period_us, 0)) {}

void CycleSchedule::OnCommand(int64_t now_us) {
  const int64_t interval = last_command_us_ < 0 ? -1 : now_us - last_command_us_;
  if (interval >= 0 && interval < kLongestIntervalUs) {
    // The median: a late command, a burst after a delay on the bus or a pause shorter than
    // the cut-off moves it by one place at most, and it forgets them after eight commands.
    intervals_us_[intervals_ % intervals_us_.size()] = interval;
    ++intervals_;
    const size_t n = std::min<size_t>(intervals_, intervals_us_.size());
    std::array<int64_t, 8> sorted = intervals_us_;
    std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.begin() + n);
    command_interval_us_ = sorted[n / 2];
  }
  last_command_us_ = now_us;
  command_waiting_ = true;
}

void CycleSchedule::OnCycle(int64_t start_us, int64_t end_us, bool slow) {
  last_start_us_ = start_us;
  last_end_us_ = std::max(end_us, start_us);
  int64_t& peak = slow ? slow_cost_us_ : plain_cost_us_;
  peak = DecayingPeak(peak, last_end_us_ - start_us);
  command_waiting_ = false;
}

int64_t CycleSchedule::NextDue(bool next_is_slow) const {
  if (command_waiting_) return last_command_us_;
  if (last_start_us_ < 0) return 0;
  // A cycle cannot start before the last one ended (a period shorter than a cycle).
  const int64_t timed = std::max(last_start_us_ + period_us_, last_end_us_);
  if (command_interval_us_ > 0) {
    const int64_t expected = last_command_us_ + command_interval_us_;
    // The slow reads add to a plain cycle (also before the first slow cycle is measured).
    const int64_t cost = next_is_slow ? std::max(slow_cost_us_, plain_cost_us_) : plain_cost_us_;
    const bool expected_after_last_cycle = expected > last_start_us_;
    const bool would_overlap = timed < expected + kMarginUs && timed + cost + kMarginUs > expected;
    if (expected_after_last_cycle && would_overlap) {
      return expected + std::max(period_us_ / 2, 2 * kMarginUs);
    }
  }
  return timed;
}

}  // namespace hexapod::servo
