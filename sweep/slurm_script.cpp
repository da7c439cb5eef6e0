// The Slurm job-array script of a sweep (sweep/slurm_script.h).
#include "sweep/slurm_script.h"

#include <algorithm>

namespace hexapod::sweep {

std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string SlurmScript(const SlurmJob& job) {
  const size_t last = job.points > 0 ? job.points - 1 : 0;
  const size_t at_once = std::max<size_t>(1, std::min(job.max_running, job.points));
  // #SBATCH lines take no shell quoting: the output path is written as it is (hexapod-sweep
  // --slurm refuses a sweep directory with white space in its path).
  return "#!/bin/sh\n"
         "# hexapod-sweep: " +
         std::to_string(job.points) +
         " points, one array task each.\n"
         "#   submit:   sbatch " +
         ShellQuote(job.out_dir + "/sweep.sbatch") +
         "\n"
         "#   then:     hexapod-sweep --collect " +
         ShellQuote(job.out_dir) +
         "\n"
         "# Each task writes points/NNNNNN.json in the sweep directory; a task whose point\n"
         "# is already there finds it done and exits at once.\n"
         "#SBATCH --job-name=" +
         job.job_name +
         "\n"
         "#SBATCH --array=0-" +
         std::to_string(last) + "%" + std::to_string(at_once) +
         "\n"
         "#SBATCH --ntasks=1\n"
         "#SBATCH --cpus-per-task=1\n"
         "#SBATCH --output=" +
         job.out_dir +
         "/logs/point-%a.out\n"
         "set -eu\n"
         ": \"${SLURM_ARRAY_TASK_ID:?not run as a Slurm array task}\"\n"
         "exec " +
         ShellQuote(job.program) + " --out " + ShellQuote(job.out_dir) +
         " --point \"$SLURM_ARRAY_TASK_ID\"\n";
}

}  // namespace hexapod::sweep
