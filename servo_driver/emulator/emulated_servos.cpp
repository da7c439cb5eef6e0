#include "servo_driver/emulator/emulated_servos.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <numbers>

namespace hexapod::servo::emu {
namespace {

namespace xl = xl430;
namespace err = dxl::error;
namespace ins = dxl::instruction;

constexpr double kTicksPerRad = xl::kTicksPerRevolution / (2.0 * std::numbers::pi);

[[noreturn]] void Demand(const char* what) {
  std::fprintf(stderr, "servo_driver/emulator: broken invariant: %s\n", what);
  std::abort();
}

// Which addresses a Write may touch (XL430-W250 control table); the rest are read-only or
// undefined.
bool Writable(uint16_t a) {
  return (a >= 7 && a <= 13) || (a >= 20 && a <= 27) || (a >= 31 && a <= 37) ||
         (a >= 44 && a <= 55) || a == 60 || a == 63 || (a >= 64 && a <= 65) || a == 68 ||
         (a >= 76 && a <= 85) || (a >= 88 && a <= 91) || a == 98 || (a >= 100 && a <= 101) ||
         (a >= 104 && a <= 119) || (a >= 168 && a <= 255);
}

bool Overlaps(uint16_t address, size_t length, const xl::Field& f) {
  return address < f.address + f.size && f.address < address + length;
}

}  // namespace

EmulatedServo::EmulatedServo(uint8_t id, const ServoModel& model, int initial_ticks, int64_t now_us)
    : id_(id),
      model_(model),
      state_(servo_model::AtRest(initial_ticks / kTicksPerRad)),
      now_us_(now_us),
      last_instruction_us_(now_us) {
  Set(xl::kModelNumber, xl::kModelNumberXl430W250);
  Set(xl::kFirmwareVersion, model.firmware_version);
  Set(xl::kId, id);
  Set(xl::kBaudRate, xl::kBaudRate1Mbps);
  Set(xl::kReturnDelayTime, 250);
  Set(xl::kOperatingMode, 3);
  Set(xl::kTemperatureLimit, 72);
  Set(xl::kMaxVoltageLimit, 140);
  Set(xl::kMinVoltageLimit, 60);
  Set(xl::kPwmLimit, model.servo.pwm_limit);
  Set(xl::kVelocityLimit, 265);
  Set(xl::kMaxPositionLimit, xl::kMaxGoalTicks);
  Set(xl::kMinPositionLimit, 0);
  Set(xl::kShutdown, xl::kDefaultShutdown);
  ResetRam();
}

void EmulatedServo::ResetRam() {
  std::fill(table_.begin() + xl::kEepromEnd, table_.end(), 0);
  Set(xl::kStatusReturnLevel, 2);
  if (model_.servo_gains_at_power_up) {
    Set(xl::kPositionDGain, model_.servo.d_gain);
    Set(xl::kPositionIGain, model_.servo.i_gain);
    Set(xl::kPositionPGain, model_.servo.p_gain);
    Set(xl::kFeedforward2ndGain, model_.servo.ff2_gain);
    Set(xl::kFeedforward1stGain, model_.servo.ff1_gain);
  } else {
    Set(xl::kPositionDGain, xl::kFactoryPositionDGain);
    Set(xl::kPositionIGain, xl::kFactoryPositionIGain);
    Set(xl::kPositionPGain, xl::kFactoryPositionPGain);
  }
  state_ = servo_model::AtRest(state_.output_rad);
  Set(xl::kGoalPosition, std::lround(position_ticks()));
  UpdatePresentFields();
}

void EmulatedServo::Reboot(int64_t now_us) {
  Advance(now_us);
  ResetRam();
  boot_until_us_ = now_us + model_.boot_time_us;
  last_instruction_us_ = now_us;
}

int64_t EmulatedServo::Get(const xl::Field& f) const {
  return dxl::DecodeValue(table_, f.address, f.size, f.is_signed);
}

void EmulatedServo::Set(const xl::Field& f, int64_t value) {
  const dxl::Bytes b = dxl::EncodeValue(value, f.size);
  std::copy(b.begin(), b.end(), table_.begin() + f.address);
}

uint8_t EmulatedServo::StatusErrorBits() const {
  return Get(xl::kHardwareErrorStatus) != 0 ? err::kAlert : 0;
}

void EmulatedServo::InjectHardwareError(uint8_t bits) {
  Set(xl::kHardwareErrorStatus, Get(xl::kHardwareErrorStatus) | bits);
  if (bits & Get(xl::kShutdown)) Set(xl::kTorqueEnable, 0);
}

void EmulatedServo::NoteInstruction(int64_t now_us) { last_instruction_us_ = now_us; }

double EmulatedServo::position_ticks() const { return state_.output_rad * kTicksPerRad; }

void EmulatedServo::Advance(int64_t now_us) {
  if (now_us <= now_us_) return;
  const bool torque = Get(xl::kTorqueEnable) == 1;
  // Bus watchdog: armed while torque is on; trips when the controller went quiet too long.
  const int64_t watchdog = Get(xl::kBusWatchdog);
  if (torque && watchdog > 0 &&
      now_us - last_instruction_us_ > static_cast<int64_t>(watchdog) * 20000) {
    Set(xl::kBusWatchdog, -1);
    Set(xl::kGoalPosition, std::lround(position_ticks()));
  }
  if (torque) {
    // The loop runs with the gains in the control table (the driver writes them).
    servo_model::Params p = model_.servo;
    p.d_gain = static_cast<int>(Get(xl::kPositionDGain));
    p.i_gain = static_cast<int>(Get(xl::kPositionIGain));
    p.p_gain = static_cast<int>(Get(xl::kPositionPGain));
    p.ff2_gain = static_cast<int>(Get(xl::kFeedforward2ndGain));
    p.ff1_gain = static_cast<int>(Get(xl::kFeedforward1stGain));
    p.pwm_limit =
        static_cast<int>(std::min<int64_t>(Get(xl::kPwmLimit), servo_model::kPwmFullScale));
    const double goal_rad = static_cast<double>(Get(xl::kGoalPosition)) / kTicksPerRad;
    servo_model::Step(p, goal_rad, load_nm_, (now_us - now_us_) * 1e-6, &state_);
  } else {
    state_ = servo_model::AtRest(state_.output_rad);  // limp: no gravity moves it here
  }
  now_us_ = now_us;
  UpdatePresentFields();
}

void EmulatedServo::UpdatePresentFields() {
  const servo_model::Params& p = model_.servo;
  Set(xl::kPresentLoad, servo_model::PresentLoad(p, state_.torque_nm));
  Set(xl::kPresentPwm, std::lround(state_.pwm));
  Set(xl::kPresentVelocity, std::lround(state_.velocity_rad_s / xl::kVelocityUnitRadPerS));
  Set(xl::kPresentPosition, std::lround(position_ticks()));
  Set(xl::kMoving, std::abs(state_.velocity_rad_s * kTicksPerRad) > 1.0 ? 1 : 0);
  Set(xl::kRealtimeTick, (now_us_ / 1000) % 32768);
  Set(xl::kPresentInputVoltage, std::lround(model_.voltage_v / xl::kVoltageUnitV));
  Set(xl::kPresentTemperature, std::lround(model_.temperature_c));
}

uint8_t EmulatedServo::Read(uint16_t address, uint16_t length, dxl::Bytes* out) const {
  if (length == 0) return err::kDataLength;
  if (static_cast<size_t>(address) + length > table_.size()) return err::kAccess;
  out->assign(table_.begin() + address, table_.begin() + address + length);
  return 0;
}

uint8_t EmulatedServo::Write(uint16_t address, std::span<const uint8_t> data) {
  if (data.empty()) return err::kDataLength;
  if (static_cast<size_t>(address) + data.size() > table_.size()) return err::kAccess;
  const bool torque = Get(xl::kTorqueEnable) == 1;
  for (size_t i = 0; i < data.size(); ++i) {
    const uint16_t a = static_cast<uint16_t>(address + i);
    if (!Writable(a)) return err::kAccess;
    if (a < xl::kEepromEnd && torque) return err::kAccess;  // EEPROM is locked under torque
  }
  // Multi-byte fields must be written whole.
  for (const xl::Field& f : {xl::kGoalPosition, xl::kProfileVelocity, xl::kMaxPositionLimit,
                             xl::kMinPositionLimit, xl::kVelocityLimit}) {
    if (Overlaps(address, data.size(), f) &&
        (address > f.address || address + data.size() < f.address + f.size)) {
      return err::kDataLength;
    }
  }
  // Values checked before anything is changed.
  auto value_of = [&](const xl::Field& f) {
    return dxl::DecodeValue(data, f.address - address, f.size, f.is_signed);
  };
  if (Overlaps(address, data.size(), xl::kGoalPosition)) {
    const int64_t goal = value_of(xl::kGoalPosition);
    if (goal < Get(xl::kMinPositionLimit) || goal > Get(xl::kMaxPositionLimit)) {
      return err::kDataLimit;
    }
    // A tripped watchdog freezes the goal until the watchdog is cleared.
    if (Get(xl::kBusWatchdog) == -1) return err::kResultFail;
  }
  if (Overlaps(address, data.size(), xl::kTorqueEnable)) {
    const int64_t t = value_of(xl::kTorqueEnable);
    if (t > 1) return err::kDataRange;
    if (t == 1 && (Get(xl::kHardwareErrorStatus) & Get(xl::kShutdown))) return err::kResultFail;
  }
  if (Overlaps(address, data.size(), xl::kBusWatchdog)) {
    const int64_t w = value_of(xl::kBusWatchdog);
    if (w < 0) return err::kDataRange;
  }
  std::copy(data.begin(), data.end(), table_.begin() + address);
  if (Overlaps(address, data.size(), xl::kTorqueEnable) && Get(xl::kTorqueEnable) == 1 && !torque) {
    last_instruction_us_ = now_us_;  // the watchdog counts from torque-on
  }
  UpdatePresentFields();
  return 0;
}

EmulatedServos::EmulatedServos(const std::vector<uint8_t>& ids, const ServoModel& model,
                               int64_t now_us, const std::vector<int>& initial_ticks)
    : now_us_(now_us) {
  if (!initial_ticks.empty() && initial_ticks.size() != ids.size()) {
    Demand("initial_ticks must be empty or one per id");
  }
  for (size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] > dxl::kMaxId) Demand("servo id above 252");
    if (IndexOf(ids[i]) >= 0) Demand("duplicate servo id");
    servos_.emplace_back(ids[i], model,
                         initial_ticks.empty() ? model.initial_ticks : initial_ticks[i], now_us);
    faults_.emplace_back();
  }
}

