#include "viewer/viewer_lcm.h"

#include "bus/channels.h"

namespace hexapod::viewer {

ViewerLcm::ViewerLcm(lcm::LCM* lcm, ViewerState* state, std::function<int64_t()> clock,
                     const bus::RobotChannels& ch)
    : lcm_(lcm),
      state_(state),
      clock_(std::move(clock)),
      joint_states_(
          *lcm, ch(channels::kJointState),
          [this](const joint_state_t& m) { state_->OnJointState(m, clock_()); },
          CountAs(Channel::kJointStateSim)),
      truth_(
          *lcm, ch(channels::kSimTruth),
          [this](const sim_truth_t& m) { state_->OnSimTruth(m, clock_()); },
          CountAs(Channel::kSimTruth)),
      imu_(
          *lcm, ch(channels::kImu), [this](const imu_t& m) { state_->OnImu(m, clock_()); },
          CountAs(Channel::kImu)),
      joint_cmds_(
          *lcm, ch(channels::kJointCmd),
          [this](const joint_cmd_t& m) { state_->OnJointCmd(m, clock_()); },
          CountAs(Channel::kJointCmd)),
      gait_status_(
          *lcm, ch(channels::kGaitStatus),
          [this](const gait_status_t& m) { state_->OnGaitStatus(m, clock_()); },
          CountAs(Channel::kGaitStatus)),
      twin_divergence_(
          *lcm, ch(channels::kTwinDivergence),
          [this](const twin_divergence_t& m) { state_->OnTwinDivergence(m, clock_()); },
          CountAs(Channel::kTwinDivergence)),
      sim_settings_(
          *lcm, ch(channels::kSimSettings),
          [this](const sim_settings_t& m) { state_->OnSimSettings(m); },
          [this](bus::DecodeStatus) { state_->OnUndecodableSettings(); }) {}

std::function<void(bus::DecodeStatus)> ViewerLcm::CountAs(Channel c) {
  return [this, c](bus::DecodeStatus) { state_->OnUndecodable(c); };
}

int ViewerLcm::HandlePending(int timeout_ms, int max_messages) {
  int n = 0;
  if (lcm_->handleTimeout(timeout_ms) <= 0) return 0;
  ++n;
  while (n < max_messages && lcm_->handleTimeout(0) > 0) ++n;
  return n;
}

}  // namespace hexapod::viewer
