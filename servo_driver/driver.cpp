#include "servo_driver/driver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "servo_driver/control_table.h"

namespace hexapod::servo {
namespace {

namespace xl = xl430;

// One Sync Read covers Present Load (126, 2), Present Velocity (128, 4) and Present
// Position (132, 4).
constexpr uint16_t kFeedbackAddress = xl::kPresentLoad.address;
constexpr uint16_t kFeedbackLength =
    xl::kPresentPosition.address + xl::kPresentPosition.size - xl::kPresentLoad.address;
static_assert(kFeedbackLength == 10);
// Present Input Voltage (144, 2) and Present Temperature (146, 1).
constexpr uint16_t kHealthAddress = xl::kPresentInputVoltage.address;
constexpr uint16_t kHealthLength = 3;
// A present position outside this range is not a position-mode reading: reject it.
constexpr int64_t kMinPlausibleTicks = -xl::kTicksPerRevolution;
constexpr int64_t kMaxPlausibleTicks = 2 * xl::kTicksPerRevolution - 1;

std::string Hex(int v) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", v & 0xFF);
  return buf;
}

std::string HardwareErrorText(int bits) {
  std::string s;
  auto add = [&](int bit, const char* what) {
    if (bits & bit) s += std::string(s.empty() ? "" : ", ") + what;
  };
  add(xl::hw_error::kInputVoltage, "input voltage");
  add(xl::hw_error::kOverheating, "overheating");
  add(xl::hw_error::kMotorEncoder, "motor encoder");
  add(xl::hw_error::kElectricalShock, "electrical shock");
  add(xl::hw_error::kOverload, "overload");
  return s.empty() ? "unknown bits" : s;
}

std::vector<dxl::SyncWriteEntry> SameValue(std::span<const uint8_t> ids, int64_t value,
                                           uint16_t size) {
  std::vector<dxl::SyncWriteEntry> entries;
  for (uint8_t id : ids) entries.push_back({id, dxl::EncodeValue(value, size)});
  return entries;
}

const char* ActionName(FaultAction a) {
  switch (a) {
    case FaultAction::kReport:
      return "report only";
    case FaultAction::kHold:
      return "hold";
    case FaultAction::kTorqueOff:
      return "torque off";
  }
  return "?";
}

}  // namespace

TimeoutAction ParseTimeoutAction(const std::string& text) {
  if (text == "hold") return TimeoutAction::kHold;
  if (text == "torque_off") return TimeoutAction::kTorqueOff;
  throw std::invalid_argument("timeout action must be hold or torque_off, got '" + text + "'");
}

FaultAction ParseFaultAction(const std::string& text) {
  if (text == "report") return FaultAction::kReport;
  if (text == "hold") return FaultAction::kHold;
  if (text == "torque_off") return FaultAction::kTorqueOff;
  throw std::invalid_argument("fault action must be report, hold or torque_off, got '" + text +
                              "'");
}

const char* StateName(DriverState state) {
  switch (state) {
    case DriverState::kStarting:
      return "starting";
    case DriverState::kRamping:
      return "ramping";
    case DriverState::kTracking:
      return "tracking";
    case DriverState::kHolding:
      return "holding";
    case DriverState::kTorqueOff:
      return "torque_off";
    case DriverState::kEstop:
      return "estop";
  }
  return "?";
}

ServoDriver::ServoDriver(const RobotDescription& robot, const Calibration& calibration,
                         const DriverConfig& config, ServoBus& bus, const BusTiming& timing)
    : robot_(robot), cal_(calibration), config_(config), bus_(bus), client_(bus, timing) {
  auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  if (config_.max_speed_rad_s <= 0) config_.max_speed_rad_s = robot_.servo.no_load_speed_rad_s;
  if (!std::isfinite(config_.max_speed_rad_s) || config_.max_speed_rad_s <= 0) {
    bad("max speed must be > 0 rad/s");
  }
  if (!(config_.ramp_time_s >= 0) || !std::isfinite(config_.ramp_time_s)) {
    bad("ramp time must be >= 0 s");
  }
  if (!(config_.command_timeout_s > 0) || !std::isfinite(config_.command_timeout_s)) {
    bad("command timeout must be > 0 s");
  }
  if (config_.status_every_n_cycles < 1) bad("status period must be >= 1 cycle");
  if (config_.lost_after_missed < 1) bad("lost-after must be >= 1 missed reply");
  if (config_.bus_watchdog_20ms < 0 || config_.bus_watchdog_20ms > 127) {
    bad("bus watchdog must be 0..127 (x 20 ms)");
  }
  if (config_.return_delay_2us < -1 || config_.return_delay_2us > 254) {
    bad("return delay must be -1 (leave) or 0..254 (x 2 us)");
  }
  if (!(config_.retry_interval_s > 0)) bad("retry interval must be > 0 s");
  for (int j = 0; j < kNumJoints; ++j) {
    status_.servos[j].id = cal_.joints[j].id;
    goal_[j] = cal_.joints[j].Clamp(0.0);
  }
}

