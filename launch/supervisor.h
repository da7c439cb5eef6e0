#pragma once

// The supervisor of a machine role: starts the profile's processes, prefixes their output,
// restarts a failed one with back-off (RestartDelay), ends when a process with
// exit_stops_all finishes or none is left, and stops them all in StopOrder (publishers
// first, loggers last). hexapod-launch is this plus flags and signals.

#include <functional>
#include <string>

#include "launch/child_process.h"
#include "launch/profile.h"

namespace hexapod::launch {

/// Runs `profile` until `stop_signal()` returns a signal number (non-zero) or the launch ends
/// by itself; returns the launch's exit code (1 when an exit_stops_all process failed).
/// `bus`'s settings are appended to the processes that take them (BusArgsFor).
int Supervise(const Profile& profile, const LaunchBus& bus, const std::function<int()>& stop_signal,
              const EmitLine& emit);

}  // namespace hexapod::launch
