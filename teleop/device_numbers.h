#pragma once

// Numbers read from an input device: a NaN or an infinity reads as neutral (0), and clamping
// never lets one through.

#include <algorithm>
#include <cmath>

namespace hexapod::teleop::internal {

inline double Finite(double v) { return std::isfinite(v) ? v : 0.0; }
/// v within [lo, hi]; a NaN gives lo.
inline double Clamp(double v, double lo, double hi) { return std::min(hi, std::max(lo, v)); }

}  // namespace hexapod::teleop::internal