int EmulatedServos::IndexOf(uint8_t id) const {
  for (size_t i = 0; i < servos_.size(); ++i) {
    if (servos_[i].id() == id) return static_cast<int>(i);
  }
  return -1;
}

EmulatedServo* EmulatedServos::Servo(uint8_t id) {
  const int i = IndexOf(id);
  return i < 0 ? nullptr : &servos_[i];
}

Faults* EmulatedServos::FaultsOf(uint8_t id) {
  const int i = IndexOf(id);
  return i < 0 ? nullptr : &faults_[i];
}

void EmulatedServos::ApplyLoad(int64_t now_us) {
  if (!load_) return;
  std::array<double, kNumJoints> ticks{};
  std::array<EmulatedServo*, kNumJoints> servo{};
  for (int j = 0; j < kNumJoints; ++j) {
    servo[j] = Servo(load_->calibration().joints[j].id);
    if (!servo[j]) return;  // not the robot's 18: no load
    ticks[j] = servo[j]->position_ticks();
  }
  const std::array<double, kNumJoints> tau = load_->HornTorques(ticks, now_us);
  for (int j = 0; j < kNumJoints; ++j) servo[j]->SetLoad(tau[j]);
}

void EmulatedServos::Advance(int64_t now_us) {
  // A stiff load wants its torques recomputed between short runs of the servos.
  const int64_t step = load_ ? load_->max_step_us() : 0;
  int64_t t = now_us_;
  if (step > 0) {
    for (; t + step < now_us; t += step) {
      ApplyLoad(t);
      for (auto& s : servos_) s.Advance(t + step);
    }
  }
  ApplyLoad(t);
  for (auto& s : servos_) s.Advance(now_us);
  now_us_ = std::max(now_us_, now_us);
}

