#pragma once

// A ServoBus that talks to an EmulatedServos in memory: the fake bus of the driver's unit
// tests and of the cost benchmark. Deterministic: time is the value behind `now_us`, which
// the caller advances; optionally each transaction advances it by the wire time of its
// bytes at `baud` (so a test sees a real bus's pace).

#include <string>

#include "servo_driver/emulator/emulated_servos.h"
#include "servo_driver/servo_bus.h"

namespace hexapod::servo::emu {

class InMemoryBus : public ServoBus {
 public:
  /// `servos` and `now_us` must outlive this object.
  InMemoryBus(EmulatedServos* servos, int64_t* now_us, int wire_baud = 0)
      : servos_(servos), now_us_(now_us), wire_baud_(wire_baud) {}

  bool Open(std::string* error) override;
  void Close() override { open_ = false; }
  bool IsOpen() const override { return open_; }
  IoStatus Transact(std::span<const uint8_t> request, int64_t timeout_us,
                    const ByteSink& sink) override;
  IoStatus Send(std::span<const uint8_t> request) override;
  /// Nothing arrives late in memory: returns at once.
  IoStatus Drain(int64_t, int64_t) override { return open_ ? IoStatus::kOk : IoStatus::kPortLost; }
  std::string last_error() const override { return last_error_; }
  int64_t NowUs() const override { return *now_us_; }

  /// Unplugged: the port is lost at the next transaction and cannot be opened.
  void set_unplugged(bool unplugged) { unplugged_ = unplugged; }
  int64_t bytes_sent() const { return bytes_sent_; }
  int64_t bytes_received() const { return bytes_received_; }

 private:
  void AdvanceWire(size_t bytes);
  // Puts `request` on the wire and gets the servos' answer; false when the port is unplugged.
  bool Exchange(std::span<const uint8_t> request, dxl::Bytes* reply);

  EmulatedServos* servos_;
  int64_t* now_us_;
  int wire_baud_;
  bool open_ = false;
  bool unplugged_ = false;
  std::string last_error_;
  int64_t bytes_sent_ = 0;
  int64_t bytes_received_ = 0;
};

}  // namespace hexapod::servo::emu
