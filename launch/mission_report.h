#pragma once

// The figures the main job prints after a mission, computed from its log: how far and how
// fast the robot went, how much it tilted, whether all feet stayed down during the body
// poses, and what the controller rejected. Pure: events in, figures out.

#include <cstdint>
#include <map>
#include <string>

#include "hexapod/gait_status_t.hpp"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/sim_truth_t.hpp"

namespace hexapod::launch {

struct MissionReport {
  double duration_s = 0;          // first to last sim truth, sim time
  double distance_m = 0;          // straight line, start to end, horizontal
  double path_length_m = 0;       // along the path, horizontal
  double walking_time_s = 0;      // sim time with a swing under way
  double walking_speed_m_s = 0;   // path covered while walking / walking time
  double max_tilt_rad = 0;        // largest angle between body z and world z
  double heading_change_rad = 0;  // yaw at the end minus yaw at the start
  int64_t pose_samples = 0;       // truth samples while standing still with a body offset
  int64_t pose_samples_all_feet_down = 0;
  int min_feet_down_in_poses = 6;
  int64_t joint_cmds = 0;
  int64_t tick_gaps = 0;                   // missing controller ticks in the logged commands
  std::map<std::string, int64_t> rejects;  // from the last gait status
  int64_t deadman_ticks = 0;
  int64_t estop_ticks = 0;
  int64_t walking_swings = 0;        // walking swings completed (phase changes while walking)
  int64_t touchdown_wait_ticks = 0;  // from the last gait status: ticks waited for touch-down
  int64_t touchdown_timeouts = 0;    // swings that ended without their feet measured down
  // Adaptive footing, from the last gait status: feet stopped early by their load, found
  // stopped by their position, at the search depth; the ground height under the feet (m).
  int64_t early_touchdowns = 0, blocked_touchdowns = 0, search_limits = 0;
  double ground_height_m = 0;
};

class MissionReporter {
 public:
  void OnTruth(const sim_truth_t& truth);
  void OnStatus(const gait_status_t& status);
  void OnJointCmd(const joint_cmd_t& cmd);
  const MissionReport& Report() const { return report_; }
  bool has_truth() const { return have_truth_; }
  /// The latest gait status, nullptr before the first.
  const gait_status_t* status() const { return have_status_ ? &status_ : nullptr; }

 private:
  MissionReport report_;
  bool have_truth_ = false;
  sim_truth_t first_{}, last_{};
  bool have_status_ = false;
  gait_status_t status_{};
  int64_t last_tick_ = -1;
  double walking_path_m_ = 0;
};

/// All rejected messages of the report, summed over the reasons.
int64_t TotalRejected(const MissionReport& r);

/// Human-readable lines, and the same as JSON.
std::string FormatReport(const MissionReport& r);
std::string ReportJson(const MissionReport& r);

}  // namespace hexapod::launch
