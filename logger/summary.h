#pragma once

// `hexapod-log summary`: what a log holds, per channel: counts, rates, gaps in log time, and
// sequence numbers missing from the log (lost by the network or the logger).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hexapod/sim_settings_t.hpp"
#include "logger/log_event.h"

namespace hexapod::logger {

struct ChannelSummary {
  std::string channel;
  std::string type_name;  // detected type ("" when unknown)
  int64_t events = 0;     // all events on the channel
  int64_t malformed = 0;  // events of the channel's type that did not decode
  int64_t unknown = 0;    // events of no known type
  int64_t first_log_utime = 0;
  int64_t last_log_utime = 0;
  double rate_hz = 0;          // events per second of log time (0 with fewer than two events)
  int64_t median_gap_us = 0;   // median time between consecutive events, log time
  int64_t max_gap_us = 0;      // longest time between consecutive events
  int64_t max_gap_at_us = -1;  // where it starts, µs after the first event of the log; -1: no gap
  int64_t long_gaps = 0;       // gaps longer than 3 × the median gap
  std::string seq_field;       // "seq" or "tick": the field used for loss detection, or ""
  int64_t streams = 0;         // distinct senders (sender or source field; 1 when none)
  int64_t dropped = 0;         // messages missing within a stream: a step of k times the usual
                               // step (1, or e.g. 50 ticks for a once-a-second message) is k - 1
  int64_t out_of_order = 0;    // repeated or backwards sequence numbers (e.g. a restart)
};

/// The world a simulated run was in, from its HEXAPOD_SIM_SETTINGS (sim_settings_t).
struct SimWorld {
  std::string terrain_path;  // "" = the flat plane
  int64_t terrain_hash = 0;  // FNV-1a 64 of the terrain file, 0 = flat
  std::string sim_config_path;
  int64_t sim_config_hash = 0;
  int64_t seed = 0;
  int64_t changes = 0;  // settings messages that differed from the one before (a restart)
};

struct LogSummary {
  std::string path;
  int64_t file_bytes = 0;
  int64_t events = 0;            // readable events, LCM self test included
  int64_t self_test_events = 0;  // LCM_SELF_TEST events (ignored otherwise)
  int64_t first_log_utime = 0;
  int64_t last_log_utime = 0;
  std::vector<ChannelSummary> channels;  // sorted by name, self test excluded
  std::optional<SimWorld> sim_world;     // the last sim settings; none in a hardware log
  std::vector<ReadIssue> issues;         // damaged regions of the file
};

namespace internal {
struct ChannelAccumulator {
  ChannelSummary summary;
  std::vector<int64_t> gaps;
  std::map<std::string, int64_t> last_seq;  // per stream
  std::map<int64_t, int64_t> steps;         // count of each forward sequence step, all streams
};
}  // namespace internal

/// Builds a summary from the events of a log, in log order. Pure: events in, figures out
/// (the shell, log_files.h, reads the file and fills in its path, size and damaged regions).
class LogSummarizer {
 public:
  void Add(const Event& event);
  LogSummary Finish() const;

 private:
  void NoteWorld(const sim_settings_t& m);

  LogSummary out_;
  std::map<std::string, internal::ChannelAccumulator> channels_;
};

/// A human-readable table.
std::string FormatSummary(const LogSummary& summary);

}  // namespace hexapod::logger
