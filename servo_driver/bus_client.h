#pragma once

// Request/response over a ServoBus: builds Protocol 2.0 instructions, parses and checks the
// status packets, and counts everything that goes wrong. Pure logic: the bus does the I/O
// and owns the clock that enforces timeouts. A reply is only returned when its CRC is good,
// it comes from the id asked, it carries no processing error and exactly the bytes asked for.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "servo_driver/protocol.h"
#include "servo_driver/servo_bus.h"

namespace hexapod::servo {

/// Bus error counters since start (servo_status_t's counters).
struct BusCounters {
  int64_t crc_errors = 0;     // status packets with a bad CRC
  int64_t timeouts = 0;       // expected replies that never came
  int64_t malformed = 0;      // impossible lengths, wrong id, duplicate, wrong data length
  int64_t status_errors = 0;  // replies whose error byte reported a processing error
  int64_t port_errors = 0;    // port lost or could not be opened
  int64_t garbage_bytes = 0;  // bytes between packets that were skipped
  int64_t transactions = 0;
};

/// Wire timing used to size reply timeouts.
struct BusTiming {
  int baud = 1000000;
  double return_delay_us = 500;  // the servos' Return Delay Time (XL430 default 250 = 500 us)
  int64_t margin_us = 4000;      // fixed allowance: adapter latency, scheduling
};

struct Reply {
  uint8_t id = 0;
  uint8_t error = 0;  // the status packet's error byte (alert bit may be set)
  dxl::Bytes data;
};

class BusClient {
 public:
  BusClient(ServoBus& bus, BusTiming timing) : bus_(bus), timing_(timing) {}

  std::optional<Reply> Ping(uint8_t id);
  std::optional<Reply> Read(uint8_t id, uint16_t address, uint16_t length);
  std::optional<Reply> Write(uint8_t id, uint16_t address, std::span<const uint8_t> data);
  /// True when the servo acknowledged the reboot.
  bool Reboot(uint8_t id);
  /// Broadcast; true when sent.
  bool SyncWrite(uint16_t address, uint16_t length, std::span<const dxl::SyncWriteEntry> entries);
  /// One entry per id, in the order of `ids`: the reply, or nullopt when it was missing,
  /// corrupt or reported an error.
  std::vector<std::optional<Reply>> SyncRead(uint16_t address, uint16_t length,
                                             std::span<const uint8_t> ids);

  /// Timeout for a request of `request_bytes` answered by `replies` status packets totalling
  /// `reply_bytes`: wire time of both at 10 bits per byte, the return delays, the margin.
  int64_t TimeoutUs(size_t request_bytes, size_t reply_bytes, int replies) const;
  /// Wire time of `bytes` at the timing's baud (10 bits per byte), microseconds.
  int64_t WireUs(size_t bytes) const;
  /// The bus clock when the last byte of the last Sync Write or request went out: when the
  /// servos received it. Estimated as its start (not before the previous request's end) plus
  /// its wire time. 0 before any.
  int64_t last_request_end_us() const { return last_request_end_us_; }

  /// Set when a transaction found the port lost; cleared by ClearPortLost().
  bool port_lost() const { return port_lost_; }
  void ClearPortLost() { port_lost_ = false; }
  /// Ids whose replies carried the hardware-error alert bit since the last call.
  std::vector<uint8_t> TakeAlerts();

  const BusCounters& counters() const { return counters_; }
  BusCounters& mutable_counters() { return counters_; }
  void set_timing(const BusTiming& t) { timing_ = t; }
  const BusTiming& timing() const { return timing_; }

 private:
  // Sends `request` and collects status packets for `ids`, each expected to carry
  // `data_length` bytes (or any length when negative).
  std::vector<std::optional<Reply>> Collect(const dxl::Bytes& request, std::span<const uint8_t> ids,
                                            int data_length);
  // Notes the bus clock at which `request_bytes` just started to go out.
  void NoteRequest(size_t request_bytes);
  void NoteAlert(uint8_t id);
  // Drains the line when the last transaction may have left late replies in flight;
  // false when the port was lost doing so.
  bool DrainIfDirty();

  ServoBus& bus_;
  BusTiming timing_;
  int64_t last_request_end_us_ = 0;
  BusCounters counters_;
  bool port_lost_ = false;
  bool line_dirty_ = false;
  std::vector<uint8_t> alerts_;
};

}  // namespace hexapod::servo
