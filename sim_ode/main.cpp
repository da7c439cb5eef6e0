// hexapod-sim: the thin shell around the simulator core. Parses flags, wires LCM, and runs
// the loop: free-running (paced to the wall clock times --speed) or in lockstep with the gait
// controller. Joint commands pass the command gate first (bus/command_gate.h: signatures,
// one controller at a time). See sim_ode/README.md.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "bus/bus_auth.h"
#include "bus/channels.h"
#include "bus/command_gate.h"
#include "bus/inbox.h"
#include "bus/lcm_shell.h"
#include "bus/robot_channels.h"
#include "sim_ode/sim_lcm.h"
#include "sim_ode/sim_options.h"
#include "sim_ode/sim_publisher.h"
#include "sim_ode/simulator.h"
#include "sim_ode/summary.h"
#include "terrain/terrain.h"

namespace hexapod::sim {
namespace {

int Run(const Options& opt) {
  const RobotDescription robot = LoadRobotDescription(opt.config);
  SimConfig config = LoadSimConfig(opt.sim_config);
  if (opt.seed) config.seed = *opt.seed;
  if (opt.physics_rate_hz) config.physics_rate_hz = *opt.physics_rate_hz;
  if (opt.stepper == "step") config.stepper = Stepper::kStep;
  if (opt.stepper == "quickstep") config.stepper = Stepper::kQuickStep;
  const StartPose start = ParseStartPose(opt.start);
  const Terrain terrain = opt.terrain.empty() ? Terrain{} : LoadTerrain(opt.terrain);
  sim_settings_t settings{};
  settings.terrain_path = opt.terrain;
  settings.terrain_hash = opt.terrain.empty() ? 0 : FileHash(opt.terrain);
  settings.sim_config_path = opt.sim_config;
  settings.sim_config_hash = FileHash(opt.sim_config);
  settings.seed = static_cast<int64_t>(config.seed);
  settings.physics_rate_hz = config.physics_rate_hz;
  // --fail-leg: leg 0 = none.
  const LegFailure fail_leg = opt.fail_leg.empty() ? LegFailure{} : ParseFailLeg(opt.fail_leg);
  // Lockstep runs as fast as the controller answers unless a speed is asked for.
  const double speed = opt.speed.value_or(opt.lockstep ? 0.0 : 1.0);
  const bus::RobotChannels ch(opt.bus.robot);
  bus::CommandGate gate(bus::ResolveAuth(opt.bus).key, std::llround(opt.bus.takeover_s * 1e6),
                        ch(channels::kJointCmd));

  std::unique_ptr<lcm::LCM> lcm(bus::OpenLcm(opt.bus.lcm_url));
  std::optional<joint_cmd_t> latest;  // the newest admitted command since the last look
  bus::Inbox<joint_cmd_t> commands(
      *lcm, ch(channels::kJointCmd),
      [&](const joint_cmd_t& m) {
        if (gate.Admit(m, bus::WallTimeMicros(), bus::MonotonicMicros())) latest = m;
      },
      [&](bus::DecodeStatus s) {
        gate.CountReject(std::string("undecodable_") + bus::DecodeStatusName(s));
      });
  SimPublisher publisher(*lcm, ch);
  bus::InstallStopHandlers();

  Simulator sim(robot, config, start, terrain);
  RunInfo run;
  if (!opt.quiet) {
    std::fputs(StartLine(sim, config, opt.start, opt.lockstep, speed).c_str(), stderr);
    if (!terrain.flat())
      std::fprintf(stderr, "hexapod-sim: terrain %s (hash %016llx): %s\n", opt.terrain.c_str(),
                   static_cast<unsigned long long>(settings.terrain_hash),
                   TerrainText(terrain).c_str());
  }
  const int64_t status_every = std::max<int64_t>(1, std::llround(robot.gait.control_rate_hz));

  const int64_t t0 = bus::MonotonicMicros();
  auto done = [&] {
    return bus::StopRequested() || (opt.duration_s > 0 && sim.time_s() >= opt.duration_s - 1e-9);
  };
  publisher.PublishSettings(sim, settings);
  publisher.Publish(sim.observation());
  while (!done()) {
    if (fail_leg.leg > 0 && !sim.leg_failed(fail_leg.leg - 1) &&
        sim.time_s() >= fail_leg.at_s - 1e-9) {
      sim.FailLeg(fail_leg.leg - 1);
      if (!opt.quiet)
        std::fprintf(stderr, "hexapod-sim: leg %d lost torque at %.3f s\n", fail_leg.leg,
                     sim.time_s());
    }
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
    run.commands_received = commands.received() + commands.undecodable();
    run.refused = gate.rejects();
    run.controller_takeovers = gate.takeovers();
    if (sim.tick() % status_every == 0) {
      publisher.PublishStatus(sim, run, gate);
      publisher.PublishSettings(sim, settings);
    }
  }
  run.wall_time_s = static_cast<double>(bus::MonotonicMicros() - t0) * 1e-6;
  run.commands_received = commands.received() + commands.undecodable();
  run.refused = gate.rejects();
  run.controller_takeovers = gate.takeovers();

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
      "and publishes HEXAPOD_JOINT_STATE (source = sim), HEXAPOD_IMU, HEXAPOD_GPS, "
      "HEXAPOD_SIM_TRUTH\nand HEXAPOD_SIM_STATUS, all stamped with sim time. Prints a run "
      "summary at exit."};
  hexapod::sim::AddSimFlags(app, &opt);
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
