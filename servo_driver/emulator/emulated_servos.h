#pragma once

// A fake DYNAMIXEL bus: N XL430-W250 servos answering Protocol 2.0 instruction packets
// from their control table, each moved by the XL430 model of servo_model/ (the simulator's
// too), the bus watchdog, and error injection. Pure: bytes in, bytes out, time passed in
// (microseconds on any monotonic clock). The pty shell (pty_emulator.h) puts it on a tty.
//
// What is emulated (addresses of control_table.h): Ping (also broadcast), Read, Write,
// Sync Read, Sync Write, Bulk Read, Reboot; EEPROM writes refused while torque is on
// (Access Error); read-only addresses refused (Access Error); goal positions outside the
// position limits refused (Data Limit Error); Status Return Level; Return Delay Time is
// stored but not waited for (a pty has no wire time); Hardware Error Status with the
// Shutdown mask cutting torque and the status packets' alert bit; the Bus Watchdog (while
// torque is on, no instruction for longer than its time -> the servo stops, holds where it
// is, ignores goal positions and reads -1 until 0 is written). A packet with a bad CRC
// addressed to a servo gets a status with CRC Error. What is not: Reg Write/Action, Bulk
// Write, indirect addresses, profiles, operating modes other than position control.

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "servo_driver/control_table.h"
#include "servo_driver/emulator/load_model.h"
#include "servo_driver/protocol.h"
#include "servo_model/servo_model.h"

namespace hexapod::servo::emu {

/// Constant parameters of every emulated servo.
struct ServoModel {
  servo_model::Params servo;  // the position loop and motor (angles: servo shaft radians)
  int initial_ticks = 2048;   // present position at power-up
  double voltage_v = 11.1;
  double temperature_c = 35.0;
  uint8_t firmware_version = 46;
  int64_t boot_time_us = 50000;  // after a Reboot the servo is silent this long
  // Power-up (and reboot) gains of the position loop: the factory's (false) or `servo`'s, a
  // robot whose servos were set up with them (hexapod-servo --identify measures those).
  bool servo_gains_at_power_up = false;
};

class EmulatedServo {
 public:
  EmulatedServo(uint8_t id, const ServoModel& model, int initial_ticks, int64_t now_us);

  uint8_t id() const { return id_; }
  /// Advances the dynamics and the watchdog to `now_us` (never backwards).
  void Advance(int64_t now_us);
  /// Notes an instruction addressed to this servo (feeds the bus watchdog).
  void NoteInstruction(int64_t now_us);

  /// Reads `length` bytes at `address` into `out`; returns the processing error (0 = ok).
  uint8_t Read(uint16_t address, uint16_t length, dxl::Bytes* out) const;
  /// A Write from the bus, with the servo's access rules; returns the processing error.
  uint8_t Write(uint16_t address, std::span<const uint8_t> data);
  /// Reboots: RAM back to defaults (torque off, errors cleared), silent for the boot time.
  void Reboot(int64_t now_us);
  bool Booting(int64_t now_us) const { return now_us < boot_until_us_; }

  /// The error byte of this servo's status packets (alert bit while a hardware error is set).
  uint8_t StatusErrorBits() const;

  /// Raw control-table access (no access rules), for tests and injection.
  int64_t Get(const xl430::Field& field) const;
  void Set(const xl430::Field& field, int64_t value);

  /// Sets Hardware Error Status bits; bits in the Shutdown mask cut the torque.
  void InjectHardwareError(uint8_t bits);

  double position_ticks() const;
  /// The external torque on the horn from now on (N m, + turns towards more ticks).
  void SetLoad(double load_nm) { load_nm_ = load_nm; }

 private:
  void ResetRam();
  void UpdatePresentFields();

  uint8_t id_;
  ServoModel model_;
  std::array<uint8_t, xl430::kTableSize> table_{};
  servo_model::State state_;
  double load_nm_ = 0;
  int64_t now_us_;
  int64_t last_instruction_us_;
  int64_t boot_until_us_ = 0;
};

/// Injected faults of one servo.
struct Faults {
  bool silent = false;    // cut off the bus: hears nothing, answers nothing
  int bad_crc = 0;        // the next N replies carry a wrong CRC (-1: all)
  int short_replies = 0;  // the next N replies lose their last 3 bytes (-1: all)
};

class EmulatedServos {
 public:
  /// Servos with `ids` (each 0..252, unique), all at `model.initial_ticks` (or the
  /// per-servo `initial_ticks` when given, same length as `ids`).
  EmulatedServos(const std::vector<uint8_t>& ids, const ServoModel& model, int64_t now_us,
                 const std::vector<int>& initial_ticks = {});

  /// Takes the bytes the controller sent; returns everything the servos answer, in order.
  dxl::Bytes Receive(std::span<const uint8_t> bytes, int64_t now_us);
  /// Advances every servo to `now_us` (call now and then when no bytes arrive).
  void Advance(int64_t now_us);
  /// From now on every Advance first loads each servo with `load`'s torque at the present
  /// positions (null: no load, the default), in steps of at most load->max_step_us() when
  /// it asks for them.
  void SetLoadModel(std::shared_ptr<LoadModel> load) { load_ = std::move(load); }
  /// Forgets half-received bytes (a new pty: the line was cut).
  void ResetLine() { parser_.Reset(); }

  EmulatedServo* Servo(uint8_t id);
  const std::vector<EmulatedServo>& servos() const { return servos_; }
  Faults* FaultsOf(uint8_t id);

  /// Bytes written before the next reply (line noise).
  void InjectGarbage(const dxl::Bytes& bytes) {
    garbage_.insert(garbage_.end(), bytes.begin(), bytes.end());
  }

  /// A JSON object with every servo's state and the bus counters (for tests and --dump).
  std::string DumpJson() const;

  int64_t packets() const { return packets_; }
  int64_t crc_errors() const { return crc_errors_; }

 private:
  void Handle(const dxl::Packet& packet, int64_t now_us, dxl::Bytes* out);
  void Reply(size_t index, uint8_t error, std::span<const uint8_t> data, int64_t now_us,
             dxl::Bytes* out);
  int IndexOf(uint8_t id) const;
  bool Hears(size_t index, int64_t now_us) const;

  void ApplyLoad(int64_t now_us);

  std::vector<EmulatedServo> servos_;
  std::vector<Faults> faults_;
  std::shared_ptr<LoadModel> load_;
  int64_t now_us_;  // where the last Advance left the servos
  dxl::StreamParser parser_;
  dxl::Bytes garbage_;
  int64_t packets_ = 0;
  int64_t crc_errors_ = 0;
};

}  // namespace hexapod::servo::emu
