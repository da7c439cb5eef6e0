#include "gait_controller/leg_monitor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hexapod::gait {

bool LegMonitor::any_failed() const {
  return std::any_of(failed_.begin(), failed_.end(), [](bool f) { return f; });
}

void LegMonitor::Clear() {
  failed_.fill(false);
  for (auto& r : reason_) r.clear();
  unanswered_.fill(0);
  off_track_.fill(0);
}

void LegMonitor::Fail(int leg, std::string why) {
  failed_[leg] = true;
  reason_[leg] = std::move(why);
}

void LegMonitor::Observe(const LegJointArray& commanded,
                         const std::array<double, kNumJoints>& position,
                         const std::array<bool, kNumJoints>& valid) {
  std::array<bool, kNumLegs> answered;
  std::array<double, kNumLegs> error{};
  int silent = 0, off = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    answered[i] = valid[JointIndex(i, 0)] && valid[JointIndex(i, 1)] && valid[JointIndex(i, 2)];
    silent += answered[i] ? 0 : 1;
    for (int j = 0; j < 3 && answered[i]; ++j)
      error[i] = std::max(error[i], std::abs(position[JointIndex(i, j)] - commanded[i][j]));
    // NaN (never valid from a guarded source) counts as off track.
    off += answered[i] && !(error[i] <= config_.tracking_error_rad) ? 1 : 0;
  }
  for (int i = 0; i < kNumLegs; ++i) {
    unanswered_[i] = !answered[i] && silent == 1 ? unanswered_[i] + 1 : 0;
    // Only the one leg off track while the others follow: several at once are the whole
    // robot held (a driver in `hold`, a frozen measurement), not a leg.
    const bool alone_off = answered[i] && !(error[i] <= config_.tracking_error_rad) && off == 1;
    off_track_[i] = alone_off ? off_track_[i] + 1 : 0;
    // Once a leg has failed its neighbours carry more and may lag at their torque limit
    // (measured: leg 2 at 0.63 rad with leg 1 gone); a second leg fails only by silence.
    if (off_track_[i] >= config_.tracking_states && !any_failed()) {
      char why[160];
      std::snprintf(why, sizeof why,
                    "cannot track: a joint %.2f rad from its command for %d states", error[i],
                    off_track_[i]);
      Fail(i, why);
    }
    if (unanswered_[i] >= config_.unanswered_states && !failed_[i])
      Fail(i, "servos not answering for " + std::to_string(unanswered_[i]) + " states");
  }
}

}  // namespace hexapod::gait
