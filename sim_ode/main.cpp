// hexapod-sim: the thin shell around the simulator core. Parses flags, wires LCM, and runs
// the loop: free-running (paced to the wall clock times --speed) or in lockstep with the gait
// controller. See sim_ode/README.md.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "bus/flags.h"
#include "bus/channels.h"
#include "bus/inbox.h"
#include "bus/lcm_shell.h"
#include "bus/publisher.h"
#include "robot_model/description.h"
#include "sim_ode/sim_config.h"
#include "sim_ode/sim_lcm.h"
#include "sim_ode/simulator.h"
#include "sim_ode/summary.h"

namespace hexapod::sim {
namespace {

struct Options {
  std::string config = DefaultConfigPath();
  std::string sim_config = DefaultSimConfigPath();
  std::string lcm_url;
  std::optional<double> speed;
  bool lockstep = false;
  double lockstep_timeout_s = 1.0;
  double duration_s = 0;
  std::string summary_path;
  std::optional<uint64_t> seed;
  std::optional<double> physics_rate_hz;
  std::string stepper;
  std::string start = "home";
  bool quiet = false;
};

// Numbers and publishes what the simulator observed each tick.
class ObservationPublisher {
 public:
  explicit ObservationPublisher(lcm::LCM& lcm)
      : states_(lcm, channels::kJointState),
        imu_(lcm, channels::kImu),
        truth_(lcm, channels::kSimTruth),
        gps_(lcm, channels::kGps) {}
  void Publish(const Observation& o) {
    states_.Publish(ToJointState(o));
    imu_.Publish(ToImu(o));
    truth_.Publish(ToTruth(o));
    if (o.gps) gps_.Publish(ToGps(o));
  }

