#pragma once

// What one simulated mission did, from the simulator's ground truth and the controller's
// status, recorded tick by tick (MetricsRecorder) and reported as named figures (the columns
// of results.csv). "While walking" means the ticks with a walking swing under way
// (gait_status_t.walking). A figure with nothing to measure (no walking, no distance) is NaN.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hexapod/gait_status_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"
#include "robot_model/description.h"
#include "sim_ode/simulator.h"
#include "sweep/foot_slip.h"

namespace hexapod::sweep {

struct MissionMetrics {
  double duration_s = 0;              // sim time run
  double distance_m = 0;              // start to end of the body centre, horizontal, straight line
  double path_length_m = 0;           // along the path of the body centre, horizontal
  double walking_time_s = 0;          // sim time while walking
  double speed_m_s = 0;               // path covered while walking / walking time
  double heading_change_rad = 0;      // body yaw, end minus start, + counter-clockwise
  double heading_error_rad = 0;       // |heading change - the turn the script commanded|
  double roll_rms_rad = 0;            // RMS of the body roll while walking
  double pitch_rms_rad = 0;           // RMS of the body pitch while walking
  double max_tilt_rad = 0;            // largest angle between body z and world z, whole run
  double height_swing_m = 0;          // max - min body centre height while walking
  double min_stability_margin_m = 0;  // smallest static stability margin while walking, the
                                      // support polygon spanned by the feet not in the air
  double foot_slip_m = 0;            // largest slide of one foot over one stance (rolling excluded)
  double energy_j = 0;               // mechanical work of the servos, sum of |torque x rate| dt
  double cost_of_transport = 0;      // energy / (mass g distance), dimensionless
  int64_t swings = 0;                // walking swings completed
  int64_t touchdown_wait_ticks = 0;  // ticks the controller waited for touch-downs
  int64_t touchdown_timeouts = 0;    // swings ended by the timeout, feet not measured down
  int64_t not_lifted_pair_ticks = 0;   // walking ticks at which the feet off the ground were
                                       // not exactly the lifted ones (sim_ode walking_test's rule)
  int64_t standing_foot_up_ticks = 0;  // ticks standing with no foot lifted (standing still or
                                       // moving the body) at which a foot was in the air
  int64_t link_contact_steps = 0;  // physics steps in which a link or the body touched the ground
  int64_t rejected_commands = 0;   // joint commands the simulator refused
};

/// The figures by name, in the order of results.csv's metric columns.
std::vector<std::pair<std::string, double>> NamedMetrics(const MissionMetrics& m);
/// The metric column names alone, in the same order.
std::vector<std::string> MetricNames();

/// Collects the figures of one mission, one call per control tick.
class MetricsRecorder {
 public:
  /// `sim` in its start state (before the first tick).
  MetricsRecorder(const RobotDescription& robot, const sim::Simulator& sim);

  /// After the simulator has run tick n: `teleop` and `status` are the command and the
  /// controller's status for that tick, `sim` is at its end (the start of tick n + 1).
  void OnTick(const sim::Simulator& sim, const teleop_cmd_t& teleop, const gait_status_t& status);
  /// Counts a joint command the simulator rejected.
  void OnRejectedCommand() { ++m_.rejected_commands; }

  MissionMetrics Finish(const sim::Simulator& sim) const;

 private:
  RobotDescription robot_;
  MissionMetrics m_;
  FootSlipTracker slip_;
  Eigen::Vector3d start_position_;
  double start_yaw_ = 0, last_yaw_ = 0, yaw_turned_ = 0;
  double commanded_turn_rad_ = 0;
  double roll_sq_ = 0, pitch_sq_ = 0;
  int64_t walking_ticks_ = 0;
  double walking_path_m_ = 0;
  double min_height_m_ = 0, max_height_m_ = 0;
  Eigen::Vector3d last_position_;
  int last_k_ = -1;
  gait_status_t last_status_{};
};

}  // namespace hexapod::sweep