bool EmulatedServos::Hears(size_t index, int64_t now_us) const {
  return !faults_[index].silent && !servos_[index].Booting(now_us);
}

dxl::Bytes EmulatedServos::Receive(std::span<const uint8_t> bytes, int64_t now_us) {
  Advance(now_us);
  dxl::Bytes out;
  parser_.Feed(bytes);
  while (auto e = parser_.Next()) {
    if (e->type == dxl::StreamParser::EventType::kCrcError) {
      ++crc_errors_;
      const int i = IndexOf(e->packet.id);
      if (i >= 0 && Hears(i, now_us)) Reply(i, err::kCrc, {}, now_us, &out);
      continue;
    }
    if (e->type != dxl::StreamParser::EventType::kPacket) continue;
    if (e->packet.instruction == ins::kStatus) continue;  // another device's reply
    ++packets_;
    Handle(e->packet, now_us, &out);
  }
  return out;
}

void EmulatedServos::Reply(size_t i, uint8_t error, std::span<const uint8_t> data, int64_t,
                           dxl::Bytes* out) {
  dxl::Bytes packet = dxl::BuildStatus(servos_[i].id(), error | servos_[i].StatusErrorBits(), data);
  Faults& f = faults_[i];
  if (f.bad_crc != 0) {
    packet.back() ^= 0x5A;
    if (f.bad_crc > 0) --f.bad_crc;
  } else if (f.short_replies != 0) {
    packet.resize(packet.size() - 3);
    if (f.short_replies > 0) --f.short_replies;
  }
  out->insert(out->end(), garbage_.begin(), garbage_.end());
  garbage_.clear();
  out->insert(out->end(), packet.begin(), packet.end());
}

