#pragma once

// The servo bus as the driver sees it: a half-duplex byte pipe that sends a request and
// hands back what arrives until the caller has what it expects or a timeout passes.
// Implementations: SerialBus (serial_bus.h, a real tty through LibSerial) and, for tests,
// InMemoryBus (emulator/in_memory_bus.h, the emulated servos in memory).

#include <cstdint>
#include <functional>
#include <span>
#include <string>

namespace hexapod::servo {

enum class IoStatus {
  kOk,        // the sink said it has everything it expected
  kTimeout,   // the timeout passed first (what arrived was still handed to the sink)
  kPortLost,  // the port failed (unplugged, hung up, write error); it is closed now
};

/// Receives chunks of bytes as they arrive; returns true when nothing more is expected.
using ByteSink = std::function<bool(std::span<const uint8_t>)>;

class ServoBus {
 public:
  virtual ~ServoBus() = default;

  /// Opens the port (again). Returns false and a message in `*error` when it cannot.
  virtual bool Open(std::string* error) = 0;
  virtual void Close() = 0;
  virtual bool IsOpen() const = 0;

  /// Discards unread input, sends `request`, then feeds `sink` until it returns true or
  /// `timeout_us` microseconds have passed since the request was sent.
  virtual IoStatus Transact(std::span<const uint8_t> request, int64_t timeout_us,
                            const ByteSink& sink) = 0;
  /// Sends `request` expecting no reply (broadcast writes).
  virtual IoStatus Send(std::span<const uint8_t> request) = 0;

  /// Reads and discards input until the line has been quiet for `quiet_us` (or `max_us`
  /// have passed): after a timeout, so that late replies cannot pass for the next ones.
  virtual IoStatus Drain(int64_t quiet_us, int64_t max_us) = 0;

  /// The bus's clock, microseconds (monotonic; the one its timeouts run on).
  virtual int64_t NowUs() const = 0;

  /// Why the port was lost or could not be opened (for the status channel).
  virtual std::string last_error() const = 0;
};

}  // namespace hexapod::servo
