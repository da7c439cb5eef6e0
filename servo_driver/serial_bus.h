#pragma once

// The real ServoBus: a serial port (a USB-RS485 adapter such as the U2D2, or a pty) opened
// and configured through LibSerial: 8N1, no flow control, raw, at the given baud rate. On
// USB adapters it asks for low latency (the ASYNC_LOW_LATENCY serial flag and, for FTDI
// chips, latency_timer = 1 ms in sysfs); both fail harmlessly on ptys.
//
// Reading: LibSerial 1.0's Read() sleeps 1 ms between polls and reads one byte per system
// call, too slow for a 1 Mbps bus, so replies are awaited with ppoll() on LibSerial's file
// descriptor and drained with read(); everything else (open, termios, exclusive access,
// write, close) is LibSerial's.

#include <memory>
#include <string>

#include "servo_driver/servo_bus.h"

namespace LibSerial {
class SerialPort;
}

namespace hexapod::servo {

class SerialBus : public ServoBus {
 public:
  /// `baud` must be one that DYNAMIXEL servos and termios both support: 9600, 57600,
  /// 115200, 1000000, 2000000, 3000000 or 4000000 (checked: std::invalid_argument).
  SerialBus(std::string path, int baud);
  ~SerialBus() override;

  bool Open(std::string* error) override;
  void Close() override;
  bool IsOpen() const override;
  IoStatus Transact(std::span<const uint8_t> request, int64_t timeout_us,
                    const ByteSink& sink) override;
  IoStatus Send(std::span<const uint8_t> request) override;
  IoStatus Drain(int64_t quiet_us, int64_t max_us) override;
  std::string last_error() const override { return last_error_; }
  int64_t NowUs() const override;

  const std::string& path() const { return path_; }
  /// What the low-latency settings did at the last open (for the log).
  const std::string& latency_note() const { return latency_note_; }

 private:
  IoStatus Lost(const std::string& why);
  void SetLowLatency(int fd);

  std::string path_;
  int baud_;
  std::unique_ptr<LibSerial::SerialPort> port_;
  std::string last_error_;
  std::string latency_note_;
};

/// True for the baud rates SerialBus accepts.
bool SupportedBaud(int baud);

}  // namespace hexapod::servo
