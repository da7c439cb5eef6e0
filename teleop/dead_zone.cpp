#include "teleop/dead_zone.h"

#include <algorithm>
#include <cmath>

#include "teleop/device_numbers.h"

namespace hexapod::teleop {

using internal::Clamp;

std::array<double, 2> RadialDeadZone(double x, double y, double threshold) {
  if (!std::isfinite(x) || !std::isfinite(y)) return {0, 0};
  x = Clamp(x, -1, 1);
  y = Clamp(y, -1, 1);
  const double r = std::hypot(x, y);
  if (!(r > threshold)) return {0, 0};
  // A stick's corners read up to sqrt(2): full scale is reached at r = 1 and held beyond.
  const double magnitude = (std::min(r, 1.0) - threshold) / (1.0 - threshold);
  return {x / r * magnitude, y / r * magnitude};
}

double TriggerDeadZone(double v, double threshold) {
  if (!std::isfinite(v)) return 0;
  v = Clamp(v, 0, 1);
  if (!(v > threshold)) return 0;
  return (v - threshold) / (1.0 - threshold);
}

}  // namespace hexapod::teleop
