#pragma once

// Reads LCM log files (the format lcm-logger writes) without trusting them. LCM's own reader
// (lcm::LogFile) finds each event by its sync word but believes the lengths in the event
// header: a damaged header can make it stop early, swallow the events after it, or (with a
// huge data length) fail an allocation. LogReader maps the file into memory, checks every
// header against the file, skips what does not fit, resynchronises on the next sync word,
// and records each skipped region with a message that says what was wrong. Reading from the
// mapping, not through LCM's reader, also spares the four seeks per event that made reading
// most of a replay's time.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "logger/log_event.h"

namespace hexapod::logger {

class LogReader {
 public:
  /// Opens `path` for reading from byte `start_offset` (0: the whole file; a value from
  /// resume_offset() to continue a growing log). Throws std::runtime_error naming the path
  /// when it cannot.
  explicit LogReader(const std::string& path, int64_t start_offset = 0);
  ~LogReader();
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  /// The next readable event, or nullptr at the end of the file. Never throws for bad
  /// content: unreadable regions are skipped and appended to issues().
  const Event* Next();

  /// Everything skipped so far, in file order.
  const std::vector<ReadIssue>& issues() const { return issues_; }
  const std::string& path() const { return path_; }
  int64_t file_size() const { return size_; }
  /// Byte offset just after the last event returned (where a later reader of the same,
  /// grown file should start).
  int64_t resume_offset() const { return resume_; }

 private:
  // Offset of the next sync word at or after `from`, or -1.
  int64_t FindSync(int64_t from);
  // Empty when a plausible event header starts at `at`; else why not.
  std::string CheckHeader(int64_t at, int64_t* event_bytes);
  void AddIssue(int64_t from, int64_t to, const std::string& first_reason);

  std::string path_;
  const uint8_t* map_ = nullptr;  // the file, read-only (nullptr when empty)
  int64_t size_ = 0;
  int64_t pos_ = 0;  // where the next search starts
  int64_t resume_ = 0;
  Event event_;
  std::vector<ReadIssue> issues_;
};

/// Human-readable list of the issues, one per line ("" when none), prefixed by the path.
std::string FormatIssues(const LogReader& reader);

}  // namespace hexapod::logger