void ServoDriver::Event(const std::string& text) {
  events_.push_back(text);
  status_.last_event = text;
}

bool ServoDriver::Fresh(int64_t now_us) const {
  return have_command_ &&
         now_us - command_rx_us_ <= static_cast<int64_t>(config_.command_timeout_s * 1e6);
}

std::vector<uint8_t> ServoDriver::ActiveIds() const {
  std::vector<uint8_t> ids;
  for (const auto& s : status_.servos) {
    if (!s.lost) ids.push_back(s.id);
  }
  return ids;
}

bool ServoDriver::OnCommand(const JointCommand& command, int64_t now_us) {
  ++status_.commands_received;
  if (!command.torque_enable) {
    if (!estop_requested_)
      Event("e-stop requested (command tick " + std::to_string(command.tick) + ")");
    estop_requested_ = true;
    have_command_ = true;
    command_rx_us_ = now_us;
    return true;
  }
  // The controller's output guard keeps every joint within the description's limits; a
  // command beyond them comes from somewhere else: refused whole, not clamped, so that no
  // part of it moves a servo.
  for (int j = 0; j < kNumJoints; ++j) {
    const auto check = robot_.CheckCommandedJoint(j, command.position[j]);
    if (check == RobotDescription::CommandedJoint::kOk) continue;
    ++status_.commands_rejected;
    const int64_t n = status_.commands_rejected;
    if (n == 1 || n % 100 == 0) {
      Event("rejected command tick " + std::to_string(command.tick) + ": " + JointName(j) + " " +
            CommandedJointProblem(check) + " (" + std::to_string(n) + " rejected so far)");
    }
    return false;
  }
  JointCommand c = command;
  bool clamped = false;
  for (int j = 0; j < kNumJoints; ++j) {
    const double v = cal_.joints[j].Clamp(c.position[j]);
    clamped = clamped || v != c.position[j];
    c.position[j] = v;
  }
  if (clamped) ++status_.commands_clamped;
  if (estop_requested_) Event("e-stop released (command tick " + std::to_string(c.tick) + ")");
  estop_requested_ = false;
  command_ = c;
  have_command_ = true;
  command_rx_us_ = now_us;
  new_command_ = true;
  return true;
}

