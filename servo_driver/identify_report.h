#pragma once

// The result of hexapod-servo --identify as a robot-description fragment: a TOML [servo]
// table with the fitted no_load_speed, position_p_gain and backlash (the median over the
// joints), each joint's figures and the control tables' gains as comments. Pure.

#include <string>
#include <vector>

#include "servo_driver/identify_run.h"

namespace hexapod::servo::identify {

struct JointResult {
  std::string name;
  JointRun run;
  FitResult fit;
  double fit_s = 0;  // time the fit took (the shell measures it)
};

/// The TOML fragment. `results` must not be empty.
std::string ReportToml(const std::vector<JointResult>& results);

/// One line per joint for the terminal: the figures and the residual.
std::string SummaryLine(const JointResult& r);

}  // namespace hexapod::servo::identify