 private:
  bus::NumberedPublisher<joint_state_t> states_;
  bus::NumberedPublisher<imu_t> imu_;
  bus::NumberedPublisher<sim_truth_t> truth_;
  bus::NumberedPublisher<gps_t> gps_;
};

int Run(const Options& opt) {
  const RobotDescription robot = LoadRobotDescription(opt.config);
  SimConfig config = LoadSimConfig(opt.sim_config);
  if (opt.seed) config.seed = *opt.seed;
  if (opt.physics_rate_hz) config.physics_rate_hz = *opt.physics_rate_hz;
  if (opt.stepper == "step") config.stepper = Stepper::kStep;
  if (opt.stepper == "quickstep") config.stepper = Stepper::kQuickStep;
  const StartPose start = ParseStartPose(opt.start);
  // Lockstep runs as fast as the controller answers unless a speed is asked for.
  const double speed = opt.speed.value_or(opt.lockstep ? 0.0 : 1.0);

  std::unique_ptr<lcm::LCM> lcm(bus::OpenLcm(opt.lcm_url));
  std::optional<joint_cmd_t> latest;  // the newest command since the last look
  bus::Inbox<joint_cmd_t> commands(*lcm, channels::kJointCmd,
                                   [&](const joint_cmd_t& m) { latest = m; });
  ObservationPublisher publisher(*lcm);
  bus::InstallStopHandlers();

  Simulator sim(robot, config, start);
  RunInfo run;
  if (!opt.quiet) {
    std::fprintf(stderr,
                 "hexapod-sim: %s, %s start, physics %.0f Hz (%s), control %.0f Hz, %s, speed %s, "
                 "seed %llu\n",
                 robot.name.c_str(), opt.start.c_str(), 1.0 / sim.physics_step_s(),
                 config.stepper == Stepper::kStep ? "dWorldStep" : "dWorldQuickStep",
                 robot.gait.control_rate_hz, opt.lockstep ? "lockstep" : "free-running",
                 speed > 0 ? std::to_string(speed).c_str() : "max",
                 static_cast<unsigned long long>(config.seed));
  }

  const int64_t t0 = bus::MonotonicMicros();
  auto done = [&] {
    return bus::StopRequested() || (opt.duration_s > 0 && sim.time_s() >= opt.duration_s - 1e-9);
  };
  publisher.Publish(sim.observation());
  while (!done()) {
    if (opt.lockstep) {
      // Lockstep (bus/sim_clock.h): the controller answers the state of tick n with the
      // command whose state_tick is n; wait for it, hold the last command on a timeout.
      const int64_t deadline = bus::MonotonicMicros() + std::llround(opt.lockstep_timeout_s * 1e6);
      std::optional<joint_cmd_t> answer;
      while (!answer && !bus::StopRequested() && bus::MonotonicMicros() < deadline) {
        bus::HandleFor(*lcm, static_cast<int>(
                                 std::max<int64_t>(1, (deadline - bus::MonotonicMicros()) / 1000)));
        if (latest && latest->state_tick == sim.tick()) answer = latest;
        if (latest && !answer) ++run.commands_stale;
        latest.reset();
      }
      if (bus::StopRequested()) break;
      if (answer) {
        sim.ApplyCommand(FromLcm(*answer));
      } else {
        ++run.lockstep_timeouts;  // hold the last command and go on
      }
    } else {
      while (bus::HandleFor(*lcm, 0)) {
      }
      if (latest) sim.ApplyCommand(FromLcm(*latest));
      latest.reset();
    }
    sim.StepPeriod();
    // Pace: sim time t is due at wall time t0 + t / speed; messages are handled meanwhile.
    if (speed > 0) bus::HandleUntil(*lcm, t0 + std::llround(sim.time_s() / speed * 1e6));
    publisher.Publish(sim.observation());
  }
  run.wall_time_s = static_cast<double>(bus::MonotonicMicros() - t0) * 1e-6;
  run.commands_received = commands.received();
  run.commands_malformed = commands.undecodable();

  if (!opt.quiet) std::fputs(SummaryText(sim, run).c_str(), stdout);
  if (!opt.summary_path.empty()) {
    std::ofstream out(opt.summary_path);
    out << SummaryJson(sim, run);
    if (!out) {
      std::fprintf(stderr, "hexapod-sim: cannot write the summary to %s\n",
                   opt.summary_path.c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace
}  // namespace hexapod::sim

int main(int argc, char** argv) {
  hexapod::sim::Options opt;
  CLI::App app{
      "hexapod-sim: TigerBug as a rigid-body model in ODE. Executes HEXAPOD_JOINT_CMD with "
      "modelled servos\n"
      "and publishes HEXAPOD_JOINT_STATE (source = sim), HEXAPOD_IMU, HEXAPOD_GPS and "
      "HEXAPOD_SIM_TRUTH,\n"
      "all stamped with sim time. Prints a run summary at exit."};
  app.add_option("--config", opt.config, "Robot description (TOML)")->capture_default_str();
  app.add_option("--sim-config", opt.sim_config,
                 "Simulator parameters: physics, contacts, sensor noise, seed (TOML)")
      ->capture_default_str();
  hexapod::bus::AddLcmUrlFlag(app, &opt.lcm_url);
  app.add_option("--speed", opt.speed,
                 "Pace sim time at X times real time; 0 = as fast as possible "
                 "(default 1, or 0 with --lockstep)")
      ->check(hexapod::bus::FiniteRange(0.0, 1e6));
  app.add_flag("--lockstep", opt.lockstep,
               "Lockstep with the gait controller: publish the state of tick n, wait for the "
               "HEXAPOD_JOINT_CMD with "
               "state_tick == n, apply it, simulate one control period");
  app.add_option("--lockstep-timeout", opt.lockstep_timeout_s,
                 "Seconds (wall) to wait for a lockstep answer before holding the last command and "
                 "going on")
      ->check(hexapod::bus::FiniteRange(1e-3, 3600.0))
      ->capture_default_str();
  app.add_option("--duration", opt.duration_s,
                 "Stop after S seconds of sim time (0 = run until SIGINT/SIGTERM)")
      ->check(hexapod::bus::FiniteRange(0.0, 1e9))
      ->capture_default_str();
  app.add_option("--summary", opt.summary_path,
                 "Write the run summary as JSON to FILE (keys sim_time_s, wall_time_s, "
                 "real_time_factor, distance_m, "
                 "max_tilt_rad, ...)");
  app.add_option("--seed", opt.seed,
                 "Random seed of the sensor noise (overrides sim.seed of --sim-config)");
  app.add_option("--physics-rate", opt.physics_rate_hz,
                 "Physics steps per second (overrides sim.physics.rate; rounded to whole steps per "
                 "control period)")
      ->check(hexapod::bus::FiniteRange(10.0, 100000.0));
  app.add_option("--stepper", opt.stepper,
                 "ODE stepper: step (dWorldStep) or quickstep (overrides sim.physics.stepper)")
      ->check(CLI::IsMember({"step", "quickstep"}));
  app.add_option("--start", opt.start,
                 "Start pose: home (standing, feet on the ground) or rest (body on the ground)")
      ->check(CLI::IsMember({"home", "rest"}))
      ->capture_default_str();
  app.add_flag("--quiet", opt.quiet, "Print neither the start line nor the summary");
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;
  try {
    return hexapod::sim::Run(opt);
  } catch (const hexapod::ConfigError& e) {
    std::fprintf(stderr, "hexapod-sim: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hexapod-sim: %s\n", e.what());
    return 1;
  }
}