CycleOutput ServoDriver::Cycle(int64_t now_us) {
  CycleOutput out;
  double dt_s = last_cycle_us_ < 0 ? 0.0 : (now_us - last_cycle_us_) * 1e-6;
  dt_s = std::clamp(dt_s, 0.0, 0.1);  // a stalled process never earns a big step
  last_cycle_us_ = now_us;
  ++status_.cycles;
  if (rate_window_start_us_ < 0) rate_window_start_us_ = now_us;
  ++rate_window_cycles_;
  if (now_us - rate_window_start_us_ >= 1000000) {
    status_.cycle_rate_hz = rate_window_cycles_ * 1e6 / (now_us - rate_window_start_us_);
    rate_window_start_us_ = now_us;
    rate_window_cycles_ = 0;
  }
  const bool slow = status_.cycles % config_.status_every_n_cycles == 0;

  if (phase_ != Phase::kClosed && (client_.port_lost() || !bus_.IsOpen())) {
    const std::string why = bus_.last_error();
    bus_.Close();
    phase_ = Phase::kClosed;
    status_.port_open = false;
    status_.torque_enabled = false;
    status_.state = DriverState::kStarting;
    next_retry_us_ = now_us + static_cast<int64_t>(config_.retry_interval_s * 1e6);
    Event("port lost (" + why + "), retrying every " + std::to_string(config_.retry_interval_s) +
          " s");
  }
  if (phase_ == Phase::kClosed && now_us >= next_retry_us_) {
    std::string error;
    if (bus_.Open(&error)) {
      client_.ClearPortLost();
      status_.port_open = true;
      last_open_error_.clear();
      EnterStartUp(now_us, "port open");
    } else {
      ++client_.mutable_counters().port_errors;
      if (error != last_open_error_) Event("cannot open the port: " + error + " (retrying)");
      last_open_error_ = error;
      next_retry_us_ = now_us + static_cast<int64_t>(config_.retry_interval_s * 1e6);
    }
  }
  // An e-stop cuts torque at once, also in the middle of a start-up that is waiting for
  // servos (those that answer may still have torque on from before).
  if (phase_ != Phase::kClosed && estop_requested_ && status_.state != DriverState::kEstop) {
    TorqueOff(DriverState::kEstop, "e-stop");
    phase_ = Phase::kRunning;
  }
  if (phase_ == Phase::kStartUp) {
    if (StartUp(now_us)) phase_ = Phase::kRunning;
  } else if (phase_ == Phase::kRunning) {
    Run(now_us, dt_s, &out);
    if (!client_.port_lost() && phase_ == Phase::kRunning) {
      ReadFeedback(&out);
      if (slow && !client_.port_lost()) SlowRead(now_us);
      if (!client_.port_lost()) HandleAlerts();
    }
  }
  out.feedback.cmd_tick = last_written_tick_;
  status_.counters = client_.counters();
  // Events since the last cycle, OnCommand's included.
  out.status_due = slow || !events_.empty();
  out.events = std::move(events_);
  events_.clear();
  return out;
}

void ServoDriver::EnterStartUp(int64_t now_us, const std::string& why) {
  phase_ = Phase::kStartUp;
  status_.state = DriverState::kStarting;
  next_retry_us_ = now_us;
  Event("start-up: " + why);
}

