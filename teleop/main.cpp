// hexapod-teleop: drives the robot from a gamepad (SDL2 GameController), the terminal
// keyboard, a timed command script, or a virtual gamepad fed from a file. Publishes
// HEXAPOD_TELEOP (teleop_cmd_t) and, for gamepads, HEXAPOD_GAMEPAD (gamepad_t) at a fixed
// rate and at once on change. This file parses flags, loads the files and picks a runner
// (runners.h); the logic is in mapping.h, keyboard.h and script_player.h.

#include <sched.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "bus/bus_auth.h"
#include "bus/channels.h"
#include "bus/flags.h"
#include "bus/lcm_shell.h"
#include "robot_model/description.h"
#include "teleop/command_script.h"
#include "teleop/mapping.h"
#include "teleop/runners.h"
#include "teleop/sdl_gamepad.h"
#include "teleop/teleop_clock.h"
#include "teleop/virtual_gamepad_script.h"

namespace hexapod::teleop {
namespace {

std::atomic<bool> g_hangup{false};
void OnHangup(int) { g_hangup.store(true); }
bool Stop() { return bus::StopRequested() || g_hangup.load(); }

void Log(const std::string& s) { std::cerr << "hexapod-teleop: " << s << "\n" << std::flush; }

std::string DefaultSender() {
  char host[256] = "host";
  if (gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "host");
  host[sizeof host - 1] = '\0';
  return "teleop-" + std::string(host) + "-" + std::to_string(getpid());
}

int Main(int argc, char** argv) {
  CLI::App app{
      "hexapod-teleop: drive the hexapod from an Xbox 360-style gamepad (SDL2 GameController),\n"
      "the terminal keyboard, a timed command script, or a virtual gamepad fed from a file.\n"
      "Publishes HEXAPOD_TELEOP (teleop_cmd_t) and, with a gamepad, HEXAPOD_GAMEPAD\n"
      "(gamepad_t) at a fixed rate and at once on change. Layout and key table:\n"
      "teleop/README.md.",
      "hexapod-teleop"};
  bus::BusFlags bus_flags;
  std::string config_path = DefaultConfigPath(), mapping_path = DefaultMappingPath();
  std::string device, controller_db, sender = DefaultSender(), script_path, virtual_path;
  double rate_hz = 50, max_rate_hz = 200;
  bool keyboard = false, sim_clock = false, list_devices = false, quiet = false, realtime = false;
  bus::AddBusFlags(app, &bus_flags);
  bus::AddAuthFlags(app, &bus_flags);
  app.add_option("--config", config_path,
                 "robot description TOML: start values and limits of stride and foot height")
      ->capture_default_str();
  app.add_option("--mapping", mapping_path, "button/axis mapping TOML ($HEXAPOD_TELEOP_MAPPING)")
      ->capture_default_str();
  app.add_option("--device", device,
                 "gamepad to use: SDL device INDEX (see --list-devices) or a NAME substring "
                 "(case-insensitive); default: the first game controller");
  app.add_option("--controller-db", controller_db,
                 "extra SDL controller mappings (gamecontrollerdb.txt format), added to SDL's "
                 "database with SDL_GameControllerAddMappingsFromFile");
  app.add_option("--rate", rate_hz, "fixed publish rate, Hz (also publishes at once on change)")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(1.0, 1000.0));
  app.add_option("--max-rate", max_rate_hz,
                 "cap on the publish rate when the input changes continuously, Hz (>= --rate)")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(1.0, 5000.0));
  app.add_option("--sender", sender, "sender id in every message")->capture_default_str();
  auto* kb =
      app.add_flag("--keyboard", keyboard, "drive from this terminal's keyboard (raw stdin)");
  auto* sc = app.add_option("--script", script_path,
                            "play a timed command file (teleop/command_script.h format) and exit");
  auto* vg = app.add_option("--virtual-gamepad", virtual_path,
                            "attach an SDL virtual gamepad fed from FILE "
                            "(teleop/virtual_gamepad_script.h format); exits at its 'end'");
  auto* sim = app.add_flag("--sim-clock", sim_clock,
                           "with --script: follow the simulator's time (HEXAPOD_JOINT_STATE "
                           "utime, source SIM) instead of the wall clock");
  auto* ld = app.add_flag("--list-devices", list_devices, "list the joysticks SDL sees and exit");
  app.add_flag("--quiet", quiet, "no log lines about mode requests");
  double report_s = 0;
  app.add_option("--report", report_s,
                 "with --script: print t=<script time> on stdout every S seconds of it")
      ->check(hexapod::bus::FiniteRange(0.0, 3600.0));
  app.add_flag("--realtime", realtime,
               "run under SCHED_FIFO (priority 10) when permitted, so a loaded computer does not "
               "delay the heartbeat; a warning (and normal scheduling) otherwise");
  kb->excludes(sc)->excludes(vg)->excludes(ld);
  sc->excludes(vg)->excludes(ld);
  vg->excludes(ld);
  sim->needs(sc);
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;
  if (max_rate_hz < rate_hz) {
    std::cerr << "hexapod-teleop: error: --max-rate (" << max_rate_hz << ") must be >= --rate ("
              << rate_hz << ")\n";
    return 2;
  }
  if (sender.empty() || sender.size() > 128) {
    std::cerr << "hexapod-teleop: error: --sender must be 1..128 characters\n";
    return 2;
  }
  if (!device.empty() && (keyboard || !script_path.empty())) {
    std::cerr
        << "hexapod-teleop: error: --device applies to gamepads, not to --keyboard/--script\n";
    return 2;
  }

