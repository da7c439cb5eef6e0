// hexapod-teleop: drives the robot from a gamepad (SDL2 GameController), the terminal
// keyboard, a timed command script, or a virtual gamepad fed from a file. Publishes
// HEXAPOD_TELEOP (teleop_cmd_t) and, for gamepads, HEXAPOD_GAMEPAD (gamepad_t) at a fixed
// rate and at once on change. This file parses flags, loads the files and picks a runner
// (runners.h); the logic is in mapping.h, keyboard.h and script_player.h.

#include <sched.h>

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
#include "robot_model/number_text.h"
#include "teleop/command_script.h"
#include "teleop/mapping.h"
#include "teleop/runners.h"
#include "teleop/sdl_gamepad.h"
#include "teleop/teleop_clock.h"
#include "teleop/teleop_options.h"
#include "teleop/virtual_gamepad_script.h"

namespace hexapod::teleop {
namespace {

std::atomic<bool> g_hangup{false};
void OnHangup(int) { g_hangup.store(true); }
bool Stop() { return bus::StopRequested() || g_hangup.load(); }

void Log(const std::string& s) { std::cerr << "hexapod-teleop: " << s << "\n" << std::flush; }

int Main(int argc, char** argv) {
  TeleopOptions o;
  if (auto exit_code = ParseTeleopOptions(argc, argv, &o)) return *exit_code;
  RunContext ctx;
  ctx.stop = Stop;
  ctx.log = Log;
  std::optional<CommandScript> script;
  try {
    const RobotDescription robot = LoadRobotDescription(o.config_path);
    ctx.mapping = LoadMappingConfig(o.mapping_path);
    ctx.limits =
        MakeGaitLimits(ctx.mapping, robot.gait.stride_m, robot.gait.foot_height_m, robot.gait.name);
    if (!o.script_path.empty()) {
      script = LoadCommandScript(o.script_path);
      for (const std::string& w : ScriptWarnings(*script, o.script_path, robot.gait.stride_m))
        std::cerr << "hexapod-teleop: warning: " << w << "\n";
    }
    if (!o.virtual_path.empty()) LoadVirtualGamepadScript(o.virtual_path);  // fail before LCM
  } catch (const std::exception& e) {
    std::cerr << "hexapod-teleop: error: " << e.what() << "\n";
    return 2;
  }
  ctx.period_s = 1.0 / o.rate_hz;
  ctx.min_interval_s = 1.0 / o.max_rate_hz;
  ctx.quiet = o.quiet;
  ctx.report_period_s = o.report_s;

  if (o.list_devices) {
    SdlGamepads pads(DeviceSelector{}, o.controller_db, [](const std::string&) {});
    std::cout << pads.ListDevices();
    return 0;
  }

  const bus::BusAuth auth = bus::ResolveAuth(o.bus);
  const bus::RobotChannels ch(o.bus.robot);
  std::optional<bus::Signer> signer;
  if (auth.key) signer.emplace(*auth.key, bus::WallTimeMicros());
  std::unique_ptr<lcm::LCM> lcm(bus::OpenLcm(o.bus.lcm_url));
  TeleopPublisher pub(*lcm, o.sender, ch, std::move(signer));
  ctx.lcm = lcm.get();
  ctx.pub = &pub;
  ctx.gait_status_channel = ch(channels::kGaitStatus);
  bus::InstallStopHandlers();
  std::signal(SIGHUP, OnHangup);
  std::signal(SIGPIPE, SIG_IGN);
  if (o.realtime) {
    sched_param sp{};
    sp.sched_priority = 10;
    if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0)
      Log(std::string("--realtime: cannot use SCHED_FIFO (") + std::strerror(errno) +
          "); running with normal scheduling");
  }
  if (!o.quiet)
    Log("sender '" + o.sender + "', " + NumberText(o.rate_hz) + " Hz on " + pub.teleop_channel() +
        (pub.signing() ? ", signed" : ""));

  int rc = 0;
  if (o.keyboard) {
    rc = RunKeyboard(ctx);
  } else if (script && o.sim_clock) {
    SimTimeClock clock(*lcm, ch(channels::kJointState), Stop, Log);
    Log("--sim-clock: following the simulator's time (HEXAPOD_JOINT_STATE, source SIM)");
    rc = RunScript(ctx, *script, clock);
    Log("followed " + std::to_string(clock.followed()) + " simulator states");
    if (!clock.IgnoredSummary().empty()) Log("ignored joint states: " + clock.IgnoredSummary());
  } else if (script) {
    WallClock clock(Stop);
    rc = RunScript(ctx, *script, clock);
  } else {
    rc = RunGamepad(ctx, o.device, o.controller_db, o.virtual_path);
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