bool ServoDriver::StartUp(int64_t now_us) {
  if (now_us < next_retry_us_) return false;
  next_retry_us_ = now_us + static_cast<int64_t>(config_.retry_interval_s * 1e6);

  // Servos that reported a hardware error are rebooted (the only way to clear it), then
  // given the retry interval to boot.
  bool rebooted = false;
  for (auto& s : status_.servos) {
    if (s.hardware_error == 0) continue;
    Event("rebooting servo " + std::to_string(s.id) + " to clear hardware error " +
          Hex(s.hardware_error));
    client_.Reboot(s.id);
    s.hardware_error = 0;
    rebooted = true;
  }
  if (client_.port_lost() || rebooted) return false;

  std::string missing;
  for (int j = 0; j < kNumJoints; ++j) {
    auto& s = status_.servos[j];
    const auto reply = client_.Ping(s.id);
    if (client_.port_lost()) return false;
    s.responding = reply.has_value();
    s.lost = !s.responding;
    s.missed = 0;
    if (!reply) {
      missing += (missing.empty() ? "" : ", ") + std::to_string(s.id) + " (" + JointName(j) + ")";
    } else if (dxl::DecodeValue(reply->data, 0, 2, false) != xl::kModelNumberXl430W250) {
      Event("servo " + std::to_string(s.id) + " is model " +
            std::to_string(dxl::DecodeValue(reply->data, 0, 2, false)) +
            ", not an XL430-W250 (1060): its control table is assumed to match");
    }
  }
  if (!missing.empty()) {
    Event("servos not answering: " + missing +
          (config_.require_all_servos ? "; waiting for them" : "; going on without them"));
    if (config_.require_all_servos) return false;
  }
  const std::vector<uint8_t> ids = ActiveIds();
  if (ids.empty()) return false;

  // A tripped watchdog refuses goal writes until cleared.
  client_.SyncWrite(xl::kBusWatchdog.address, 1, SameValue(ids, 0, 1));

  if (config_.return_delay_2us >= 0) {
    const auto torque = client_.SyncRead(xl::kTorqueEnable.address, 1, ids);
    const auto delay = client_.SyncRead(xl::kReturnDelayTime.address, 1, ids);
    int slowest = config_.return_delay_2us;
    for (size_t k = 0; k < ids.size(); ++k) {
      if (!delay[k]) continue;
      const int now_value = delay[k]->data[0];
      if (now_value == config_.return_delay_2us) continue;
      const uint8_t value[] = {static_cast<uint8_t>(config_.return_delay_2us)};
      if (torque[k] && torque[k]->data[0] == 0 &&
          client_.Write(ids[k], xl::kReturnDelayTime.address, value)) {
        continue;
      }
      slowest = std::max(slowest, now_value);
      Event("servo " + std::to_string(ids[k]) + ": Return Delay Time left at " +
            std::to_string(now_value) + " (EEPROM is locked while torque is on)");
    }
    BusTiming t = client_.timing();
    t.return_delay_us = slowest * xl::kReturnDelayUnitUs;
    client_.set_timing(t);
  }

  const auto present = client_.SyncRead(xl::kPresentPosition.address, 4, ids);
  if (client_.port_lost()) return false;
  std::array<double, kNumJoints> start = goal_;
  for (size_t k = 0; k < ids.size(); ++k) {
    const int j = cal_.JointOfId(ids[k]);
    if (!present[k]) {
      Event("start-up: no present position from servo " + std::to_string(ids[k]) + "; retrying");
      return false;
    }
    const int64_t ticks = dxl::DecodeValue(present[k]->data, 0, 4, true);
    if (ticks < kMinPlausibleTicks || ticks > kMaxPlausibleTicks) {
      ++client_.mutable_counters().malformed;
      Event("start-up: servo " + std::to_string(ids[k]) + " reports position " +
            std::to_string(ticks) + " ticks; retrying");
      return false;
    }
    const double rad = cal_.joints[j].TicksToRad(ticks);
    start[j] = cal_.joints[j].Clamp(rad);
    if (start[j] != rad) {
      Event(JointName(j) + " is at " + std::to_string(rad) +
            " rad, outside its limits: torque-on "
            "moves it to " +
            std::to_string(start[j]) + " rad");
    }
  }
  goal_ = start;
  WriteGoals(goal_);
  client_.SyncWrite(xl::kTorqueEnable.address, 1, SameValue(ids, 1, 1));
  const auto torque = client_.SyncRead(xl::kTorqueEnable.address, 1, ids);
  if (client_.port_lost()) return false;
  for (size_t k = 0; k < ids.size(); ++k) {
    if (torque[k] && torque[k]->data[0] == 1) continue;
    const int j = cal_.JointOfId(ids[k]);
    Event("start-up: servo " + std::to_string(ids[k]) + " did not enable torque; retrying");
    if (const auto hw = client_.Read(ids[k], xl::kHardwareErrorStatus.address, 1);
        hw && hw->data[0]) {
      NoteHardwareError(j, hw->data[0]);
    }
    return false;
  }
  if (config_.bus_watchdog_20ms > 0) {
    client_.SyncWrite(xl::kBusWatchdog.address, 1, SameValue(ids, config_.bus_watchdog_20ms, 1));
  }
  if (client_.port_lost()) return false;

  status_.torque_enabled = true;
  ramp_from_ = goal_;
  timed_out_ = false;
  restart_requested_ = false;
  if (Fresh(now_us) && !estop_requested_ && !status_.fault_latched) {
    status_.state = DriverState::kRamping;
    ramp_start_us_ = now_us;
    Event("torque on; ramping from the present pose to the command over " +
          std::to_string(config_.ramp_time_s) + " s");
  } else {
    status_.state = DriverState::kHolding;
    Event("torque on; holding the present pose until commands arrive");
  }
  return true;
}

void ServoDriver::TorqueOff(DriverState state, const std::string& why) {
  client_.SyncWrite(xl::kTorqueEnable.address, 1, SameValue(ActiveIds(), 0, 1));
  status_.torque_enabled = false;
  status_.state = state;
  Event("torque off: " + why);
}

void ServoDriver::Fault(const std::string& why) {
  if (config_.fault_action == FaultAction::kReport) {
    Event("fault: " + why + " (fault action: report only)");
    return;
  }
  if (!status_.fault_latched) {
    Event("fault: " + why + " -> " + ActionName(config_.fault_action) +
          " until an e-stop is sent and released");
  }
  status_.fault_latched = true;
  if (status_.state == DriverState::kEstop || status_.state == DriverState::kStarting) return;
  if (config_.fault_action == FaultAction::kTorqueOff) {
    if (status_.state != DriverState::kTorqueOff) TorqueOff(DriverState::kTorqueOff, "fault");
  } else {
    status_.state = DriverState::kHolding;
  }
}

