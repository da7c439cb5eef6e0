// hexapod-teleop's command line (teleop_options.h).
#include "teleop/teleop_options.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "robot_model/description.h"
#include "teleop/mapping_config.h"

namespace hexapod::teleop {
namespace {

std::string DefaultSender() {
  char host[256] = "host";
  if (gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "host");
  host[sizeof host - 1] = '\0';
  return "teleop-" + std::string(host) + "-" + std::to_string(getpid());
}

}  // namespace

std::optional<int> ParseTeleopOptions(int argc, char** argv, TeleopOptions* opt) {
  CLI::App app{
      "hexapod-teleop: drive the hexapod from an Xbox 360-style gamepad (SDL2 GameController),\n"
      "the terminal keyboard, a timed command script, or a virtual gamepad fed from a file.\n"
      "Publishes HEXAPOD_TELEOP (teleop_cmd_t) and, with a gamepad, HEXAPOD_GAMEPAD\n"
      "(gamepad_t) at a fixed rate and at once on change. Layout and key table:\n"
      "teleop/README.md.",
      "hexapod-teleop"};
  TeleopOptions& o = *opt;
  o.config_path = DefaultConfigPath();
  o.mapping_path = DefaultMappingPath();
  o.sender = DefaultSender();
  bus::AddBusFlags(app, &o.bus);
  bus::AddAuthFlags(app, &o.bus);
  app.add_option("--config", o.config_path,
                 "robot description TOML: start values and limits of stride and foot height")
      ->capture_default_str();
  app.add_option("--mapping", o.mapping_path, "button/axis mapping TOML ($HEXAPOD_TELEOP_MAPPING)")
      ->capture_default_str();
  app.add_option("--device", o.device,
                 "gamepad to use: SDL device INDEX (see --list-devices) or a NAME substring "
                 "(case-insensitive); default: the first game controller");
  app.add_option("--controller-db", o.controller_db,
                 "extra SDL controller mappings (gamecontrollerdb.txt format), added to SDL's "
                 "database with SDL_GameControllerAddMappingsFromFile");
  app.add_option("--rate", o.rate_hz, "fixed publish rate, Hz (also publishes at once on change)")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(1.0, 1000.0));
  app.add_option("--max-rate", o.max_rate_hz,
                 "cap on the publish rate when the input changes continuously, Hz (>= --rate)")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(1.0, 5000.0));
  app.add_option("--sender", o.sender, "sender id in every message")->capture_default_str();
  auto* kb =
      app.add_flag("--keyboard", o.keyboard, "drive from this terminal's keyboard (raw stdin)");
  auto* sc = app.add_option("--script", o.script_path,
                            "play a timed command file (teleop/command_script.h format) and exit");
  auto* vg = app.add_option("--virtual-gamepad", o.virtual_path,
                            "attach an SDL virtual gamepad fed from FILE "
                            "(teleop/virtual_gamepad_script.h format); exits at its 'end'");
  auto* sim = app.add_flag("--sim-clock", o.sim_clock,
                           "with --script: follow the simulator's time (HEXAPOD_JOINT_STATE "
                           "utime, source SIM) instead of the wall clock");
  auto* ld = app.add_flag("--list-devices", o.list_devices, "list the joysticks SDL sees and exit");
  app.add_flag("--quiet", o.quiet, "no log lines about mode requests");
  app.add_option("--report", o.report_s,
                 "with --script: print t=<script time> on stdout every S seconds of it")
      ->check(hexapod::bus::FiniteRange(0.0, 3600.0));
  app.add_flag("--realtime", o.realtime,
               "run under SCHED_FIFO (priority 10) when permitted, so a loaded computer does not "
               "delay the heartbeat; a warning (and normal scheduling) otherwise");
  kb->excludes(sc)->excludes(vg)->excludes(ld);
  sc->excludes(vg)->excludes(ld);
  vg->excludes(ld);
  sim->needs(sc);
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return exit_code;
  if (o.max_rate_hz < o.rate_hz) {
    std::cerr << "hexapod-teleop: error: --max-rate (" << o.max_rate_hz << ") must be >= --rate ("
              << o.rate_hz << ")\n";
    return 2;
  }
  if (o.sender.empty() || o.sender.size() > 128) {
    std::cerr << "hexapod-teleop: error: --sender must be 1..128 characters\n";
    return 2;
  }
  if (!o.device.empty() && (o.keyboard || !o.script_path.empty())) {
    std::cerr
        << "hexapod-teleop: error: --device applies to gamepads, not to --keyboard/--script\n";
    return 2;
  }
  return std::nullopt;
}

}  // namespace hexapod::teleop
