// gnuplot files of a two-dimensional sweep's heatmap (sweep/heatmap.h).
#include "sweep/heatmap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sweep/grid.h"

namespace hexapod::sweep {
namespace {

std::string Tics(const Axis& axis) {
  std::string out = "(";
  for (size_t i = 0; i < axis.values.size(); ++i) {
    std::string label = DisplayValue(axis.values[i]);
    for (char& c : label)
      if (c == '"') c = '\'';
    out += (i ? ", \"" : "\"") + label + "\" " + std::to_string(i);
  }
  return out + ")";
}

double MetricOf(const PointResult* r, const std::string& name) {
  if (r)
    for (const auto& [n, value] : r->metrics)
      if (n == name) return value;
  return NAN;
}

}  // namespace

const std::vector<std::string>& HeatmapMetrics() {
  static const std::vector<std::string> names = {
      "speed_m_s",     "max_tilt_rad",      "roll_rms_rad",
      "pitch_rms_rad", "height_swing_m",    "min_stability_margin_m",
      "foot_slip_m",   "cost_of_transport", "not_lifted_pair_ticks"};
  return names;
}

bool HasHeatmap(const std::vector<Axis>& axes) {
  return axes.size() == 2 && axes[0].values.size() > 1 && axes[1].values.size() > 1;
}

std::map<std::string, std::string> HeatmapFiles(const std::vector<Axis>& axes,
                                                const std::vector<PointResult>& results) {
  if (!HasHeatmap(axes)) return {};
  const size_t nx = axes[0].values.size(), ny = axes[1].values.size();
  const std::vector<std::string>& names = HeatmapMetrics();
  // One row per cell: x index, y index, the figures; a blank line after each row of cells.
  std::vector<const PointResult*> at(nx * ny, nullptr);
  for (const PointResult& r : results)
    if (r.index < at.size()) at[r.index] = &r;
  std::string data = "# x index, y index, " + names[0];
  for (size_t k = 1; k < names.size(); ++k) data += ", " + names[k];
  data += "\n";
  char buf[64];
  for (size_t iy = 0; iy < ny; ++iy) {
    for (size_t ix = 0; ix < nx; ++ix) {
      const PointResult* r = at[ix * ny + iy];  // the last axis varies fastest (grid.h)
      data += std::to_string(ix) + " " + std::to_string(iy);
      for (const std::string& name : names) {
        const double v = MetricOf(r, name);
        std::snprintf(buf, sizeof buf, std::isfinite(v) ? " %.9g" : " NaN", v);
        data += buf;
      }
      data += "\n";
    }
    data += "\n";
  }

  std::string gp =
      "# hexapod-sweep heatmap: one panel per figure; cells are grid points.\n"
      "set terminal pngcairo size 1500,1300 font ',10' noenhanced\n"
      "set output 'heatmap.png'\n"
      "set palette defined (0 '#c6dbef', 0.5 '#ffffbf', 1 '#f4a582')\n"  // pale: labels stay
                                                                         // legible
      "set xlabel '" +
      axes[0].key +
      "'\n"
      "set ylabel '" +
      axes[1].key +
      "'\n"
      "set xtics " +
      Tics(axes[0]) +
      "\n"
      "set ytics " +
      Tics(axes[1]) +
      "\n"
      "set xrange [-0.5:" +
      std::to_string(nx) +
      "-0.5]\n"
      "set yrange [-0.5:" +
      std::to_string(ny) +
      "-0.5]\n"
      "set multiplot layout 3,3 title 'hexapod-sweep: " +
      std::to_string(results.size()) + " of " + std::to_string(nx * ny) + " points'\n";
  // Cell labels: three significant digits, two when the cells get small.
  const std::string label_format = nx > 6 || ny > 6 ? "%.2g" : "%.3g";
  for (size_t k = 0; k < names.size(); ++k) {
    const std::string col = std::to_string(k + 3);
    // Small figures (rad, m) are labelled in thousandths: 0.00018 rad reads 0.18.
    double largest = 0;
    for (const PointResult& r : results)
      if (const double v = MetricOf(&r, names[k]); std::isfinite(v))
        largest = std::max(largest, std::abs(v));
    const bool milli = largest > 0 && largest < 0.1;
    gp += "set title '" + names[k] + (milli ? " (labels x 1000)" : "") +
          "'\n"
          "plot 'heatmap.dat' using 1:2:" +
          col +
          " with image notitle, \\\n"
          "     '' using 1:2:(sprintf('" +
          label_format + "', $" + col + (milli ? " * 1000" : "") +
          ")) with labels font ',8' notitle\n";
  }
  gp += "unset multiplot\n";
  return {{"heatmap.dat", data}, {"heatmap.gp", gp}};
}

}  // namespace hexapod::sweep
