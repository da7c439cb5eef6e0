#include "launch/mission_report.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bus/int_arith.h"
#include "robot_model/attitude.h"

namespace hexapod::launch {
namespace {

bool BodyOffset(const gait_status_t& s) {
  for (double v : s.body_offset)
    if (std::abs(v) > 1e-4) return true;
  return false;
}

}  // namespace

void MissionReporter::OnTruth(const sim_truth_t& t) {
  if (!have_truth_) {
    first_ = t;
    have_truth_ = true;
  } else {
    const double dt = static_cast<double>(bus::SaturatingSub(t.utime, last_.utime)) * 1e-6;
    const double step =
        std::hypot(t.position[0] - last_.position[0], t.position[1] - last_.position[1]);
    report_.path_length_m += step;
    if (have_status_ && status_.walking) {
      report_.walking_time_s += dt;
      walking_path_m_ += step;
    }
  }
  last_ = t;
  report_.duration_s = static_cast<double>(bus::SaturatingSub(t.utime, first_.utime)) * 1e-6;
  report_.distance_m =
      std::hypot(t.position[0] - first_.position[0], t.position[1] - first_.position[1]);
  report_.max_tilt_rad = std::max(report_.max_tilt_rad, Tilt(t.orientation));
  report_.heading_change_rad = std::remainder(
      RollPitchYaw(t.orientation)[2] - RollPitchYaw(first_.orientation)[2], 2 * M_PI);
  report_.walking_speed_m_s =
      report_.walking_time_s > 0 ? walking_path_m_ / report_.walking_time_s : 0;
  if (have_status_ && status_.mode == gait_status_t::MODE_STANDING && !status_.walking &&
      BodyOffset(status_)) {
    int down = 0;
    for (bool c : t.foot_contact) down += c;
    ++report_.pose_samples;
    if (down == 6) ++report_.pose_samples_all_feet_down;
    report_.min_feet_down_in_poses = std::min(report_.min_feet_down_in_poses, down);
  }
}

void MissionReporter::OnStatus(const gait_status_t& s) {
  // A swing ended: the phase moved on (also when a pending gait change then reset it to 0).
  if (have_status_ && status_.walking && s.phase != status_.phase) ++report_.walking_swings;
  status_ = s;
  have_status_ = true;
  report_.touchdown_wait_ticks = s.touchdown_wait_count;
  report_.touchdown_timeouts = s.touchdown_timeout_count;
  report_.early_touchdowns = s.early_touchdown_count;
  report_.blocked_touchdowns = s.blocked_touchdown_count;
  report_.search_limits = s.search_limit_count;
  report_.ground_height_m = s.ground_height_m;
  report_.rejects.clear();
  for (int i = 0; i < s.num_rejects; ++i) report_.rejects[s.reject_reason[i]] = s.reject_count[i];
  report_.deadman_ticks += s.deadman;
  report_.estop_ticks += s.estop;
}

void MissionReporter::OnJointCmd(const joint_cmd_t& c) {
  ++report_.joint_cmds;
  // Forged ticks may be anywhere in the int64 range: the distance, not c.tick - last_tick_.
  const uint64_t step = c.tick > last_tick_ ? bus::Distance(last_tick_, c.tick) : 0;
  if (last_tick_ >= 0 && step > 1) {
    const uint64_t gap = step - 1;
    report_.tick_gaps = bus::SaturatingAdd(
        report_.tick_gaps, static_cast<int64_t>(std::min<uint64_t>(gap, INT64_MAX)));
  }
  last_tick_ = c.tick;
}

int64_t TotalRejected(const MissionReport& r) {
  int64_t total = 0;
  for (const auto& [reason, count] : r.rejects) total = bus::SaturatingAdd(total, count);
  return total;
}

std::string FormatReport(const MissionReport& r) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(3);
  const int64_t rejected = TotalRejected(r);
  os << "mission: " << r.duration_s << " s of sim time\n"
     << "  distance (start to end)   " << r.distance_m << " m   (path " << r.path_length_m
     << " m)\n"
     << "  walking                   " << r.walking_time_s << " s at " << r.walking_speed_m_s
     << " m/s, " << r.walking_swings << " swings, " << r.touchdown_wait_ticks
     << " ticks waiting for touch-down (" << r.touchdown_timeouts << " timed out)\n";
  // Only with adaptive footing (the blind gait never counts these).
  if (r.early_touchdowns || r.blocked_touchdowns || r.search_limits || r.ground_height_m != 0) {
    os << "  adaptive footing          " << r.early_touchdowns << " feet stopped early, "
       << r.blocked_touchdowns << " found stopped, " << r.search_limits
       << " at the search depth; body raised " << r.ground_height_m << " m with the ground\n";
  }
  os << "  heading change            " << r.heading_change_rad << " rad\n"
     << "  max tilt                  " << r.max_tilt_rad << " rad\n";
  if (r.pose_samples > 0) {
    os << "  body poses: all six feet in contact in " << r.pose_samples_all_feet_down << " of "
       << r.pose_samples << " samples (fewest feet down: " << r.min_feet_down_in_poses << ")\n";
  } else {
    os << "  body poses: none seen\n";
  }
  os << "  joint commands            " << r.joint_cmds << " (" << r.tick_gaps << " ticks missing)\n"
     << "  deadman / e-stop ticks    " << r.deadman_ticks << " / " << r.estop_ticks << "\n"
     << "  rejected messages         " << rejected;
  for (auto& [k, v] : r.rejects)
    if (v) os << "  " << k << "=" << v;
  os << "\n";
  return os.str();
}

std::string ReportJson(const MissionReport& r) {
  nlohmann::json j = {{"duration_s", r.duration_s},
                      {"distance_m", r.distance_m},
                      {"path_length_m", r.path_length_m},
                      {"walking_time_s", r.walking_time_s},
                      {"walking_speed_m_s", r.walking_speed_m_s},
                      {"walking_swings", r.walking_swings},
                      {"touchdown_wait_ticks", r.touchdown_wait_ticks},
                      {"touchdown_timeouts", r.touchdown_timeouts},
                      {"early_touchdowns", r.early_touchdowns},
                      {"blocked_touchdowns", r.blocked_touchdowns},
                      {"search_limits", r.search_limits},
                      {"ground_height_m", r.ground_height_m},
                      {"heading_change_rad", r.heading_change_rad},
                      {"max_tilt_rad", r.max_tilt_rad},
                      {"pose_samples", r.pose_samples},
                      {"pose_samples_all_feet_down", r.pose_samples_all_feet_down},
                      {"min_feet_down_in_poses", r.min_feet_down_in_poses},
                      {"joint_cmds", r.joint_cmds},
                      {"tick_gaps", r.tick_gaps},
                      {"deadman_ticks", r.deadman_ticks},
                      {"estop_ticks", r.estop_ticks},
                      {"rejects", r.rejects}};
  return j.dump(2);
}

}  // namespace hexapod::launch
