#pragma once

// hexapod-servo's command line: the options and the flags that set them.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "bus/flags.h"
#include "servo_driver/driver.h"
#include "servo_driver/identify_plan.h"

namespace hexapod::servo {

struct Options {
  std::string port;
  int baud = 1000000;
  std::string calibration;
  std::string config;
  bus::BusFlags bus;
  double rate_hz = 100.0;
  double duration_s = 0;
  std::string timeout_action = "hold";
  std::string fault_action = "hold";
  int64_t reply_margin_us = 4000;
  bool stats = false;
  bool quiet = false;
  bool allow_missing = false;
  DriverConfig driver;
  std::string identify;      // --identify JOINTS: identify them, then exit (no LCM)
  std::string identify_out;  // the TOML fragment's file ("" = stdout)
  identify::PlanSettings plan;
};

/// Adds every flag of hexapod-servo to `app`, each setting a field of `o`.
void AddServoFlags(CLI::App& app, Options* o);
/// What the flags imply for the driver's configuration (after parsing).
void FinishOptions(Options* o);

}  // namespace hexapod::servo
