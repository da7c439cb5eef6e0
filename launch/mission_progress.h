#pragma once

// The main job's progress line while a mission runs: every `every_s` seconds of sim time,
// where the robot is and what the controller is doing. Pure: messages in, lines out.

#include <optional>
#include <string>

#include "hexapod/gait_status_t.hpp"
#include "hexapod/sim_truth_t.hpp"
#include "launch/mission_report.h"

namespace hexapod::launch {

class MissionProgress {
 public:
  explicit MissionProgress(double every_s) : every_s_(every_s) {}
  /// The progress line when this state reaches the next multiple of every_s since the first
  /// state, e.g. "t 10.0 s: 0.213 m from the start (path 0.245 m), standing, walking (pair
  /// gait, phase 2 of 2), max tilt 0.031 rad, 0 rejected".
  std::optional<std::string> OnTruth(const sim_truth_t& truth);
  void OnStatus(const gait_status_t& status);
  /// The line for the latest state, due or not ("" before any state).
  std::string Line() const;

 private:
  double every_s_;
  double next_s_ = 0;
  MissionReporter reporter_;
};

}  // namespace hexapod::launch