bool ServoDriver::WriteGoals(const std::array<double, kNumJoints>& goals) {
  std::vector<dxl::SyncWriteEntry> entries;
  for (int j = 0; j < kNumJoints; ++j) {
    if (status_.servos[j].lost) continue;
    entries.push_back(
        {cal_.joints[j].id, dxl::EncodeValue(cal_.joints[j].RadToTicks(goals[j]), 4)});
  }
  return client_.SyncWrite(xl::kGoalPosition.address, 4, entries);
}

void ServoDriver::Run(int64_t now_us, double dt_s, CycleOutput*) {
  const DriverState state = status_.state;
  if (estop_requested_) {
    if (state != DriverState::kEstop) TorqueOff(DriverState::kEstop, "e-stop");
    return;
  }
  if (state == DriverState::kEstop) {
    if (Fresh(now_us)) {
      status_.fault_latched = false;
      EnterStartUp(now_us, "e-stop released");
    }
    return;
  }
  if (restart_requested_) {
    restart_requested_ = false;
    EnterStartUp(now_us, restart_reason_);
    return;
  }
  if (status_.fault_latched) {
    if (config_.fault_action == FaultAction::kTorqueOff) {
      if (state != DriverState::kTorqueOff) TorqueOff(DriverState::kTorqueOff, "fault");
    } else {
      status_.state = DriverState::kHolding;
    }
    return;
  }
  if (!Fresh(now_us)) {
    if (state == DriverState::kRamping || state == DriverState::kTracking) {
      timed_out_ = true;
      const std::string why = "no command for " + std::to_string(config_.command_timeout_s) + " s";
      if (config_.timeout_action == TimeoutAction::kHold) {
        status_.state = DriverState::kHolding;
        Event(why + ": holding the last goal");
      } else {
        TorqueOff(DriverState::kTorqueOff, why);
      }
    }
    return;
  }
  // Fresh commands and no fault.
  if (state == DriverState::kTorqueOff) {
    EnterStartUp(now_us, "commands resumed after a timeout with torque off");
    return;
  }
  if (state == DriverState::kHolding) {
    ramp_from_ = goal_;
    ramp_start_us_ = now_us;
    status_.state = DriverState::kRamping;
    Event(std::string(timed_out_ ? "commands resumed" : "commands arrived") +
          ": ramping from the held pose over " + std::to_string(config_.ramp_time_s) + " s");
    timed_out_ = false;
  }
  std::array<double, kNumJoints> desired = command_.position;
  if (status_.state == DriverState::kRamping) {
    const double a = config_.ramp_time_s > 0
                         ? std::min(1.0, (now_us - ramp_start_us_) * 1e-6 / config_.ramp_time_s)
                         : 1.0;
    for (int j = 0; j < kNumJoints; ++j) {
      desired[j] = ramp_from_[j] + a * (command_.position[j] - ramp_from_[j]);
    }
    if (a >= 1.0) {
      status_.state = DriverState::kTracking;
      Event("ramp done: tracking the commands");
    }
  }
  const double step = config_.max_speed_rad_s * dt_s;
  bool changed = false;
  for (int j = 0; j < kNumJoints; ++j) {
    const double next =
        cal_.joints[j].Clamp(goal_[j] + std::clamp(desired[j] - goal_[j], -step, step));
    changed = changed || cal_.joints[j].RadToTicks(next) != cal_.joints[j].RadToTicks(goal_[j]);
    goal_[j] = next;
  }
  if (changed || new_command_) {
    if (WriteGoals(goal_)) last_written_tick_ = command_.tick;
  }
  new_command_ = false;
}

