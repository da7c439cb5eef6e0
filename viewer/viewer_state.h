#pragma once

// ViewerState: what the viewer knows about the robot, fed by decoded messages.
//
// Pure: no clock, no socket, no GL. Every entry point takes the receive time `now_us`
// (microseconds, any monotonic origin, as long as it is the same origin for every call),
// so a test or a log replay drives it exactly like the live bus does. Bad messages
// (non-finite numbers, an unknown source, a quaternion that is not a rotation) are
// rejected and counted; the last good message of that channel stays in force.

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "hexapod/gait_status_t.hpp"
#include "hexapod/imu_t.hpp"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/sim_settings_t.hpp"
#include "hexapod/sim_truth_t.hpp"
#include "hexapod/twin_divergence_t.hpp"

namespace hexapod::viewer {

/// Counts arrivals over a sliding window to give a message rate.
class RateMeter {
 public:
  RateMeter() = default;  // one-second window
  /// `window_us` > 0: the span over which the rate is averaged, microseconds.
  explicit RateMeter(int64_t window_us) : window_us_(window_us) {}
  /// Records one arrival at `t_us`. Arrival times must not decrease.
  void Add(int64_t t_us);
  /// Messages per second over the window ending at `now_us`; 0 when none arrived in it.
  double RateHz(int64_t now_us) const;

 private:
  int64_t window_us_ = 1'000'000;
  std::deque<int64_t> times_;
};

/// Receive bookkeeping of one channel.
struct ChannelStats {
  int64_t received = 0;  // accepted messages
  int64_t rejected = 0;  // malformed or invalid messages (never displayed)
  int64_t last_us = -1;  // receive time of the last accepted message, -1 when none
  RateMeter rate;

  /// Seconds since the last accepted message at `now_us`; infinity when none yet.
  double AgeS(int64_t now_us) const;
};

/// The channels the viewer listens to, for statistics and the overlay.
enum class Channel {
  kJointStateSim,
  kJointStateHardware,
  kSimTruth,
  kImu,
  kJointCmd,
  kGaitStatus,
  kTwinDivergence
};
inline constexpr int kNumChannels = 7;
/// Short label for the overlay, e.g. "JOINT_STATE sim".
const char* ChannelLabel(Channel c);

/// Why a message was rejected.
enum class RejectReason { kMalformed, kNonFinite, kBadSource, kBadQuaternion, kOutOfRange };

class ViewerState {
 public:
  /// A message older than this (by receive time) is drawn as stale (dimmed), seconds.
  static constexpr double kStaleAfterS = 1.0;

  /// Accepts a joint state (source sim or hardware). Joints marked !valid keep the angle of
  /// the previous message from that source (0 when there is none). Returns false when the
  /// message was rejected (non-finite position of a valid joint, unknown source).
  bool OnJointState(const joint_state_t& msg, int64_t now_us);
  /// Accepts simulator ground truth; the orientation is normalised. Rejects non-finite
  /// numbers and a quaternion whose norm is not within 10% of 1.
  bool OnSimTruth(const sim_truth_t& msg, int64_t now_us);
  /// Accepts an IMU sample (only its orientation is drawn); same checks as OnSimTruth.
  bool OnImu(const imu_t& msg, int64_t now_us);
  /// Accepts a joint command (drawn as the ghost). Rejects non-finite positions.
  bool OnJointCmd(const joint_cmd_t& msg, int64_t now_us);
  /// Accepts a gait status (overlay). Rejects non-finite body offsets or gait parameters.
  bool OnGaitStatus(const gait_status_t& msg, int64_t now_us);
  /// Accepts a twin's live divergence figure (overlay). Rejects non-finite figures and a
  /// worst joint outside -1..17.
  bool OnTwinDivergence(const twin_divergence_t& msg, int64_t now_us);
  /// Counts a message of `channel` that could not even be decoded.
  void OnUndecodable(Channel channel);
  /// Accepts the simulator's settings (the terrain it runs on: overlay). Rejects a
  /// non-finite physics rate. Not a Channel: it comes once a second, no rate to show.
  bool OnSimSettings(const sim_settings_t& msg);
  /// Counts a settings message that could not be decoded.
  void OnUndecodableSettings() { ++settings_rejected_; }

  const std::optional<joint_state_t>& sim_joints() const { return sim_joints_; }
  const std::optional<joint_state_t>& hardware_joints() const { return hardware_joints_; }
  const std::optional<sim_truth_t>& sim_truth() const { return sim_truth_; }
  const std::optional<imu_t>& imu() const { return imu_; }
  const std::optional<joint_cmd_t>& joint_cmd() const { return joint_cmd_; }
  const std::optional<gait_status_t>& gait_status() const { return gait_status_; }
  const std::optional<twin_divergence_t>& twin_divergence() const { return twin_divergence_; }
  const std::optional<sim_settings_t>& sim_settings() const { return sim_settings_; }

  const ChannelStats& stats(Channel c) const { return stats_[static_cast<int>(c)]; }
  /// True when `c` has a message younger than kStaleAfterS at `now_us`.
  bool Fresh(Channel c, int64_t now_us) const;
  /// Rejected messages over all channels and the settings.
  int64_t TotalRejected() const;
  int64_t rejected(RejectReason r) const { return reasons_[static_cast<int>(r)]; }

 private:
  bool Reject(Channel c, RejectReason r);
  void Accept(Channel c, int64_t now_us);
  ChannelStats& mutable_stats(Channel c) { return stats_[static_cast<int>(c)]; }

  std::optional<joint_state_t> sim_joints_, hardware_joints_;
  std::optional<sim_truth_t> sim_truth_;
  std::optional<imu_t> imu_;
  std::optional<joint_cmd_t> joint_cmd_;
  std::optional<gait_status_t> gait_status_;
  std::optional<twin_divergence_t> twin_divergence_;
  std::optional<sim_settings_t> sim_settings_;
  int64_t settings_rejected_ = 0;
  std::array<ChannelStats, kNumChannels> stats_{};
  std::array<int64_t, 5> reasons_{};
};

}  // namespace hexapod::viewer
