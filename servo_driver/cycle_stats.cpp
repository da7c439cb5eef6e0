#include "servo_driver/cycle_stats.h"

#include <algorithm>
#include <cstdio>

namespace hexapod::servo {

void CycleStats::Add(int64_t start_us, int64_t end_us) {
  if (cost_us_.empty()) since_us_ = start_us;
  cost_us_.push_back(end_us - start_us);
  until_us_ = end_us;
}

std::string CycleStats::Line(const DriverStatus& s) const {
  std::vector<int64_t> cost = cost_us_;
  std::sort(cost.begin(), cost.end());
  auto pct = [&](double p) {
    return cost.empty()
               ? 0.0
               : static_cast<double>(
                     cost[std::min(cost.size() - 1, static_cast<size_t>(p * cost.size()))]);
  };
  double mean = 0;
  for (int64_t c : cost) mean += c;
  if (!cost.empty()) mean /= cost.size();
  const double running_s = (until_us_ - since_us_) * 1e-6;
  const double average_hz = running_s > 0 ? (cost.size() - 1) / running_s : 0.0;
  char line[512];
  std::snprintf(
      line, sizeof line,
      "hexapod-servo stats: %lld cycles, %.1f Hz average after start-up, %.1f Hz over the "
      "last second; cycle cost "
      "(Cycle + publish) mean %.0f us, median %.0f us, p99 %.0f us, max %.0f us; "
      "crc %lld, timeouts %lld, malformed %lld, status errors %lld, port errors %lld\n",
      static_cast<long long>(s.cycles), average_hz, s.cycle_rate_hz, mean, pct(0.5), pct(0.99),
      pct(1.0), static_cast<long long>(s.counters.crc_errors),
      static_cast<long long>(s.counters.timeouts), static_cast<long long>(s.counters.malformed),
      static_cast<long long>(s.counters.status_errors),
      static_cast<long long>(s.counters.port_errors));
  return line;
}

}  // namespace hexapod::servo
