#include "sim_ode/summary.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "robot_model/number_text.h"

namespace hexapod::sim {

double RealTimeFactor(double sim_time_s, double wall_time_s) {
  return wall_time_s > 0 ? sim_time_s / wall_time_s : 0.0;
}

std::map<std::string, int64_t> CoreRejects(const Simulator& sim, const RunInfo& run) {
  std::map<std::string, int64_t> all = run.refused;
  all["non_finite"] += sim.counters().rejected_non_finite;
  all["outside_limits"] += sim.counters().rejected_outside_limits;
  return all;
}

std::string StartLine(const Simulator& sim, const SimConfig& config, const std::string& start,
                      bool lockstep, double speed) {
  char line[256];
  std::snprintf(line, sizeof line,
                "hexapod-sim: %s, %s start, physics %.0f Hz (%s), control %.0f Hz, %s, speed %s, "
                "seed %llu\n",
                sim.robot().name.c_str(), start.c_str(), 1.0 / sim.physics_step_s(),
                config.stepper == Stepper::kStep ? "dWorldStep" : "dWorldQuickStep",
                sim.robot().gait.control_rate_hz, lockstep ? "lockstep" : "free-running",
                speed > 0 ? NumberText(speed).c_str() : "max",
                static_cast<unsigned long long>(config.seed));
  return line;
}

std::string SummaryJson(const Simulator& sim, const RunInfo& run) {
  const Statistics& s = sim.statistics();
  const CommandCounters& c = sim.counters();
  nlohmann::json j;
  j["sim_time_s"] = s.sim_time_s;
  j["wall_time_s"] = run.wall_time_s;
  j["real_time_factor"] = RealTimeFactor(s.sim_time_s, run.wall_time_s);
  j["distance_m"] = s.distance_m;
  j["max_tilt_rad"] = s.max_tilt_rad;
  j["ticks"] = s.ticks;
  j["physics_steps"] = s.physics_steps;
  j["displacement_m"] = {s.displacement_m.x(), s.displacement_m.y()};
  j["heading_change_rad"] = s.heading_change_rad;
  j["min_height_m"] = s.min_height_m;
  j["max_height_m"] = s.max_height_m;
  j["foot_contact_fraction"] = s.contact_fraction;
  j["foot_touchdowns"] = s.touchdowns;
  j["non_foot_contact_steps"] = s.non_foot_contact_steps;
  j["body_contact_steps"] = s.body_contact_steps;
  j["commands"] = {{"received", run.commands_received},
                   {"applied", c.applied},
                   {"clamped_commands", c.clamped_commands},
                   {"clamped_joints", c.clamped_joints},
                   {"rejected_non_finite", c.rejected_non_finite},
                   {"rejected_outside_limits", c.rejected_outside_limits},
                   {"stale", run.commands_stale},
                   {"lockstep_timeouts", run.lockstep_timeouts},
                   {"controller_takeovers", run.controller_takeovers}};
  j["commands_refused"] = run.refused;  // by reason, before the core
  return j.dump(2) + "\n";
}

std::string SummaryText(const Simulator& sim, const RunInfo& run) {
  const Statistics& s = sim.statistics();
  const CommandCounters& c = sim.counters();
  std::ostringstream os;
  char line[256];
  std::snprintf(line, sizeof line, "sim time %.3f s in %.3f s wall (%.1fx real time), %lld ticks\n",
                s.sim_time_s, run.wall_time_s, RealTimeFactor(s.sim_time_s, run.wall_time_s),
                static_cast<long long>(s.ticks));
  os << line;
  std::snprintf(line, sizeof line,
                "travelled %.4f m (displacement %+.4f, %+.4f m), heading change %+.4f rad, max "
                "tilt %.4f rad\n",
                s.distance_m, s.displacement_m.x(), s.displacement_m.y(), s.heading_change_rad,
                s.max_tilt_rad);
  os << line;
  std::snprintf(line, sizeof line, "body height %.4f .. %.4f m\n", s.min_height_m, s.max_height_m);
  os << line;
  os << "foot contact:";
  for (int leg = 0; leg < kNumLegs; ++leg) {
    std::snprintf(line, sizeof line, " leg%d %.0f%% (%lld down)", leg + 1,
                  100 * s.contact_fraction[leg], static_cast<long long>(s.touchdowns[leg]));
    os << line;
  }
  os << "\n";
  int64_t refused = 0;
  for (const auto& [reason, count] : run.refused) refused += count;
  std::snprintf(
      line, sizeof line,
      "commands: %lld received, %lld applied, %lld clamped (%lld joints), %lld non-finite, %lld "
      "beyond the limits, %lld refused, %lld stale, %lld lockstep timeouts\n",
      static_cast<long long>(run.commands_received), static_cast<long long>(c.applied),
      static_cast<long long>(c.clamped_commands), static_cast<long long>(c.clamped_joints),
      static_cast<long long>(c.rejected_non_finite),
      static_cast<long long>(c.rejected_outside_limits), static_cast<long long>(refused),
      static_cast<long long>(run.commands_stale), static_cast<long long>(run.lockstep_timeouts));
  os << line;
  if (!run.refused.empty()) {
    os << "refused:";
    for (const auto& [reason, count] : run.refused) os << " " << reason << " " << count;
    os << "\n";
  }
  return os.str();
}

}  // namespace hexapod::sim
