// The servo driver's goal shaping: the takeover ramp, the speed limit, the goal writes.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "robot_model/number_text.h"
#include "servo_driver/driver.h"
#include "servo_driver/driver_internal.h"

namespace hexapod::servo {

using namespace internal;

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
      const std::string why = "no command for " + NumberText(config_.command_timeout_s) + " s";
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
          ": ramping from the held pose over " + NumberText(config_.ramp_time_s) + " s");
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
    // A ramp or the speed limit may write the same command again: its application is the
    // first write.
    if (WriteGoals(goal_) && command_.tick != last_written_tick_) {
      last_written_tick_ = command_.tick;
      last_written_tick_us_ = client_.last_request_end_us();
    }
  }
  new_command_ = false;
}

}  // namespace hexapod::servo
