#include "launch/mission_progress.h"

#include <cstdio>

#include "bus/gait_activity.h"
#include "bus/int_arith.h"

namespace hexapod::launch {

std::optional<std::string> MissionProgress::OnTruth(const sim_truth_t& truth) {
  reporter_.OnTruth(truth);
  have_truth_ = true;
  const double t = reporter_.Report().duration_s;
  if (t < next_s_) return std::nullopt;
  while (next_s_ <= t) next_s_ += every_s_;
  return Line();
}

void MissionProgress::OnStatus(const gait_status_t& status) {
  reporter_.OnStatus(status);
  status_ = status;
  have_status_ = true;
}

std::string MissionProgress::Line() const {
  if (!have_truth_) return "";
  const MissionReport r = reporter_.Report();
  int64_t rejected = 0;
  for (const auto& [reason, count] : r.rejects) rejected = bus::SaturatingAdd(rejected, count);
  std::string doing = "no controller status yet";
  if (have_status_) doing = bus::GaitActivity(status_);
  char figures[160];
  std::snprintf(figures, sizeof figures, "t %.1f s: %.3f m from the start (path %.3f m), ",
                r.duration_s, r.distance_m, r.path_length_m);
  char tail[96];
  std::snprintf(tail, sizeof tail, ", max tilt %.3f rad, %lld rejected", r.max_tilt_rad,
                static_cast<long long>(rejected));
  return figures + doing + tail;
}

}  // namespace hexapod::launch
