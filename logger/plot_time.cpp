#include "logger/plot_time.h"

#include <algorithm>
#include <cmath>

namespace hexapod::logger {
namespace {
constexpr double kMaxClockRate = 1000;  // a lockstep run faster than 1000x real time: a stray
}  // namespace

ReferenceClock::ReferenceClock(const std::vector<int64_t>& log_us,
                               const std::vector<int64_t>& utime_us) {
  const size_t n = std::min(log_us.size(), utime_us.size());
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return log_us[a] < log_us[b]; });
  // Longest subsequence with non-decreasing utime (patience sorting): tails[k] is the index
  // of the smallest last utime of a run of length k + 1, parent[] links each run back.
  std::vector<size_t> tails, parent(n);
  for (size_t i : order) {
    const auto at = std::upper_bound(tails.begin(), tails.end(), utime_us[i],
                                     [&](int64_t u, size_t t) { return u < utime_us[t]; });
    parent[i] = at == tails.begin() ? n : *(at - 1);
    if (at == tails.end()) {
      tails.push_back(i);
    } else {
      *at = i;
    }
  }
  for (size_t i = tails.empty() ? n : tails.back(); i != n; i = parent[i]) {
    pairs_.push_back({static_cast<double>(log_us[i]), static_cast<double>(utime_us[i])});
  }
  std::reverse(pairs_.begin(), pairs_.end());
  // A stray utime can still end the run (huge) or start it (very negative): drop end pairs
  // whose step no clock makes (faster than kMaxClockRate times log time, plus 1 s).
  const auto absurd = [](const Pair& a, const Pair& b) {
    return b.utime_us - a.utime_us > kMaxClockRate * (b.log_us - a.log_us) + 1e6;
  };
  while (pairs_.size() >= 2 && absurd(pairs_[pairs_.size() - 2], pairs_.back())) pairs_.pop_back();
  while (pairs_.size() >= 2 && absurd(pairs_[0], pairs_[1])) pairs_.erase(pairs_.begin());
}

double ReferenceClock::Place(int64_t log_us, int64_t utime_us) const {
  const double utime = static_cast<double>(utime_us);
  if (pairs_.empty()) return utime;
  const double mapped = MapLogTime(log_us);
  return std::abs(utime - mapped) <= kMaxClockDisagreementUs ? utime : mapped;
}

double ReferenceClock::MapLogTime(int64_t log_us) const {
  const double log = static_cast<double>(log_us);
  if (pairs_.empty()) return log;
  const Pair& first = pairs_.front();
  const Pair& last = pairs_.back();
  if (log <= first.log_us) return first.utime_us - (first.log_us - log);
  if (log >= last.log_us) return last.utime_us + (log - last.log_us);
  const auto after = std::upper_bound(pairs_.begin(), pairs_.end(), log,
                                      [](double t, const Pair& p) { return t < p.log_us; });
  const Pair& a = *(after - 1);
  const Pair& b = *after;
  if (b.log_us == a.log_us) return a.utime_us;
  return a.utime_us + (log - a.log_us) / (b.log_us - a.log_us) * (b.utime_us - a.utime_us);
}

}  // namespace hexapod::logger
