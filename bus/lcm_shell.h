#pragma once

// Small helpers for the thin LCM shells of the processes (main.cpp files). Cores never
// include this: it reads clocks and opens sockets.

#include <cstdint>
#include <stdexcept>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include "bus/decode.h"

namespace hexapod::bus {

/// Opens LCM on `url` ("" = LCM's default, which honours $LCM_DEFAULT_URL).
/// Throws std::runtime_error with the URL when LCM cannot start.
lcm::LCM* OpenLcm(const std::string& url);

/// Wall-clock time in microseconds since the Unix epoch.
int64_t WallTimeMicros();
/// Monotonic time in microseconds (for pacing loops; never put in a message).
int64_t MonotonicMicros();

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

/// Installs SIGINT/SIGTERM handlers that set the flag returned by StopRequested().
void InstallStopHandlers();
bool StopRequested();

}  // namespace hexapod::bus
