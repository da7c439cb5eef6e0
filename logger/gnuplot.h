#pragma once

// Runs gnuplot on the plot files of plot.h: the shell half of `hexapod-log plot` (files and a
// child process).

#include <map>
#include <string>
#include <vector>

namespace hexapod::logger {

/// Writes `files` into `out_dir` (created if missing) and runs `gnuplot` on every *.gp.
/// Returns the PNG paths written. Throws std::runtime_error when gnuplot fails.
std::vector<std::string> RunGnuplot(const std::map<std::string, std::string>& files,
                                    const std::string& out_dir,
                                    const std::string& gnuplot = "gnuplot");

}  // namespace hexapod::logger
