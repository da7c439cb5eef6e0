#pragma once

// hexapod-teleop's command line: the flags, checked, into one struct.

#include <optional>
#include <string>

#include "bus/flags.h"

namespace hexapod::teleop {

struct TeleopOptions {
  bus::BusFlags bus;
  std::string config_path;   // robot description
  std::string mapping_path;  // button/axis mapping
  std::string device, controller_db, sender, script_path, virtual_path;
  double rate_hz = 50, max_rate_hz = 200;
  bool keyboard = false, sim_clock = false, list_devices = false, quiet = false, realtime = false;
  double report_s = 0;
};

/// Parses the flags into `opt`; returns the exit code when the program must end here (help,
/// or a flag refused with the reason on stderr).
std::optional<int> ParseTeleopOptions(int argc, char** argv, TeleopOptions* opt);

}  // namespace hexapod::teleop
