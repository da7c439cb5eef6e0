#pragma once

// The emulated servos on a real tty: a pseudo-terminal (posix_openpt) whose slave side is
// the "serial port" a driver opens, optionally reached through a stable symlink. The shell
// of hexapod-servo-emu, also run in a thread by the integration tests.
//
// Unplug closes the master (the driver's reads and writes fail: a hung-up tty, as when a
// USB adapter is pulled) and removes the symlink; replug opens a new pty and points the
// symlink at it. Control commands (Execute(), or lines written to the control FIFO):
//   silent ID | answer ID          cut a servo off the bus / put it back
//   mute LEG | unmute LEG          the same for the three servos of leg LEG (1..6), the
//                                  leg-major ids 3 LEG - 2, 3 LEG - 1, 3 LEG (calibration.toml)
//   bad-crc ID [N]                 corrupt the CRC of its next N replies (default 1, -1 all)
//   short ID [N]                   cut its next N replies short by 3 bytes
//   hw-error ID BITS               set Hardware Error Status bits (e.g. 0x04 overheating)
//   garbage HEX...                 put these bytes on the line before the next reply
//   unplug | replug                close the pty / open a new one
//   dump PATH                      write the servos' state as JSON to PATH
// A reply to each command is returned ("ok" or "error: ...").

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

#include "servo_driver/emulator/emulated_servos.h"

namespace hexapod::servo::emu {

class PtyEmulator {
 public:
  /// `link_path` ("" for none) becomes a symlink to the current slave; `control_path`
  /// ("" for none) a FIFO read for commands; `state_path` ("" for none) gets DumpJson()
  /// every 0.1 s (written to a temporary file and renamed).
  PtyEmulator(EmulatedServos bus, std::string link_path, std::string control_path = "",
              std::string state_path = "");
  ~PtyEmulator();
  PtyEmulator(const PtyEmulator&) = delete;
  PtyEmulator& operator=(const PtyEmulator&) = delete;

  /// Opens the pty (and the control FIFO). Returns false with `*error` set on failure.
  bool Start(std::string* error);
  /// Serves the bus until `stop` is set.
  void Run(const std::atomic<bool>& stop);

  /// Runs one control command (thread-safe); returns "ok" or "error: ...".
  std::string Execute(const std::string& line);

  /// The slave path of the current pty ("" while unplugged). Thread-safe.
  std::string slave_path() const;
  /// The servos' state as JSON. Thread-safe.
  std::string DumpJson() const;

 private:
  bool Plug(std::string* error);
  void Unplug();
  void ServeOnce(int timeout_ms);
  void WriteState();

  mutable std::mutex mu_;
  EmulatedServos bus_;
  std::string link_path_, control_path_, state_path_;
  int master_ = -1;
  int slave_ = -1;  // kept open so the master never sees a hang-up between driver opens
  int control_ = -1;
  std::string slave_path_;
  std::string control_buffer_;
  int64_t last_state_us_ = 0;
};

/// Monotonic microseconds (the emulator's clock).
int64_t MonotonicUs();

}  // namespace hexapod::servo::emu
