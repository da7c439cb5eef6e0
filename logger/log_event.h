#pragma once

// One event of an LCM log as the log tools see it, and a damaged region of a log file. Pure
// data: the cores (summary, export, plot, replay) take events, the shell (log_reader.h) reads
// them from files.

#include <cstdint>
#include <string>
#include <vector>

namespace hexapod::logger {

/// One event of a log. `data` is not owned: it stays valid as long as its source does
/// (LogReader: until the next call to Next()).
struct Event {
  int64_t offset = 0;     // byte offset of the event's sync word in the file
  int64_t eventnum = 0;   // event number written by the logger
  int64_t log_utime = 0;  // microseconds: the event's timestamp in the log (receive time)
  std::string channel;
  const uint8_t* data = nullptr;
  int32_t size = 0;
};

/// A region of the file that is not a readable event.
struct ReadIssue {
  int64_t offset = 0;  // bytes from the start of the file
  int64_t length = 0;  // bytes skipped
  std::string what;    // human-readable: what was found there
};

/// LCM's own channel for its self test (lcm-logger records it when it logs everything).
inline bool IsLcmSelfTest(const std::string& channel) { return channel == "LCM_SELF_TEST"; }

}  // namespace hexapod::logger
