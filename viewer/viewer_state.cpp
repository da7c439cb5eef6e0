#include "viewer/viewer_state.h"

#include <cmath>
#include <limits>

namespace hexapod::viewer {
namespace {

template <size_t N>
bool AllFinite(const double (&v)[N]) {
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

// Normalises q in place; false when it is not a usable rotation.
bool NormaliseQuaternion(double (&q)[4]) {
  if (!AllFinite(q)) return false;
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  // A publisher's quaternion drifts from unit length by rounding only; 10% is far outside
  // that and still catches zeros and garbage.
  if (n < 0.9 || n > 1.1) return false;
  for (double& x : q) x /= n;
  return true;
}

}  // namespace

void RateMeter::Add(int64_t t_us) {
  times_.push_back(t_us);
  while (!times_.empty() && times_.front() <= t_us - window_us_) times_.pop_front();
}

double RateMeter::RateHz(int64_t now_us) const {
  int n = 0;
  for (auto it = times_.rbegin(); it != times_.rend() && *it > now_us - window_us_; ++it) {
    if (*it <= now_us) ++n;
  }
  return n * 1e6 / static_cast<double>(window_us_);
}

double ChannelStats::AgeS(int64_t now_us) const {
  if (last_us < 0) return std::numeric_limits<double>::infinity();
  return (now_us - last_us) * 1e-6;
}

const char* ChannelLabel(Channel c) {
  switch (c) {
    case Channel::kJointStateSim:
      return "JOINT_STATE sim";
    case Channel::kJointStateHardware:
      return "JOINT_STATE hw";
    case Channel::kSimTruth:
      return "SIM_TRUTH";
    case Channel::kImu:
      return "IMU";
    case Channel::kJointCmd:
      return "JOINT_CMD";
    case Channel::kGaitStatus:
      return "GAIT_STATUS";
    case Channel::kTwinDivergence:
      return "TWIN_DIVERGENCE";
  }
  return "?";
}

bool ViewerState::Reject(Channel c, RejectReason r) {
  ++mutable_stats(c).rejected;
  ++reasons_[static_cast<int>(r)];
  return false;
}

void ViewerState::Accept(Channel c, int64_t now_us) {
  ChannelStats& s = mutable_stats(c);
  ++s.received;
  s.last_us = now_us;
  s.rate.Add(now_us);
}

bool ViewerState::OnJointState(const joint_state_t& msg, int64_t now_us) {
  std::optional<joint_state_t>* slot = nullptr;
  Channel channel;
  if (msg.source == joint_state_t::SOURCE_SIM) {
    slot = &sim_joints_;
    channel = Channel::kJointStateSim;
  } else if (msg.source == joint_state_t::SOURCE_HARDWARE) {
    slot = &hardware_joints_;
    channel = Channel::kJointStateHardware;
  } else {
    // No channel of its own: count it against the simulator's line of the overlay.
    return Reject(Channel::kJointStateSim, RejectReason::kBadSource);
  }
  joint_state_t merged = msg;
  for (int j = 0; j < 18; ++j) {
    if (msg.valid[j]) {
      if (!std::isfinite(msg.position[j])) return Reject(channel, RejectReason::kNonFinite);
    } else {
      merged.position[j] = slot->has_value() ? (*slot)->position[j] : 0.0;
    }
  }
  *slot = merged;
  Accept(channel, now_us);
  return true;
}

bool ViewerState::OnSimTruth(const sim_truth_t& msg, int64_t now_us) {
  sim_truth_t m = msg;
  if (!AllFinite(m.position) || !AllFinite(m.linear_velocity) || !AllFinite(m.angular_velocity) ||
      !AllFinite(m.foot_force) || !AllFinite(m.foot_position)) {
    return Reject(Channel::kSimTruth, RejectReason::kNonFinite);
  }
  if (!NormaliseQuaternion(m.orientation)) {
    return Reject(Channel::kSimTruth, RejectReason::kBadQuaternion);
  }
  sim_truth_ = m;
  Accept(Channel::kSimTruth, now_us);
  return true;
}

bool ViewerState::OnImu(const imu_t& msg, int64_t now_us) {
  imu_t m = msg;
  if (!NormaliseQuaternion(m.orientation))
    return Reject(Channel::kImu, RejectReason::kBadQuaternion);
  imu_ = m;
  Accept(Channel::kImu, now_us);
  return true;
}

bool ViewerState::OnJointCmd(const joint_cmd_t& msg, int64_t now_us) {
  if (!AllFinite(msg.position)) return Reject(Channel::kJointCmd, RejectReason::kNonFinite);
  joint_cmd_ = msg;
  Accept(Channel::kJointCmd, now_us);
  return true;
}

bool ViewerState::OnGaitStatus(const gait_status_t& msg, int64_t now_us) {
  if (!AllFinite(msg.body_offset) || !std::isfinite(msg.stride_m) ||
      !std::isfinite(msg.foot_height_m)) {
    return Reject(Channel::kGaitStatus, RejectReason::kNonFinite);
  }
  gait_status_ = msg;
  Accept(Channel::kGaitStatus, now_us);
  return true;
}

bool ViewerState::OnTwinDivergence(const twin_divergence_t& msg, int64_t now_us) {
  if (!std::isfinite(msg.window_s) || !std::isfinite(msg.rms_rad) ||
      !std::isfinite(msg.max_abs_rad) || !std::isfinite(msg.lag_s) ||
      !AllFinite(msg.rms_per_joint_rad) || !std::isfinite(msg.run_rms_rad) ||
      !std::isfinite(msg.run_max_abs_rad)) {
    return Reject(Channel::kTwinDivergence, RejectReason::kNonFinite);
  }
  if (msg.worst_joint < -1 || msg.worst_joint >= 18) {  // 18 joints
    return Reject(Channel::kTwinDivergence, RejectReason::kOutOfRange);
  }
  twin_divergence_ = msg;
  Accept(Channel::kTwinDivergence, now_us);
  return true;
}

void ViewerState::OnUndecodable(Channel channel) { Reject(channel, RejectReason::kMalformed); }

bool ViewerState::Fresh(Channel c, int64_t now_us) const {
  return stats(c).AgeS(now_us) < kStaleAfterS;
}

bool ViewerState::OnSimSettings(const sim_settings_t& msg) {
  if (!std::isfinite(msg.physics_rate_hz)) {
    ++settings_rejected_;
    return false;
  }
  sim_settings_ = msg;
  return true;
}

int64_t ViewerState::TotalRejected() const {
  int64_t n = settings_rejected_;
  for (const ChannelStats& s : stats_) n += s.rejected;
  return n;
}

}  // namespace hexapod::viewer
