#pragma once

// What hexapod-sweep does, once its flags are parsed: run one point of a plan (a Slurm task),
// run the missing points of a grid here or write its Slurm script, or collect the results.

#include <algorithm>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "robot_model/description.h"
#include "sim_ode/sim_config.h"

namespace hexapod::sweep {

struct Options {
  std::string script, axis_file, out, collect;
  std::vector<std::string> axes;
  std::string config = DefaultConfigPath();
  std::string sim_config = sim::DefaultSimConfigPath();
  std::string start = "home";
  double duration_s = 0;
  int jobs = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  bool slurm = false;
  int slurm_max_running = 32;
  int64_t point = -1;
};

/// Returns the exit code: 0 done, 1 points failed, 3 points missing (collect), 130 stopped.
/// Throws SweepError or ConfigError for bad input.
int Run(const Options& o);

}  // namespace hexapod::sweep
