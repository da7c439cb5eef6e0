// Grid expansion of a sweep's axes (sweep/grid.h).
#include "sweep/grid.h"

#include <stdexcept>

#include "sweep/sweep_error.h"

namespace hexapod::sweep {

size_t PointCount(const std::vector<Axis>& axes) {
  size_t n = 1;
  for (const Axis& a : axes) {
    if (a.values.empty()) throw SweepError("axis '" + a.key + "' has no values");
    if (n > kMaxPoints / a.values.size())
      throw SweepError("the grid has more than " + std::to_string(kMaxPoints) + " points");
    n *= a.values.size();
  }
  return n;
}

std::vector<std::pair<std::string, std::string>> PointSettings(const std::vector<Axis>& axes,
                                                               size_t index) {
  if (index >= PointCount(axes))
    throw std::out_of_range("point " + std::to_string(index) + " is not in the grid");
  std::vector<std::pair<std::string, std::string>> out(axes.size());
  for (size_t i = axes.size(); i-- > 0;) {
    const size_t n = axes[i].values.size();
    out[i] = {axes[i].key, axes[i].values[index % n]};
    index /= n;
  }
  return out;
}

}  // namespace hexapod::sweep
