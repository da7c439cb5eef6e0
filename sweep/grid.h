#pragma once

// The grid of a sweep: every combination of its axes' values, numbered 0..N-1 with the last
// axis varying fastest (as nested loops over the axes in their order would visit them).

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "sweep/axis.h"

namespace hexapod::sweep {

/// Refused above this many points (a typo in an axis file, not a study).
inline constexpr size_t kMaxPoints = 1000000;

/// The number of points: the product of the axes' sizes (1 without axes). Throws SweepError
/// above kMaxPoints.
size_t PointCount(const std::vector<Axis>& axes);

/// The settings of point `index` (< PointCount): one (key, literal) per axis, in axis order.
std::vector<std::pair<std::string, std::string>> PointSettings(const std::vector<Axis>& axes,
                                                               size_t index);

}  // namespace hexapod::sweep
