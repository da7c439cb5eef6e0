#pragma once

// --stats: the cost of each running cycle (Cycle() and publishing) and the rate achieved
// after start-up, summed up in one line at exit. Pure: the shell passes the times.

#include <cstdint>
#include <string>
#include <vector>

#include "servo_driver/driver.h"

namespace hexapod::servo {

class CycleStats {
 public:
  /// One running cycle from `start_us` to `end_us` (monotonic).
  void Add(int64_t start_us, int64_t end_us);
  /// "hexapod-servo stats: N cycles, ... Hz average after start-up, ...; cycle cost mean,
  /// median, p99, max; bus error counters".
  std::string Line(const DriverStatus& status) const;

 private:
  std::vector<int64_t> cost_us_;
  int64_t since_us_ = 0, until_us_ = 0;
};

}  // namespace hexapod::servo
