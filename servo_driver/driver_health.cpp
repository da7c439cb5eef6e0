// The servo driver's health: feedback reads and their checks, hardware errors, alerts, the
// slow status reads.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "servo_driver/driver.h"
#include "servo_driver/driver_internal.h"

namespace hexapod::servo {

using namespace internal;

void ServoDriver::ReadFeedback(CycleOutput* out) {
  const std::vector<uint8_t> ids = ActiveIds();
  if (ids.empty()) return;
  const auto replies = client_.SyncRead(kFeedbackAddress, kFeedbackLength, ids);
  if (client_.port_lost()) return;
  out->feedback.sampled_us = client_.last_request_end_us();
  if (last_written_tick_ >= 0) {
    out->feedback.sample_offset_us = client_.last_request_end_us() - last_written_tick_us_;
  }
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
