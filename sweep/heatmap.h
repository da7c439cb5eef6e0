#pragma once

// The heatmap of a two-dimensional sweep: one panel per key figure over the grid, the first
// axis across and the second up, each cell coloured and labelled with its value. Pure: the
// gnuplot data and script as file contents, for logger/plot.h's RunGnuplot (heatmap.gp
// writes heatmap.png).

#include <map>
#include <string>
#include <vector>

#include "sweep/axis.h"
#include "sweep/point_result.h"

namespace hexapod::sweep {

/// The figures drawn, one panel each.
const std::vector<std::string>& HeatmapMetrics();

/// True when the sweep has exactly two axes, each with more than one value.
bool HasHeatmap(const std::vector<Axis>& axes);

/// heatmap.dat and heatmap.gp for the results (missing points are blank cells); empty when
/// !HasHeatmap(axes).
std::map<std::string, std::string> HeatmapFiles(const std::vector<Axis>& axes,
                                                const std::vector<PointResult>& results);

}  // namespace hexapod::sweep
