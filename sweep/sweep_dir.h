#pragma once

// The sweep directory: what a sweep keeps on disk, shared by every process that works on it
// (the local run, each Slurm task, --collect):
//
//   DIR/sweep.json           the plan (sweep/sweep_plan.h)
//   DIR/points/NNNNNN.json   one result per finished point (sweep/point_result.h)
//   DIR/results.csv          the table (sweep/results_csv.h), rebuilt from the points
//   DIR/heatmap.png          two-dimensional sweeps (with heatmap.gp, heatmap.dat)
//   DIR/sweep.sbatch, logs/  the Slurm job script and its tasks' output (--slurm)
//
// Every file is written to a temporary name and renamed into place, so a process killed at
// any moment leaves either the whole file or none: a point's result is there, or the point
// runs again.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "sweep/point_result.h"
#include "sweep/sweep_plan.h"

namespace hexapod::sweep {

/// Creates DIR with the plan, or checks that it already holds this very plan (a rerun).
/// Throws SweepError when DIR holds another sweep's plan or cannot be written.
void PrepareSweepDir(const std::string& dir, const SweepPlan& plan);
/// The plan DIR holds. Throws SweepError when there is none.
SweepPlan ReadSweepPlan(const std::string& dir);

/// Point `index`'s result when DIR holds a complete one of this plan.
std::optional<PointResult> ReadPointResult(const std::string& dir, const SweepPlan& plan,
                                           size_t index);
void WritePointResult(const std::string& dir, const SweepPlan& plan, const PointResult& result);

struct CollectedPoints {
  std::vector<PointResult> results;  // in point order
  std::vector<size_t> missing;       // points without a result
};
CollectedPoints CollectPoints(const std::string& dir, const SweepPlan& plan);

/// Writes DIR/results.csv and, for two-dimensional sweeps, the heatmap (needs gnuplot;
/// returns the heatmap's path, or "" when there is none). Throws SweepError.
std::string WriteResults(const std::string& dir, const SweepPlan& plan,
                         const CollectedPoints& points);

/// Writes `text` to `path` through a temporary file and a rename. Throws SweepError.
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace hexapod::sweep
