#pragma once

// The Slurm job script of a sweep (`hexapod-sweep --slurm`): a job array with one task per
// point, at most M tasks running at once (--array=0-(N-1)%M). Each task runs
// `hexapod-sweep --out DIR --point $SLURM_ARRAY_TASK_ID`, which reads the plan from DIR and
// writes its result next to the others, so DIR must be on a file system every node sees;
// `hexapod-sweep --collect DIR` then gathers the results.

#include <cstddef>
#include <string>

namespace hexapod::sweep {

struct SlurmJob {
  std::string program;     // absolute path of hexapod-sweep
  std::string out_dir;     // absolute path of the sweep directory
  size_t points = 0;       // array tasks 0 .. points - 1
  size_t max_running = 0;  // M of %M (tasks at once)
  std::string job_name = "hexapod-sweep";
};

/// The text of DIR/sweep.sbatch. Paths are quoted for the shell.
std::string SlurmScript(const SlurmJob& job);

/// `s` quoted for a POSIX shell ('...', with ' written as '\'').
std::string ShellQuote(const std::string& s);

}  // namespace hexapod::sweep