void ServoDriver::ReadFeedback(CycleOutput* out) {
  const std::vector<uint8_t> ids = ActiveIds();
  if (ids.empty()) return;
  const auto replies = client_.SyncRead(kFeedbackAddress, kFeedbackLength, ids);
  if (client_.port_lost()) return;
  for (size_t k = 0; k < ids.size(); ++k) {
    const int j = cal_.JointOfId(ids[k]);
    ServoHealth& h = status_.servos[j];
    int64_t ticks = 0;
    if (replies[k]) ticks = dxl::DecodeValue(replies[k]->data, 6, 4, true);
    const bool plausible = ticks >= kMinPlausibleTicks && ticks <= kMaxPlausibleTicks;
    if (replies[k] && !plausible) ++client_.mutable_counters().malformed;
    if (!replies[k] || !plausible) {
      ++h.missed;
      h.responding = false;
      if (h.missed >= config_.lost_after_missed && !h.lost) {
        h.lost = true;
        Event("servo " + std::to_string(h.id) + " (" + JointName(j) +
              ") lost: " + std::to_string(h.missed) + " feedback reads in a row failed");
        Fault("servo " + std::to_string(h.id) + " lost");
      }
      continue;
    }
    const auto& d = replies[k]->data;
    const int64_t load = dxl::DecodeValue(d, 0, 2, true);
    const int64_t velocity = dxl::DecodeValue(d, 2, 4, true);
    h.missed = 0;
    h.responding = true;
    h.load = load * xl::kLoadUnitFraction;
    out->feedback.position[j] = cal_.joints[j].TicksToRad(ticks);
    out->feedback.velocity[j] = cal_.joints[j].VelocityToRadPerS(velocity);
    out->feedback.effort[j] = cal_.joints[j].LoadToNm(load, robot_.servo.stall_torque_nm);
    out->feedback.valid[j] = true;
  }
}

void ServoDriver::NoteHardwareError(int joint, int bits) {
  ServoHealth& h = status_.servos[joint];
  if (bits == h.hardware_error) return;
  h.hardware_error = bits;
  if (bits == 0) return;
  Event("servo " + std::to_string(h.id) + " (" + JointName(joint) + ") hardware error " +
        Hex(bits) + ": " + HardwareErrorText(bits));
  Fault("hardware error on servo " + std::to_string(h.id));
}

void ServoDriver::HandleAlerts() {
  for (uint8_t id : client_.TakeAlerts()) {
    const int j = cal_.JointOfId(id);
    if (j < 0 || status_.servos[j].hardware_error != 0) continue;
    const auto hw = client_.Read(id, xl::kHardwareErrorStatus.address, 1);
    if (client_.port_lost()) return;
    if (hw && hw->data[0] != 0) NoteHardwareError(j, hw->data[0]);
  }
}

void ServoDriver::SlowRead(int64_t) {
  const std::vector<uint8_t> ids = ActiveIds();
  if (!ids.empty()) {
    const auto hw = client_.SyncRead(xl::kHardwareErrorStatus.address, 1, ids);
    const auto wd = client_.SyncRead(xl::kBusWatchdog.address, 1, ids);
    const auto health = client_.SyncRead(kHealthAddress, kHealthLength, ids);
    if (client_.port_lost()) return;
    for (size_t k = 0; k < ids.size(); ++k) {
      const int j = cal_.JointOfId(ids[k]);
      ServoHealth& h = status_.servos[j];
      if (hw[k]) NoteHardwareError(j, hw[k]->data[0]);
      if (wd[k]) {
        h.bus_watchdog = static_cast<int>(dxl::DecodeValue(wd[k]->data, 0, 1, true));
        if (h.bus_watchdog == -1 && status_.torque_enabled && !restart_requested_) {
          Event("servo " + std::to_string(h.id) + " (" + JointName(j) +
                "): bus watchdog tripped (the bus was quiet too long); re-running start-up");
          restart_requested_ = true;
          restart_reason_ = "bus watchdog tripped on servo " + std::to_string(h.id);
        }
      }
      if (health[k]) {
        h.voltage_v = dxl::DecodeValue(health[k]->data, 0, 2, false) * xl::kVoltageUnitV;
        h.temperature_c = static_cast<double>(health[k]->data[2]);
      }
    }
  }
  // Lost servos get a ping; one that answers rejoins through a fresh start-up (its torque
  // and watchdog state are unknown), unless a fault is latched.
  for (int j = 0; j < kNumJoints; ++j) {
    ServoHealth& h = status_.servos[j];
    if (!h.lost) continue;
    if (!client_.Ping(h.id)) {
      if (client_.port_lost()) return;
      continue;
    }
    h.lost = false;
    h.missed = 0;
    h.responding = true;
    Event("servo " + std::to_string(h.id) + " (" + JointName(j) + ") answers again");
    if (!status_.fault_latched && !restart_requested_) {
      restart_requested_ = true;
      restart_reason_ = "servo " + std::to_string(h.id) + " is back";
    }
  }
}

}  // namespace hexapod::servo
