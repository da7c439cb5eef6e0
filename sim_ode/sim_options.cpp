#include "sim_ode/sim_options.h"

#include <cmath>
#include <cstdlib>

namespace hexapod::sim {

LegFailure ParseFailLeg(const std::string& text) {
  const auto at = text.find('@');
  LegFailure f;
  char* end = nullptr;
  if (at == 1 && text[0] >= '1' && text[0] <= '6') {
    f.leg = text[0] - '0';
    f.at_s = std::strtod(text.c_str() + 2, &end);
  }
  if (f.leg == 0 || end == text.c_str() + 2 || *end != '\0' || !std::isfinite(f.at_s) || f.at_s < 0)
    throw ConfigError("--fail-leg: '" + text + "' is not LEG@SECONDS with LEG 1..6, SECONDS >= 0");
  return f;
}

void AddSimFlags(CLI::App& app, Options* opt) {
  app.add_option("--config", opt->config, "Robot description (TOML)")->capture_default_str();
  app.add_option("--sim-config", opt->sim_config,
                 "Simulator parameters: physics, contacts, sensor noise, seed (TOML)")
      ->capture_default_str();
  app.add_option("--terrain", opt->terrain,
                 "Terrain file (TOML: boxes, slope, rough ground; sim_ode/README.md); default: the "
                 "flat plane z = 0");
  bus::AddBusFlags(app, &opt->bus);
  bus::AddAuthFlags(app, &opt->bus);
  bus::AddTakeoverFlag(app, &opt->bus);
  app.add_option("--speed", opt->speed,
                 "Pace sim time at X times real time; 0 = as fast as possible "
                 "(default 1, or 0 with --lockstep)")
      ->check(bus::FiniteRange(0.0, 1e6));
  app.add_flag("--lockstep", opt->lockstep,
               "Lockstep with the gait controller: publish the state of tick n, wait for the "
               "HEXAPOD_JOINT_CMD with "
               "state_tick == n, apply it, simulate one control period");
  app.add_option("--lockstep-timeout", opt->lockstep_timeout_s,
                 "Seconds (wall) to wait for a lockstep answer before holding the last command and "
                 "going on")
      ->check(bus::FiniteRange(1e-3, 3600.0))
      ->capture_default_str();
  app.add_option("--duration", opt->duration_s,
                 "Stop after S seconds of sim time (0 = run until SIGINT/SIGTERM)")
      ->check(bus::FiniteRange(0.0, 1e9))
      ->capture_default_str();
  app.add_option("--summary", opt->summary_path,
                 "Write the run summary as JSON to FILE (keys sim_time_s, wall_time_s, "
                 "real_time_factor, distance_m, "
                 "max_tilt_rad, ...)");
  app.add_option("--seed", opt->seed,
                 "Random seed of the sensor noise (overrides sim.seed of --sim-config)");
  app.add_option("--physics-rate", opt->physics_rate_hz,
                 "Physics steps per second (overrides sim.physics.rate; rounded to whole steps per "
                 "control period)")
      ->check(bus::FiniteRange(10.0, 100000.0));
  app.add_option("--stepper", opt->stepper,
                 "ODE stepper: step (dWorldStep) or quickstep (overrides sim.physics.stepper)")
      ->check(CLI::IsMember({"step", "quickstep"}));
  app.add_option("--start", opt->start,
                 "Start pose: home (standing, feet on the ground) or rest (body on the ground)")
      ->check(CLI::IsMember({"home", "rest"}))
      ->capture_default_str();
  app.add_flag("--quiet", opt->quiet, "Print neither the start line nor the summary");
  app.add_option("--fail-leg", opt->fail_leg,
                 "LEG@SECONDS: at that sim time the three servos of leg LEG (1..6) lose torque, "
                 "like dead servos")
      ->check([](const std::string& v) {
        try {
          ParseFailLeg(v);
          return std::string();
        } catch (const ConfigError& e) {
          return std::string(e.what());
        }
      });
}

}  // namespace hexapod::sim
