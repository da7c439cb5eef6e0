#pragma once

// One point's result: its index, its settings and its figures; the file the sweep keeps per
// point (points/NNNNNN.json), named by the plan's fingerprint so that a rerun can tell a
// finished point of this plan from anything else.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sweep/settings.h"
#include "sweep/sweep_plan.h"

namespace hexapod::sweep {

struct PointResult {
  size_t index = 0;
  Settings settings;                                    // (key, literal) per axis
  std::vector<std::pair<std::string, double>> metrics;  // NamedMetrics order
};

/// Runs point `index` of the plan (sweep/mission.h): deterministic, the same in any process.
PointResult RunPoint(const SweepPlan& plan, size_t index);

/// The result as JSON text. Doubles are written so that they read back exactly; NaN as null.
std::string PointResultJson(const PointResult& r, std::string_view plan_fingerprint);
/// The result in `text` when it is a complete result of point `index` of the plan with this
/// fingerprint; nothing otherwise (another plan, another point, a damaged file).
std::optional<PointResult> ParsePointResult(std::string_view text,
                                            std::string_view plan_fingerprint, size_t index);

}  // namespace hexapod::sweep
