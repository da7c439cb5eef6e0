#include "servo_driver/driver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "robot_model/number_text.h"
#include "servo_driver/driver_internal.h"

namespace hexapod::servo {

using namespace internal;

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
    ++(check == RobotDescription::CommandedJoint::kNonFinite ? status_.rejected_non_finite
                                                             : status_.rejected_outside_limits);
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
    Event("port lost (" + why + "), retrying every " + NumberText(config_.retry_interval_s) + " s");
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

}  // namespace hexapod::servo
