#pragma once

// The viewer's LCM shell: subscribes the channels it draws (bus::Inbox: each message decoded
// without trusting it) and hands each message to a ViewerState with its receive time.

#include <cstdint>
#include <functional>
#include <lcm/lcm-cpp.hpp>

#include "bus/inbox.h"
#include "bus/robot_channels.h"
#include "viewer/viewer_state.h"

namespace hexapod::viewer {

class ViewerLcm {
 public:
  /// Subscribes on `lcm` (not owned); `clock` gives receive times, microseconds.
  /// Subscribes to the channels of robot `ch` (bus/robot_channels.h).
  ViewerLcm(lcm::LCM* lcm, ViewerState* state, std::function<int64_t()> clock,
            const bus::RobotChannels& ch);
  ViewerLcm(const ViewerLcm&) = delete;
  ViewerLcm& operator=(const ViewerLcm&) = delete;

  /// Waits up to `timeout_ms` for a first message, then dispatches everything already
  /// queued (at most `max_messages`). Returns how many messages were dispatched.
  int HandlePending(int timeout_ms, int max_messages = 2000);

 private:
  std::function<void(bus::DecodeStatus)> CountAs(Channel c);

  lcm::LCM* lcm_;
  ViewerState* state_;
  std::function<int64_t()> clock_;
  bus::Inbox<joint_state_t> joint_states_;
  bus::Inbox<sim_truth_t> truth_;
  bus::Inbox<imu_t> imu_;
  bus::Inbox<joint_cmd_t> joint_cmds_;
  bus::Inbox<gait_status_t> gait_status_;
  bus::Inbox<twin_divergence_t> twin_divergence_;
  bus::Inbox<sim_settings_t> sim_settings_;
};

}  // namespace hexapod::viewer
