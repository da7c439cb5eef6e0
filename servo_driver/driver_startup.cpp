// The servo driver's start-up: ping, reboot, read where the servos are, torque on there,
// arm the watchdog (the bumpless takeover begins here).

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "robot_model/number_text.h"
#include "servo_driver/driver.h"
#include "servo_driver/driver_internal.h"

namespace hexapod::servo {

using namespace internal;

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
  // The position loop's gains of the robot description (RAM: a power cycle restores the
  // factory's), so that the servos run the loop the simulator and the emulator model.
  const ServoDescription& sd = robot_.servo;
  auto two = [](std::initializer_list<int> values) {
    dxl::Bytes b;
    for (int v : values) {
      const dxl::Bytes e = dxl::EncodeValue(v, 2);
      b.insert(b.end(), e.begin(), e.end());
    }
    return b;
  };
  std::vector<dxl::SyncWriteEntry> pid, ff;
  for (uint8_t id : ids) {
    pid.push_back({id, two({sd.position_d_gain, sd.position_i_gain, sd.position_p_gain})});
    ff.push_back({id, two({sd.feedforward_2nd_gain, sd.feedforward_1st_gain})});
  }
  client_.SyncWrite(xl::kPositionDGain.address, 6, pid);
  client_.SyncWrite(xl::kFeedforward2ndGain.address, 4, ff);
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
          NumberText(config_.ramp_time_s) + " s");
  } else {
    status_.state = DriverState::kHolding;
    Event("torque on; holding the present pose until commands arrive");
  }
  return true;
}

}  // namespace hexapod::servo
