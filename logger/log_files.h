#pragma once

// The log tools' shell: reading and writing LCM log files, and the file-level forms of the
// pure cores (summary.h, export.h, plot.h, replay.h), which take events.

#include <iosfwd>
#include <string>
#include <vector>

#include "logger/export.h"
#include "logger/log_reader.h"
#include "logger/plot.h"
#include "logger/replay.h"
#include "logger/replay_input.h"
#include "logger/summary.h"

namespace hexapod::logger {

/// A whole log in memory: its events, replay's decoded view of them, and its damaged regions.
struct LoadedLog {
  std::vector<LoggedEvent> events;
  ReplayInput input;
  std::vector<std::string> issues;
};

/// Reads the whole log at `path`. Throws std::runtime_error naming the path when it cannot.
/// `robot`: whose channels replay uses (--robot; "" = the bare names).
LoadedLog LoadLog(const std::string& path, const std::string& robot = "");

/// Writes `events` as an LCM log at `path`. Throws std::runtime_error when it cannot.
void WriteLog(const std::string& path, const std::vector<LoggedEvent>& events);

/// Replays a loaded log (Replay) with its damaged regions reported; writes the log with the
/// recomputed commands and statuses to `write_path` when it is not empty.
ReplayResult ReplayLog(const LoadedLog& log, const RobotDescription& robot,
                       const gait::ControllerConfig& config, ReplayOptions options,
                       const std::string& write_path = "");

/// Summarize (LogSummarizer) the log at `path`.
LogSummary Summarize(const std::string& path);

/// Writes every event on `channel` of the log at `path` to `out` (ChannelExporter); skipped
/// events and damaged regions of the file go to `diagnostics`. Throws std::runtime_error when
/// the log cannot be opened or the channel has no event of a known type.
ExportStats ExportChannel(const std::string& path, const std::string& channel, ExportFormat format,
                          std::ostream& out, std::ostream& diagnostics);

/// Writes every event of the log at `path` whose type is known to `out` as JSON lines, in log
/// order (JsonLine); the count of the others and damaged regions go to `diagnostics`.
int64_t ExportAllChannels(const std::string& path, std::ostream& out, std::ostream& diagnostics);

/// The plotted series of the log at `path` (PlotDataBuilder).
PlotData ExtractPlotData(const std::string& path, TimeBase time_base, double foot_radius_m = 0);

}  // namespace hexapod::logger
