#pragma once

// results.csv: one row per point in point order; the columns are the point index, every axis
// key (the values as given) and every metric (sweep/metrics.h). Numbers are printed with nine
// significant digits, NaN as "nan", so equal results give byte-identical files.

#include <string>
#include <vector>

#include "sweep/axis.h"
#include "sweep/point_result.h"

namespace hexapod::sweep {

std::string ResultsCsv(const std::vector<Axis>& axes, const std::vector<PointResult>& results);

/// A figure as the CSV prints it.
std::string FormatMetric(double value);

}  // namespace hexapod::sweep
