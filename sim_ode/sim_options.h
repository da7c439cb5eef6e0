#pragma once

// hexapod-sim's command line: the options and the flags that set them.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "bus/flags.h"
#include "robot_model/description.h"
#include "sim_ode/sim_config.h"

namespace hexapod::sim {

struct Options {
  std::string config = DefaultConfigPath();
  std::string sim_config = DefaultSimConfigPath();
  std::string terrain;  // "" = the flat plane z = 0
  bus::BusFlags bus;
  std::optional<double> speed;
  bool lockstep = false;
  double lockstep_timeout_s = 1.0;
  double duration_s = 0;
  std::string summary_path;
  std::optional<uint64_t> seed;
  std::optional<double> physics_rate_hz;
  std::string stepper;
  std::string start = "home";
  bool quiet = false;
  std::string fail_leg;  // "LEG@SECONDS": that leg's servos lose torque then (ParseFailLeg)
};

/// A leg failure to simulate: leg (1..6) and sim time.
struct LegFailure {
  int leg = 0;
  double at_s = 0;
};
/// Parses "LEG@SECONDS" (leg 1..6, seconds >= 0); throws ConfigError naming the value.
LegFailure ParseFailLeg(const std::string& text);

/// Adds every flag of hexapod-sim to `app`, each setting a field of `opt`.
void AddSimFlags(CLI::App& app, Options* opt);

}  // namespace hexapod::sim
