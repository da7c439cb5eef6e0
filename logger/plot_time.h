#pragma once

// The time axis of `hexapod-log plot`: every plotted message on one clock. Pure.
//
// A message's utime is its source's clock: sim time (µs since the simulator started; the
// controller and teleop follow it in lockstep) or the wall clock (µs since 1970: a servo
// driver, a controller on its own timer). The plots put every message on the clock of one
// reference stream (the controller's commands when the log has them) through the
// reference's own (log time, utime) pairs: a message keeps its utime when that agrees with
// its log time mapped onto the reference clock (within kMaxClockDisagreementUs); otherwise
// it is on another clock (wall vs sim, a restarted simulator, a damaged message) and is
// placed at its mapped log time (the logger's receive time).

#include <cstdint>
#include <vector>

namespace hexapod::logger {

/// µs: a utime further than this from the mapped log time is on another clock.
inline constexpr double kMaxClockDisagreementUs = 10e6;

/// Maps log time onto a reference stream's utime clock.
class ReferenceClock {
 public:
  /// `log_us`, `utime_us`: the reference stream's samples, in log order (may be empty). Only
  /// the longest run of them whose utime never goes back is used: a stray message on the
  /// channel (another clock, a damaged one) does not bend the map.
  ReferenceClock(const std::vector<int64_t>& log_us, const std::vector<int64_t>& utime_us);

  bool empty() const { return pairs_.empty(); }

  /// A message's time on the reference clock, µs: its utime when that agrees with its mapped
  /// log time, else the mapped log time. Without reference samples: the utime.
  double Place(int64_t log_us, int64_t utime_us) const;

  /// Log time mapped onto the reference clock, µs: linear between the reference's samples,
  /// slope 1 beyond them.
  double MapLogTime(int64_t log_us) const;

 private:
  struct Pair {
    double log_us, utime_us;
  };
  std::vector<Pair> pairs_;  // log time and utime both non-decreasing
};

}  // namespace hexapod::logger
