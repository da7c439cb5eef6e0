// hexapod-gait: the gait controller process. Subscribes HEXAPOD_TELEOP, HEXAPOD_JOINT_STATE
// and HEXAPOD_IMU; publishes HEXAPOD_JOINT_CMD and HEXAPOD_GAIT_STATUS once per tick, and its
// settings on HEXAPOD_GAIT_CONFIG at the first tick and then once a second (for replay).
// All logic is in Controller (controller.h); this file parses flags, wires LCM and loops:
//   wall clock (default): its own fixed-rate timer (bus::Pacer), utime = wall time;
//   --lockstep: one tick per next simulator state (bus::SimClock), with state_tick = that
//               state's tick and utime = its sim time.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "bus/channels.h"
#include "bus/flags.h"
#include "bus/inbox.h"
#include "bus/lcm_shell.h"
#include "bus/sim_clock.h"
#include "gait_controller/controller.h"
#include "gait_controller/controller_flags.h"
#include "gait_controller/controller_lcm.h"

namespace {

using namespace hexapod;

class Shell {
 public:
  Shell(lcm::LCM& lcm, gait::ControllerLcm& controller, gait_config_t config, bool lockstep)
      : lcm_(lcm), controller_(controller), config_(std::move(config)), lockstep_(lockstep) {
    config_every_ = std::max<int64_t>(1, std::llround(controller.config().core.control_rate_hz));
  }

  // Undecodable messages are counted by the controller, per channel and reason.
  auto RejectAs(const char* what) {
    return [this, what](bus::DecodeStatus s) {
      controller_.CountReject(std::string(what) + "_" + bus::DecodeStatusName(s));
    };
  }

  void OnJointState(const joint_state_t& m) {
    if (!lockstep_) {
      controller_.OnJointState(m);
      return;
    }
    // Lockstep: each next simulator state triggers exactly one controller tick; a simulator
    // state out of sequence is not the simulator's.
    const bus::SimClock::Offer offer = sim_clock_.Accept(m.source, m.tick, m.utime);
    if (offer == bus::SimClock::Offer::kOutOfSequence) {
      controller_.CountReject("joint_state_out_of_sequence");
      return;
    }
    controller_.OnJointState(m);
    if (offer == bus::SimClock::Offer::kAdvanced) Tick(m.utime, m.tick);
  }

  void Tick(int64_t utime, int64_t state_tick = -1) {
    const joint_cmd_t cmd = controller_.Tick(tick_++, utime, state_tick);
    if (cmd.tick % config_every_ == 0) {  // before the command, so a log has it first
      config_.utime = cmd.utime;
      config_.tick = cmd.tick;
      lcm_.publish(channels::kGaitConfig, &config_);
    }
    if (controller_.started()) lcm_.publish(channels::kJointCmd, &cmd);
    const gait_status_t status = controller_.Status();
    lcm_.publish(channels::kGaitStatus, &status);
  }

  int64_t ticks() const { return tick_; }

 private:
  lcm::LCM& lcm_;
  gait::ControllerLcm& controller_;
  gait_config_t config_;  // utime and tick set at each publication
  bool lockstep_;
  int64_t config_every_;  // ticks: once a second
  int64_t tick_ = 0;
  bus::SimClock sim_clock_;  // lockstep only
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "hexapod-gait: the gait controller. Turns HEXAPOD_TELEOP commands into HEXAPOD_JOINT_CMD "
      "at a fixed rate with the paper's method (differential IK, body manipulation, "
      "pair/tripod/wave gaits), and publishes HEXAPOD_GAIT_STATUS every tick. Safe against bad "
      "input: deadman, one driver at a time, e-stop, validation with reject counters. See "
      "gait_controller/README.md."};
  std::string lcm_url, config = DefaultConfigPath();
  bool lockstep = false;
  gait::ControllerFlags flags;
  hexapod::bus::AddLcmUrlFlag(app, &lcm_url);
  app.add_option("--config", config, "robot description (TOML)")->capture_default_str();
  app.add_flag("--lockstep", lockstep,
               "tick once per next HEXAPOD_JOINT_STATE from the simulator (source SIM) instead "
               "of the wall clock");
  gait::AddControllerFlags(app, &flags);
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;

  std::unique_ptr<lcm::LCM> lcm;
  std::unique_ptr<gait::ControllerLcm> controller;
  try {
    const RobotDescription robot = gait::WithRate(LoadRobotDescription(config), flags);
    gait::ControllerConfig cfg = gait::ControllerConfig::FromDescription(robot);
    gait::ApplyControllerFlags(app, flags, /*only_given=*/false, &cfg);
    controller = std::make_unique<gait::ControllerLcm>(robot, cfg);
    lcm.reset(bus::OpenLcm(lcm_url));
  } catch (const std::exception& e) {
    std::cerr << "hexapod-gait: " << e.what() << "\n";
    return 2;
  }

  gait_config_t config_msg = gait::ConfigMessage(controller->config());
  config_msg.description_path = config;
  config_msg.description_hash = FileHash(config);
  config_msg.lockstep = lockstep;
  Shell shell(*lcm, *controller, config_msg, lockstep);
  bus::Inbox<teleop_cmd_t> teleop(
      *lcm, channels::kTeleop, [&](const teleop_cmd_t& m) { controller->OnTeleop(m); },
      shell.RejectAs("teleop"));
  bus::Inbox<joint_state_t> states(
      *lcm, channels::kJointState, [&](const joint_state_t& m) { shell.OnJointState(m); },
      shell.RejectAs("joint_state"));
  bus::Inbox<imu_t> imu(
      *lcm, channels::kImu, [&](const imu_t& m) { controller->OnImu(m); }, shell.RejectAs("imu"));
  bus::InstallStopHandlers();
  const double hz = controller->config().core.control_rate_hz;
  std::cerr << "hexapod-gait: " << (lockstep ? "lockstep with the simulator" : "wall clock")
            << " at " << hz << " Hz, deadman " << controller->config().deadman_ticks << " ticks\n";

  bus::Pacer pacer(lockstep ? 0 : std::llround(1e6 / hz));
  while (!bus::StopRequested()) {
    if (lockstep) {
      bus::HandleFor(*lcm, 100);
      continue;
    }
    pacer.WaitAndHandle(*lcm);
    if (!bus::StopRequested()) shell.Tick(bus::WallTimeMicros());
  }
  std::cerr << "hexapod-gait: stopped after " << shell.ticks() << " ticks, " << pacer.overruns()
            << " overruns, " << controller->reject_total() << " rejected inputs\n";
  return 0;
}
