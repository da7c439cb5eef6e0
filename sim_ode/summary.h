#pragma once

// The run summary printed at exit and written by --summary FILE as JSON.

#include <cstdint>
#include <map>
#include <string>

#include "sim_ode/simulator.h"

namespace hexapod::sim {

/// What the shell adds to the core's statistics.
struct RunInfo {
  double wall_time_s = 0;         // s, wall clock from the first to the last tick
  int64_t lockstep_timeouts = 0;  // periods stepped without a matching command
  int64_t commands_received = 0;  // HEXAPOD_JOINT_CMD messages, decoded or not
  int64_t commands_stale = 0;     // lockstep: answers for another state tick, ignored
  // Refused before the core by reason (bus/command_gate.h): undecodable_*, auth_*,
  // other_controller, no_controller_id.
  std::map<std::string, int64_t> refused;
  int64_t controller_takeovers = 0;
};

/// Every refused command by reason: the shell's (run.refused) and the core's (non_finite,
/// outside_limits).
std::map<std::string, int64_t> CoreRejects(const Simulator& sim, const RunInfo& run);

/// The line printed at start: model, start pose, physics, control, mode, speed, seed.
std::string StartLine(const Simulator& sim, const SimConfig& config, const std::string& start,
                      bool lockstep, double speed);

/// Real-time factor: sim time / wall time (0 when no wall time passed).
double RealTimeFactor(double sim_time_s, double wall_time_s);

/// The summary as JSON text with the keys sim_time_s, wall_time_s, real_time_factor,
/// distance_m, max_tilt_rad, and more detail (displacement, heading change, height range,
/// per-foot contact statistics, command counters).
std::string SummaryJson(const Simulator& sim, const RunInfo& run);

/// The same summary for people: a few lines of text.
std::string SummaryText(const Simulator& sim, const RunInfo& run);

}  // namespace hexapod::sim
