#pragma once

// Running a sweep's points on this machine. Shell code: processes, signals and the clock.
//
// Each point runs in a child process of its own (fork), `jobs` at a time: a point that
// crashes takes nothing else with it, and no state passes from one point to the next. A
// child dies with its parent (PR_SET_PDEATHSIG); SIGINT or SIGTERM stops the children and
// keeps every result already written. Points whose result DIR already holds are skipped.

#include <cstddef>
#include <string>

#include "sweep/sweep_plan.h"

namespace hexapod::sweep {

struct LocalRunSummary {
  size_t points = 0;         // in the grid
  size_t already_done = 0;   // found in DIR at the start
  size_t ran = 0;            // finished by this run
  size_t failed = 0;         // exited without a result
  bool interrupted = false;  // stopped by SIGINT / SIGTERM
  double wall_s = 0;
};

/// Runs the points DIR has no result for. Progress goes to stderr: a line that updates in
/// place on a terminal, one line per finished point otherwise.
LocalRunSummary RunMissingPoints(const std::string& dir, const SweepPlan& plan, int jobs);

/// Runs point `index` in this process (what each Slurm task does) unless DIR already holds
/// its result. Returns true when it ran. Throws on a bad point.
bool RunPointInProcess(const std::string& dir, const SweepPlan& plan, size_t index);

}  // namespace hexapod::sweep
