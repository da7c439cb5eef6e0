#pragma once

// Twin mode: how far the simulated and the hardware joint states diverge when both execute
// the same joint commands. States are paired by the command tick they report (cmd_tick),
// not by time: the simulator's clock and the hardware's are different clocks.

#include <array>
#include <cstdint>
#include <map>

#include "hexapod/joint_state_t.hpp"
#include "robot_model/description.h"

namespace hexapod::launch {

struct TwinStats {
  int64_t pairs = 0;       // state pairs compared
  double rms_rad = 0;      // over all joints and pairs
  double max_abs_rad = 0;  // largest single-joint difference
  std::array<double, kNumJoints> max_abs_per_joint_rad{};
  std::array<double, kNumJoints> rms_per_joint_rad{};
};

class TwinComparer {
 public:
  /// Feeds one joint state (either source). Non-finite or invalid joints are skipped.
  void Add(const joint_state_t& state);
  TwinStats Stats() const;

 private:
  void Compare(const joint_state_t& sim, const joint_state_t& hw);

  // Most recent state of each source per command tick, kept for the last few ticks only.
  std::map<int64_t, joint_state_t> sim_, hw_;
  int64_t pairs_ = 0;
  std::array<double, kNumJoints> sum_sq_{};
  std::array<int64_t, kNumJoints> count_{};
  std::array<double, kNumJoints> max_abs_{};
};

}  // namespace hexapod::launch
