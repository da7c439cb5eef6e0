#pragma once

// Twin mode: how far the simulated and the hardware joint states diverge when both execute
// the same joint commands. Two comparisons:
//  - pairs: the first state of each source that reports a command tick (cmd_tick), paired
//    by that tick. Quick, but it compares states sampled at different instants.
//  - measured: each state is placed on one time axis, command period x cmd_tick +
//    sample_offset_us (the time since its command was applied), and the simulator's
//    trajectory is interpolated linearly at the hardware's sample instants (not across a
//    simulator gap of more than 1.5 periods: a state is missing there), where both sides
//    ran the same commands at the same times (TwinMeasure::out_of_step). From those
//    differences: rms and max per joint and per phase (stance, swing: from the gait status'
//    `lifted` flags), the lag of the hardware behind the simulator by cross-correlation, and
//    the steady offset per joint.
// The simulator's clock and the hardware's are different clocks; neither is used.

#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "hexapod/joint_state_t.hpp"
#include "robot_model/description.h"

namespace hexapod::launch {

using JointFigures = std::array<double, kNumJoints>;

/// The figures of the interpolated comparison. Differences are hardware minus simulator, in
/// radians; times in seconds.
struct TwinMeasure {
  int64_t samples = 0;  // hardware samples with a simulated trajectory around them
  // Hardware samples left out because the two sides did not run the same commands at the
  // same times before them. A sample of command k is in step when each side applied k-2,
  // k-1 and k (the simulator skips a command that comes late for its period), held k-2 and
  // k-1 for a period within 25 % (a command late on the bus, on its own clock: the states'
  // utime - sample_offset_us), and the sample is not more than 1.25 periods after k.
  int64_t out_of_step = 0;
  double rms_rad = 0;  // over all joints and samples, at zero lag
  double max_abs_rad = 0;
  int worst_joint = -1;  // the joint of max_abs_rad, -1 with no samples
  JointFigures rms_per_joint_rad{};
  JointFigures max_abs_per_joint_rad{};
  // Per phase of the joint's leg, at zero lag; zero when no gait status was seen.
  int64_t stance_samples = 0, swing_samples = 0;  // joint samples, summed over joints
  JointFigures stance_rms_per_joint_rad{}, stance_max_abs_per_joint_rad{};
  JointFigures swing_rms_per_joint_rad{}, swing_max_abs_per_joint_rad{};
  // The hardware's lag behind the simulator: the delay that maximises the cross-covariance
  // of hardware(t) and simulator(t - lag), summed over joints, searched over
  // +-max_lag_s; positive when the hardware is late.
  double lag_s = 0;
  JointFigures offset_per_joint_rad{};  // mean difference at that lag
  double rms_after_lag_offset_rad = 0;  // rms once the lag and each joint's offset are removed
  JointFigures rms_after_lag_offset_per_joint_rad{};
};

struct TwinStats {
  int64_t pairs = 0;       // state pairs compared
  double rms_rad = 0;      // over all joints and pairs
  double max_abs_rad = 0;  // largest single-joint difference
  std::array<double, kNumJoints> max_abs_per_joint_rad{};
  std::array<double, kNumJoints> rms_per_joint_rad{};
  TwinMeasure measured;
};

struct TwinConfig {
  double command_period_s = 0.02;  // the controller's period: one cmd_tick
  double max_lag_s = 0.05;         // lag search range, each way
  double lag_step_s = 0.001;       // lag search grid (refined between grid points)
  int64_t max_samples = 200000;    // per source; later states are counted, not kept
};

class TwinComparer {
 public:
  explicit TwinComparer(TwinConfig config = {});

  /// Feeds one joint state (either source). Non-finite or invalid joints are skipped; a
  /// state without a command or a sample offset is left out of the measured comparison.
  void Add(const joint_state_t& state);
  /// Feeds the gait phase of command `tick`: `lifted[leg]` true while that leg swings.
  void AddPhase(int64_t tick, const std::array<bool, kNumLegs>& lifted);
  TwinStats Stats() const;
  /// The measured comparison of the hardware samples in the last `window_s` of command time
  /// (up to the newest one): what the live divergence figure shows.
  TwinMeasure Recent(double window_s) const;
  /// The whole run's figures at zero lag only (rms, max, per joint and phase): what the live
  /// figure needs of it, without the lag search over the whole history.
  TwinMeasure WholeRunAtZeroLag() const;
  /// Command time of the newest hardware sample, microseconds; -1 before any.
  int64_t newest_hardware_us() const { return newest_hw_us_; }
  /// States not kept because max_samples was reached.
  int64_t dropped() const { return dropped_; }

 private:
  struct Sample {
    int64_t t_us = 0;  // on the command time axis
    int64_t cmd_tick = 0;
    int64_t offset_us = 0;  // since its command was applied
    JointFigures position{};
    std::array<bool, kNumJoints> valid{};
  };
  void Compare(const joint_state_t& sim, const joint_state_t& hw);
  void Keep(const joint_state_t& state, std::vector<Sample>* samples);
  // The measured comparison of the hardware samples at or after `from_us`.
  // Without `with_lag`, the lag, the offsets and the rest after them stay zero.
  TwinMeasure Measure(int64_t from_us, bool with_lag = true) const;

  TwinConfig config_;
  // Most recent state of each source per command tick, kept for the last few ticks only.
  std::map<int64_t, joint_state_t> sim_, hw_;
  int64_t pairs_ = 0;
  std::array<double, kNumJoints> sum_sq_{};
  std::array<int64_t, kNumJoints> count_{};
  std::array<double, kNumJoints> max_abs_{};
  // The measured comparison's history, in time order.
  std::vector<Sample> sim_samples_, hw_samples_;
  std::map<int64_t, std::array<bool, kNumLegs>> lifted_;
  // When each source applied each command tick, on its own clock (utime - sample offset of
  // its first state of that tick).
  std::map<int64_t, int64_t> sim_applied_us_, hw_applied_us_;
  int64_t dropped_ = 0;
  int64_t newest_hw_us_ = -1;
};

}  // namespace hexapod::launch
