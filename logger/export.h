#pragma once

// `hexapod-log export`: the events of one channel of a log, decoded, as JSON lines or CSV.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "logger/log_event.h"
#include "logger/message_fields.h"

namespace hexapod::logger {

enum class ExportFormat { kJsonl, kCsv };

struct ExportStats {
  int64_t exported = 0;    // events written
  int64_t malformed = 0;   // events on the channel that did not decode (skipped)
  int64_t unknown = 0;     // events on the channel of no known type (skipped)
  int64_t other_type = 0;  // CSV only: events of another type than the first (skipped)
  std::string type_name;   // type of the exported events ("" when none)
};

namespace internal {
// One field's CSV shape: a scalar (length -1) or an array of `length` columns, and its
// labels (element names; an enumeration gets a second column, "<name>_name").
struct Column {
  std::string name;
  int64_t length = -1;
  Labels labels;
};
}  // namespace internal

/// The events of one channel (exact name) as text. Pure: events in, lines out; the shell
/// (log_files.h) reads the log, once for JSON lines, twice for CSV.
/// - kJsonl: one JSON object per event: "channel", "log_utime" (µs, the event's timestamp
///   in the log), then every message field by its own name (arrays as JSON arrays, LCM
///   booleans as true/false);
/// - kCsv: a header row, then one row per event: channel, log_utime, one column per field,
///   arrays flattened by element name (position_leg1_hip .. position_leg6_ankle,
///   orientation_w, body_offset_roll; message_fields.h) or else by index (axes_0 ..);
///   variable-length arrays get as many columns as their longest instance, shorter ones
///   leave cells empty.
/// An enumerated field is followed by its value's name: "mode_name" in both formats.
/// Numbers are written with the shortest text that reads back to the same value.
/// Any event of a known type as a JSON line (the all-channels export); nothing when it is of
/// no known type or does not decode.
std::optional<std::string> JsonLine(const Event& ev);

class ChannelExporter {
 public:
  ChannelExporter(std::string channel, ExportFormat format);
  /// First pass over every event of the log: counts and classifies, learns the CSV columns.
  /// Returns the event's JSON line (kJsonl), else "".
  std::string Scan(const Event& ev);
  /// After the first pass: the CSV header ("" for kJsonl). Throws std::runtime_error when the
  /// channel has no event of a known type (the message names the channels the log holds).
  std::string Header() const;
  /// Second pass (kCsv): the event's row, or nothing when it is skipped.
  std::optional<std::string> Row(const Event& ev) const;
  /// One line per kind of skipped event.
  std::vector<std::string> Skipped() const;
  const ExportStats& stats() const { return stats_; }

 private:
  std::string channel_;
  ExportFormat format_;
  ExportStats stats_;
  std::map<std::string, int64_t> channel_counts_;
  std::vector<internal::Column> columns_;
};

}  // namespace hexapod::logger
