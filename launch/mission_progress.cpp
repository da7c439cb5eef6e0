#include "launch/mission_progress.h"

#include <cstdio>

#include "bus/gait_activity.h"

namespace hexapod::launch {

std::optional<std::string> MissionProgress::OnTruth(const sim_truth_t& truth) {
  reporter_.OnTruth(truth);
  const double t = reporter_.Report().duration_s;
  if (t < next_s_) return std::nullopt;
  while (next_s_ <= t) next_s_ += every_s_;
  return Line();
}

void MissionProgress::OnStatus(const gait_status_t& status) { reporter_.OnStatus(status); }

std::string MissionProgress::Line() const {
  if (!reporter_.has_truth()) return "";
  const MissionReport& r = reporter_.Report();
  const gait_status_t* status = reporter_.status();
  const std::string doing = status ? bus::GaitActivity(*status) : "no controller status yet";
  char figures[160];
  std::snprintf(figures, sizeof figures, "t %.1f s: %.3f m from the start (path %.3f m), ",
                r.duration_s, r.distance_m, r.path_length_m);
  char tail[96];
  std::snprintf(tail, sizeof tail, ", max tilt %.3f rad, %lld rejected", r.max_tilt_rad,
                static_cast<long long>(TotalRejected(r)));
  return figures + doing + tail;
}

}  // namespace hexapod::launch
