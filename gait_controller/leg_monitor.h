#pragma once

// Lost-leg detection: which legs have stopped answering or stopped following their commands.
// Pure: one measured joint state in at a time, the failed legs and why out.

#include <array>
#include <cstdint>
#include <string>

#include "gait_controller/gait_core_config.h"
#include "robot_model/description.h"

namespace hexapod::gait {

struct LegMonitorConfig {
  /// A leg cannot track when one of its joints is more than `tracking_error_rad` from its
  /// command for `tracking_states` measurements in a row. Walking at the paper's stride in the
  /// simulator the servos lag by at most 0.144 rad, for a tick or two at a touch-down (the
  /// one-tick limit of 0.119 rad against a 50 ms servo lag); a limp leg in the stance stays
  /// 0.2-0.3 rad off for a second before it folds (five_legs_walking_test). So 0.2 rad held
  /// for 5 states (0.1 s at 50 Hz).
  /// Only a leg off track alone counts (several at once: the robot held, not a leg), and only
  /// while no leg has failed (then the others carry more and may lag at their torque limit).
  double tracking_error_rad = 0.2;
  int tracking_states = 5;
  /// A leg is lost when some of its joints are invalid (not read: a servo not answering, the
  /// driver's NaN) in `unanswered_states` measurements in a row while every other leg's are
  /// valid. (A state with several legs invalid is the bus, not a leg: it counts for none.)
  int unanswered_states = 5;
};

class LegMonitor {
 public:
  explicit LegMonitor(const LegMonitorConfig& config) : config_(config) {}

  /// One measurement: positions (rad, joint order) with their valid flags, against the
  /// joints commanded before it. Marks a leg failed when a rule above trips; a failed leg
  /// stays failed until Clear().
  void Observe(const LegJointArray& commanded, const std::array<double, kNumJoints>& position,
               const std::array<bool, kNumJoints>& valid);
  /// Forgets every failure and count (MODE_RESET: the servos are back).
  void Clear();

  const std::array<bool, kNumLegs>& failed() const { return failed_; }
  bool any_failed() const;
  /// Why the leg was marked failed, "" when it is not.
  const std::string& reason(int leg) const { return reason_[leg]; }

 private:
  void Fail(int leg, std::string why);

  LegMonitorConfig config_;
  std::array<bool, kNumLegs> failed_{};
  std::array<std::string, kNumLegs> reason_;
  std::array<int, kNumLegs> unanswered_{}, off_track_{};
};

}  // namespace hexapod::gait
