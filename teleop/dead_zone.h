#pragma once

// Dead zones for sticks and triggers. Pure.

#include <array>

namespace hexapod::teleop {

/// Radial dead zone with linear rescale. r = |(x, y)| (clamped to 1). r <= threshold gives
/// (0, 0); otherwise the direction of (x, y) with magnitude (r - threshold) / (1 - threshold),
/// so the output is 0 at the threshold, grows linearly with r and is 1 at full deflection.
/// Precondition: 0 <= threshold < 1. Non-finite inputs give (0, 0).
std::array<double, 2> RadialDeadZone(double x, double y, double threshold);

/// One-sided dead zone for a trigger in [0, 1]: 0 up to the threshold, then linear to 1.
double TriggerDeadZone(double v, double threshold);

}  // namespace hexapod::teleop