  RunContext ctx;
  ctx.stop = Stop;
  ctx.log = Log;
  std::optional<CommandScript> script;
  try {
    const RobotDescription robot = LoadRobotDescription(config_path);
    ctx.mapping = LoadMappingConfig(mapping_path);
    ctx.limits =
        MakeGaitLimits(ctx.mapping, robot.gait.stride_m, robot.gait.foot_height_m, robot.gait.name);
    if (!script_path.empty()) {
      script = LoadCommandScript(script_path);
      for (const std::string& w : ScriptWarnings(*script, script_path, robot.gait.stride_m))
        std::cerr << "hexapod-teleop: warning: " << w << "\n";
    }
    if (!virtual_path.empty()) LoadVirtualGamepadScript(virtual_path);  // fail before LCM
  } catch (const std::exception& e) {
    std::cerr << "hexapod-teleop: error: " << e.what() << "\n";
    return 2;
  }
  ctx.period_s = 1.0 / rate_hz;
  ctx.min_interval_s = 1.0 / max_rate_hz;
  ctx.quiet = quiet;
  ctx.report_period_s = report_s;

  if (list_devices) {
    SdlGamepads pads(DeviceSelector{}, controller_db, [](const std::string&) {});
    std::cout << pads.ListDevices();
    return 0;
  }

  const bus::BusAuth auth = bus::ResolveAuth(bus_flags);
  const bus::RobotChannels ch(bus_flags.robot);
  std::optional<bus::Signer> signer;
  if (auth.key) signer.emplace(*auth.key, bus::WallTimeMicros());
  std::unique_ptr<lcm::LCM> lcm(bus::OpenLcm(bus_flags.lcm_url));
  TeleopPublisher pub(*lcm, sender, ch, std::move(signer));
  ctx.lcm = lcm.get();
  ctx.pub = &pub;
  bus::InstallStopHandlers();
  std::signal(SIGHUP, OnHangup);
  std::signal(SIGPIPE, SIG_IGN);
  if (realtime) {
    sched_param sp{};
    sp.sched_priority = 10;
    if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0)
      Log(std::string("--realtime: cannot use SCHED_FIFO (") + std::strerror(errno) +
          "); running with normal scheduling");
  }
  if (!quiet)
    Log("sender '" + sender + "', " + std::to_string(rate_hz) + " Hz on " + pub.teleop_channel() +
        (pub.signing() ? ", signed" : ""));

  int rc = 0;
  if (keyboard) {
    rc = RunKeyboard(ctx);
  } else if (script && sim_clock) {
    SimTimeClock clock(*lcm, ch(channels::kJointState), Stop, Log);
    Log("--sim-clock: following the simulator's time (HEXAPOD_JOINT_STATE, source SIM)");
    rc = RunScript(ctx, *script, clock);
    Log("followed " + std::to_string(clock.followed()) + " simulator states");
    if (!clock.IgnoredSummary().empty()) Log("ignored joint states: " + clock.IgnoredSummary());
  } else if (script) {
    WallClock clock(Stop);
    rc = RunScript(ctx, *script, clock);
  } else {
    rc = RunGamepad(ctx, device, controller_db, virtual_path);
  }
  if (pub.errors() > 0) Log(std::to_string(pub.errors()) + " publish errors (LCM)");
  return rc;
}

}  // namespace
}  // namespace hexapod::teleop

int main(int argc, char** argv) {
  try {
    return hexapod::teleop::Main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "hexapod-teleop: error: " << e.what() << "\n";
    return 1;
  }
}
