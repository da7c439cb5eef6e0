#pragma once

// Small helpers for the thin LCM shells of the processes (main.cpp files). Cores never
// include this: it reads clocks and opens sockets.

#include <cstdint>
#include <functional>
#include <lcm/lcm-cpp.hpp>
#include <stdexcept>
#include <string>

#include "bus/decode.h"

namespace hexapod::bus {

/// Opens LCM on `url` ("" = LCM's default, which honours $LCM_DEFAULT_URL).
/// Throws std::runtime_error with the URL when LCM cannot start.
lcm::LCM* OpenLcm(const std::string& url);

/// Wall-clock time in microseconds since the Unix epoch.
int64_t WallTimeMicros();
/// Monotonic time in microseconds (for pacing loops; never put in a message).
int64_t MonotonicMicros();

/// A random id (> 0) for this process's run: a controller's id, drawn at start.
int64_t RandomId();

/// Decodes a received LCM message of type T without trusting the bytes (bus/decode.h).
template <typename T>
DecodeStatus SafeDecode(const lcm::ReceiveBuffer* rbuf, T* msg) {
  if (rbuf == nullptr) return DecodeStatus::kMalformed;
  return DecodeMessage(rbuf->data, rbuf->data_size, msg);
}

/// True when LCM accepts `pattern` as a channel regular expression. LCM compiles it only on
/// subscribe, and its C++ wrapper ignores a failure (the subscription is then unusable), so a
/// program that takes a pattern from its user checks it first. Opens no socket (memq://).
bool IsValidChannelPattern(const std::string& pattern);

/// Waits up to `timeout_ms` for one message and dispatches it; returns false on timeout.
bool HandleFor(lcm::LCM& lcm, int timeout_ms);

/// Dispatches messages as they arrive until the monotonic time `deadline_us`
/// (MonotonicMicros), or until a stop is requested, or, with `done`, until `done()` is true
/// after a message. A deadline already passed still dispatches one message waiting.
void HandleUntil(lcm::LCM& lcm, int64_t deadline_us, const std::function<bool()>& done = {});

/// The one pacing loop: a fixed-period schedule on the monotonic clock, handling messages
/// while it waits.
///
///   bus::Pacer pacer(period_us);
///   while (!bus::StopRequested()) { DoCycle(); pacer.WaitAndHandle(*lcm); }
class Pacer {
 public:
  /// `period_us` 0: no waiting, messages already queued are handled.
  explicit Pacer(int64_t period_us);
  /// Handles messages until the next deadline, then moves it one period on. A deadline
  /// missed by a whole period restarts the schedule from now (counted in overruns()).
  void WaitAndHandle(lcm::LCM& lcm);
  int64_t overruns() const { return overruns_; }

 private:
  int64_t period_us_;
  int64_t next_us_;
  int64_t overruns_ = 0;
};

/// Installs SIGINT/SIGTERM handlers that set the flag returned by StopRequested().
void InstallStopHandlers();
bool StopRequested();

}  // namespace hexapod::bus
