#pragma once

// Every message type of the package with the channel it is published on: the one table for
// the tools that handle any message (log tools, fuzzer, tests). Pure.

#include "bus/channels.h"
#include "hexapod/gait_config_t.hpp"
#include "hexapod/gait_status_t.hpp"
#include "hexapod/gamepad_t.hpp"
#include "hexapod/gps_t.hpp"
#include "hexapod/imu_t.hpp"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/servo_status_t.hpp"
#include "hexapod/sim_settings_t.hpp"
#include "hexapod/sim_status_t.hpp"
#include "hexapod/sim_truth_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"
#include "hexapod/twin_divergence_t.hpp"

namespace hexapod::bus {

/// Calls `f.template operator()<T>(channel)` for each type; stops early when f returns true.
/// Returns whether f returned true.
template <class F>
bool ForEachMessageType(F&& f) {
  return f.template operator()<gamepad_t>(channels::kGamepad) ||
         f.template operator()<teleop_cmd_t>(channels::kTeleop) ||
         f.template operator()<joint_cmd_t>(channels::kJointCmd) ||
         f.template operator()<gait_status_t>(channels::kGaitStatus) ||
         f.template operator()<gait_config_t>(channels::kGaitConfig) ||
         f.template operator()<joint_state_t>(channels::kJointState) ||
         f.template operator()<imu_t>(channels::kImu) ||
         f.template operator()<gps_t>(channels::kGps) ||
         f.template operator()<sim_truth_t>(channels::kSimTruth) ||
         f.template operator()<servo_status_t>(channels::kServoStatus) ||
         f.template operator()<sim_status_t>(channels::kSimStatus) ||
         f.template operator()<twin_divergence_t>(channels::kTwinDivergence) ||
         f.template operator()<sim_settings_t>(channels::kSimSettings);
}

}  // namespace hexapod::bus
