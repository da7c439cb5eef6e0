// hexapod-gait: the gait controller process. Subscribes HEXAPOD_TELEOP, HEXAPOD_JOINT_STATE
// and HEXAPOD_IMU; publishes HEXAPOD_JOINT_CMD and HEXAPOD_GAIT_STATUS once per tick, and its
// settings on HEXAPOD_GAIT_CONFIG at the first tick and then once a second (for replay).
// With a key, teleop commands must be signed and joint commands are (bus/auth.h). All logic
// is in Controller (controller.h), the message handling in GaitShell (gait_shell.h); this
// file parses flags, wires LCM and loops:
//   wall clock (default): its own fixed-rate timer (bus::Pacer), utime = wall time;
//   --lockstep: one tick per next simulator state (bus::SimClock), with state_tick = that
//               state's tick and utime = its sim time.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "bus/bus_auth.h"
#include "bus/channels.h"
#include "bus/flags.h"
#include "bus/inbox.h"
#include "bus/lcm_shell.h"
#include "bus/robot_channels.h"
#include "gait_controller/controller_flags.h"
#include "gait_controller/controller_lcm.h"
#include "gait_controller/gait_shell.h"

using namespace hexapod;

int main(int argc, char** argv) {
  CLI::App app{
      "hexapod-gait: the gait controller. Turns HEXAPOD_TELEOP commands into HEXAPOD_JOINT_CMD "
      "at a fixed rate with the paper's method (differential IK, body manipulation, "
      "pair/tripod/wave gaits), and publishes HEXAPOD_GAIT_STATUS every tick. Safe against bad "
      "input: deadman, one driver at a time, e-stop, validation with reject counters. See "
      "gait_controller/README.md."};
  std::string config = DefaultConfigPath();
  bool lockstep = false;
  std::string controller_id_hex;
  gait::ControllerFlags flags;
  bus::BusFlags bus_flags;
  bus::AddBusFlags(app, &bus_flags);
  bus::AddAuthFlags(app, &bus_flags);
  app.add_option("--config", config, "robot description (TOML)")->capture_default_str();
  app.add_flag("--lockstep", lockstep,
               "tick once per next HEXAPOD_JOINT_STATE from the simulator (source SIM) instead "
               "of the wall clock");
  app.add_option("--controller-id", controller_id_hex,
                 "this controller's id in joint_cmd_t, hexadecimal, non-zero (default: random "
                 "per start; give one to make two lockstep runs byte-identical)")
      ->check([](const std::string& s) {
        char* end = nullptr;
        const unsigned long long v = std::strtoull(s.c_str(), &end, 16);
        return (s.empty() || *end != '\0' || v == 0 || s.size() > 16)
                   ? std::string("a non-zero hexadecimal id of at most 16 digits")
                   : std::string();
      });
  gait::AddControllerFlags(app, &flags);
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;

  std::unique_ptr<lcm::LCM> lcm;
  std::unique_ptr<gait::ControllerLcm> controller;
  bus::BusAuth auth;
  try {
    const RobotDescription robot = gait::WithRate(LoadRobotDescription(config), flags);
    gait::ControllerConfig cfg = gait::ControllerConfig::FromDescription(robot);
    gait::ApplyControllerFlags(app, flags, /*only_given=*/false, &cfg);
    cfg.controller_id =
        controller_id_hex.empty()
            ? bus::RandomId()
            : static_cast<int64_t>(std::strtoull(controller_id_hex.c_str(), nullptr, 16));
    controller = std::make_unique<gait::ControllerLcm>(robot, cfg);
    auth = bus::ResolveAuth(bus_flags);
    lcm.reset(bus::OpenLcm(bus_flags.lcm_url));
  } catch (const std::exception& e) {
    std::cerr << "hexapod-gait: " << e.what() << "\n";
    return 2;
  }

  gait_config_t config_msg = gait::ConfigMessage(controller->config());
  config_msg.description_path = config;
  config_msg.description_hash = FileHash(config);
  config_msg.lockstep = lockstep;
  config_msg.auth_required = auth.required();
  config_msg.auth_key_id = auth.key_id();
  const bus::RobotChannels ch(bus_flags.robot);
  gait::GaitShell shell(*lcm, *controller, config_msg, lockstep, ch, auth);
  bus::Inbox<teleop_cmd_t> teleop(
      *lcm, ch(channels::kTeleop), [&](const teleop_cmd_t& m) { shell.OnTeleop(m); },
      shell.RejectAs("teleop"));
  bus::Inbox<joint_state_t> states(
      *lcm, ch(channels::kJointState),
      [&](const joint_state_t& m) { shell.OnJointState(m, bus::MonotonicMicros()); },
      shell.RejectAs("joint_state"));
  bus::Inbox<imu_t> imu(
      *lcm, ch(channels::kImu), [&](const imu_t& m) { controller->OnImu(m); },
      shell.RejectAs("imu"));
  // Other controllers' commands: a conflict the status reports (its own come back too).
  bus::Inbox<joint_cmd_t> heard(*lcm, ch(channels::kJointCmd),
                                [&](const joint_cmd_t& m) { controller->OnJointCommandHeard(m); });
  bus::InstallStopHandlers();
  const double hz = controller->config().core.control_rate_hz;
  std::cerr << "hexapod-gait: " << (lockstep ? "lockstep with the simulator" : "wall clock")
            << " at " << hz << " Hz, deadman " << controller->config().deadman_ticks
            << " ticks, controller id " << std::hex << controller->config().controller_id
            << std::dec << (auth.required() ? ", signed commands" : "")
            << (bus_flags.robot.empty() ? "" : ", robot " + bus_flags.robot) << "\n";

  bus::Pacer pacer(lockstep ? 0 : std::llround(1e6 / hz));
  while (!bus::StopRequested()) {
    if (lockstep) {
      bus::HandleFor(*lcm, shell.tick_pending() ? 1 : 100);
      shell.Poll(bus::MonotonicMicros());
      continue;
    }
    pacer.WaitAndHandle(*lcm);
    if (!bus::StopRequested()) shell.Tick(bus::WallTimeMicros());
  }
  std::cerr << "hexapod-gait: stopped after " << shell.ticks() << " ticks, " << pacer.overruns()
            << " overruns, " << controller->reject_total() << " rejected inputs\n";
  return 0;
}