void EmulatedServos::Handle(const dxl::Packet& p, int64_t now_us, dxl::Bytes* out) {
  const bool broadcast = p.id == dxl::kBroadcastId;
  const int target = IndexOf(p.id);
  if (!broadcast && target < 0) return;  // not for us
  // Every servo that hears the packet counts it for its watchdog.
  for (size_t i = 0; i < servos_.size(); ++i) {
    if ((broadcast || static_cast<int>(i) == target) && Hears(i, now_us)) {
      servos_[i].NoteInstruction(now_us);
    }
  }
  auto level = [&](size_t i) { return servos_[i].Get(xl430::kStatusReturnLevel); };
  const std::span<const uint8_t> prm(p.params);
  auto u16 = [&](size_t at) { return static_cast<uint16_t>(prm[at] | (prm[at + 1] << 8)); };

  switch (p.instruction) {
    case ins::kPing: {
      for (size_t i = 0; i < servos_.size(); ++i) {
        if (!(broadcast || static_cast<int>(i) == target) || !Hears(i, now_us)) continue;
        dxl::Bytes data;
        servos_[i].Read(xl430::kModelNumber.address, 2, &data);
        data.push_back(static_cast<uint8_t>(servos_[i].Get(xl430::kFirmwareVersion)));
        Reply(i, 0, data, now_us, out);
      }
      return;
    }
    case ins::kRead: {
      if (broadcast || !Hears(target, now_us)) return;
      dxl::Bytes data;
      uint8_t e = err::kDataLength;
      if (prm.size() == 4) e = servos_[target].Read(u16(0), u16(2), &data);
      if (level(target) >= 1) Reply(target, e, e ? dxl::Bytes{} : data, now_us, out);
      return;
    }
    case ins::kWrite: {
      if (broadcast) {
        if (prm.size() >= 3) {
          for (size_t i = 0; i < servos_.size(); ++i) {
            if (Hears(i, now_us)) servos_[i].Write(u16(0), prm.subspan(2));
          }
        }
        return;
      }
      if (!Hears(target, now_us)) return;
      const uint8_t e =
          prm.size() >= 3 ? servos_[target].Write(u16(0), prm.subspan(2)) : err::kDataLength;
      if (level(target) >= 2) Reply(target, e, {}, now_us, out);
      return;
    }
    case ins::kReboot: {
      for (size_t i = 0; i < servos_.size(); ++i) {
        if (!(broadcast || static_cast<int>(i) == target) || !Hears(i, now_us)) continue;
        if (!broadcast && level(i) >= 2) Reply(i, 0, {}, now_us, out);
        servos_[i].Reboot(now_us);
      }
      return;
    }
    case ins::kSyncRead: {
      if (!broadcast || prm.size() < 5) return;
      const uint16_t address = u16(0), length = u16(2);
      for (size_t k = 4; k < prm.size(); ++k) {
        const int i = IndexOf(prm[k]);
        if (i < 0 || !Hears(i, now_us) || level(i) < 1) continue;
        dxl::Bytes data;
        const uint8_t e = servos_[i].Read(address, length, &data);
        Reply(i, e, e ? dxl::Bytes{} : data, now_us, out);
      }
      return;
    }
    case ins::kSyncWrite: {
      if (!broadcast || prm.size() < 4) return;
      const uint16_t address = u16(0), length = u16(2);
      if (length == 0 || (prm.size() - 4) % (1u + length) != 0) return;
      for (size_t k = 4; k + 1 + length <= prm.size(); k += 1u + length) {
        const int i = IndexOf(prm[k]);
        if (i < 0 || !Hears(i, now_us)) continue;
        servos_[i].Write(address, prm.subspan(k + 1, length));
      }
      return;
    }
    case ins::kBulkRead: {
      if (!broadcast || prm.empty() || prm.size() % 5 != 0) return;
      for (size_t k = 0; k + 5 <= prm.size(); k += 5) {
        const int i = IndexOf(prm[k]);
        if (i < 0 || !Hears(i, now_us) || level(i) < 1) continue;
        dxl::Bytes data;
        const uint8_t e = servos_[i].Read(u16(k + 1), u16(k + 3), &data);
        Reply(i, e, e ? dxl::Bytes{} : data, now_us, out);
      }
      return;
    }
    default:
      if (!broadcast && Hears(target, now_us)) Reply(target, err::kInstruction, {}, now_us, out);
      return;
  }
}

std::string EmulatedServos::DumpJson() const {
  nlohmann::json j;
  j["packets"] = packets_;
  j["crc_errors"] = crc_errors_;
  nlohmann::json servos = nlohmann::json::array();
  for (size_t i = 0; i < servos_.size(); ++i) {
    const auto& s = servos_[i];
    servos.push_back({{"id", s.id()},
                      {"torque_enable", s.Get(xl430::kTorqueEnable)},
                      {"goal_position", s.Get(xl430::kGoalPosition)},
                      {"present_position", s.Get(xl430::kPresentPosition)},
                      {"position_ticks", s.position_ticks()},
                      {"present_load", s.Get(xl430::kPresentLoad)},
                      {"hardware_error", s.Get(xl430::kHardwareErrorStatus)},
                      {"bus_watchdog", s.Get(xl430::kBusWatchdog)},
                      {"return_delay", s.Get(xl430::kReturnDelayTime)},
                      {"silent", faults_[i].silent},
                      {"bad_crc", faults_[i].bad_crc},
                      {"short_replies", faults_[i].short_replies}});
  }
  j["servos"] = servos;
  return j.dump();
}

}  // namespace hexapod::servo::emu
