// hexapod-gait: the gait controller process. Subscribes HEXAPOD_TELEOP, HEXAPOD_JOINT_STATE
// and HEXAPOD_IMU; publishes HEXAPOD_JOINT_CMD and HEXAPOD_GAIT_STATUS once per tick, and its
// settings on HEXAPOD_GAIT_CONFIG at the first tick and then once a second (for replay).
// All logic is in Controller (controller.h); this file parses flags, wires LCM and loops:
//   wall clock (default): its own fixed-rate timer, utime = wall time;
//   --lockstep: one tick per new HEXAPOD_JOINT_STATE from the simulator (source SIM), with
//               state_tick = that state's tick and utime = its sim time.

#include <sys/select.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "bus/flags.h"
#include "bus/channels.h"
#include "bus/lcm_shell.h"
#include "gait_controller/controller.h"

namespace {

using namespace hexapod;

struct Shell {
  lcm::LCM* lcm;
  gait::Controller* controller;
  bool lockstep = false;
  gait_config_t config{};     // filled in main; utime and tick set at each publication
  int64_t config_every = 50;  // ticks: once a second
  int64_t tick = 0;
  int64_t last_state_tick = INT64_MIN;
  int64_t overruns = 0;

  template <typename T>
  bool Decode(const lcm::ReceiveBuffer* rbuf, T* msg, const char* what) {
    const bus::DecodeStatus status = bus::SafeDecode(rbuf, msg);
    if (status == bus::DecodeStatus::kOk) return true;
    controller->CountReject(std::string(what) + "_" + bus::DecodeStatusName(status));
    return false;
  }

  void OnTeleop(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    teleop_cmd_t m;
    if (Decode(rbuf, &m, "teleop")) controller->OnTeleop(m);
  }
  void OnImu(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    imu_t m;
    if (Decode(rbuf, &m, "imu")) controller->OnImu(m);
  }
  void OnJointState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    joint_state_t m;
    if (!Decode(rbuf, &m, "joint_state")) return;
    controller->OnJointState(m);
    // Lockstep: each new simulator tick triggers exactly one controller tick.
    if (lockstep && m.source == joint_state_t::SOURCE_SIM && m.tick != last_state_tick) {
      last_state_tick = m.tick;
      Publish(controller->Tick(tick++, m.utime, m.tick));
    }
  }

  void Publish(const joint_cmd_t& cmd) {
    if (cmd.tick % config_every == 0) {  // before the command, so a log has it first
      config.utime = cmd.utime;
      config.tick = cmd.tick;
      lcm->publish(channels::kGaitConfig, &config);
    }
    if (controller->started()) lcm->publish(channels::kJointCmd, &cmd);
    const gait_status_t status = controller->Status();
    lcm->publish(channels::kGaitStatus, &status);
  }

  // Dispatches messages until the monotonic deadline (microseconds).
  void HandleUntil(int64_t deadline_us) {
    const int fd = lcm->getFileno();
    while (!bus::StopRequested()) {
      const int64_t left = deadline_us - bus::MonotonicMicros();
      if (left <= 0) return;
      fd_set fds;
      FD_ZERO(&fds);
      FD_SET(fd, &fds);
      timeval tv{static_cast<time_t>(left / 1000000), static_cast<suseconds_t>(left % 1000000)};
      const int r = select(fd + 1, &fds, nullptr, nullptr, &tv);
      if (r > 0) lcm->handle();
      if (r < 0 && errno != EINTR) return;
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "hexapod-gait: the gait controller. Turns HEXAPOD_TELEOP commands into HEXAPOD_JOINT_CMD at "
      "a fixed "
      "rate with the paper's method (differential IK, body manipulation, pair/tripod/wave gaits), "
      "and "
      "publishes HEXAPOD_GAIT_STATUS every tick. Safe against bad input: deadman, one driver at a "
      "time, "
      "e-stop, validation with reject counters. See gait_controller/README.md."};
  std::string lcm_url, config = DefaultConfigPath(), ik_mode = "closed";
  double rate = 0, deadman_s = 0.5, startup_s = 0.5,
         touchdown_timeout_s = gait::kDefaultTouchdownTimeoutS,
         touchdown_tolerance_m = gait::kDefaultTouchdownToleranceM;
  bool lockstep = false, auto_stand = false, no_recentre = false;
  hexapod::bus::AddLcmUrlFlag(app, &lcm_url);
  app.add_option("--config", config, "robot description (TOML)")->capture_default_str();
  app.add_option("--rate", rate,
                 "control rate in Hz (default: the description's gait.control_rate, 50)")
      ->check(hexapod::bus::FiniteRange(1.0, 1000.0));
  app.add_flag("--lockstep", lockstep,
               "tick once per new HEXAPOD_JOINT_STATE from the simulator (source SIM) instead of "
               "the wall clock");
  app.add_flag("--auto-stand", auto_stand,
               "stand up as soon as started, without a teleop stand request");
  app.add_option("--deadman", deadman_s,
                 "seconds (converted to ticks) without a new teleop seq before walking stops and "
                 "the lock frees")
      ->check(hexapod::bus::FiniteRange(0.001, 60.0))
      ->capture_default_str();
  app.add_option("--startup-window", startup_s,
                 "seconds to wait for a measured joint state before starting from the rest pose")
      ->check(hexapod::bus::FiniteRange(0.0, 60.0))
      ->capture_default_str();
  app.add_option("--ik-mode", ik_mode,
                 "closed (default: each tick corrects target - FK) or open (the paper's Eq. 2)")
      ->check(CLI::IsMember({"closed", "open"}))
      ->capture_default_str();
  app.add_option("--touchdown-timeout", touchdown_timeout_s,
                 "seconds a swing may wait at its end for its feet, measured, to reach the "
                 "ground they were sent to (0: never wait, the paper's fixed timing)")
      ->check(hexapod::bus::FiniteRange(0.0, 10.0))
      ->capture_default_str();
  app.add_option("--touchdown-tolerance", touchdown_tolerance_m,
                 "metres a measured foot may still be above its commanded touch-down point")
      ->check(hexapod::bus::FiniteRange(1e-5, 0.05))
      ->capture_default_str();
  app.add_flag("--no-recentre", no_recentre,
               "move the feet by the paper's Table II alone (no stance re-centring: the stance "
               "drifts when the walk vector or yaw rate changes)");
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;

  std::unique_ptr<lcm::LCM> lcm;
  std::unique_ptr<gait::Controller> controller;
  try {
    RobotDescription robot = LoadRobotDescription(config);
    if (rate > 0) robot.gait.control_rate_hz = rate;
    gait::ControllerConfig cfg = gait::ControllerConfig::FromDescription(robot);
    cfg.SetTimeouts(deadman_s, startup_s);
    cfg.auto_stand = auto_stand;
    cfg.core.ik_mode = ik_mode == "open" ? gait::IkMode::kOpenLoop : gait::IkMode::kClosedLoop;
    cfg.SetTouchdownTimeout(touchdown_timeout_s);
    cfg.core.touchdown_tolerance_m = touchdown_tolerance_m;
    cfg.core.recentre = !no_recentre;
    controller = std::make_unique<gait::Controller>(robot, cfg);
    lcm.reset(bus::OpenLcm(lcm_url));
  } catch (const ConfigError& e) {
    std::cerr << "hexapod-gait: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hexapod-gait: " << e.what() << "\n";
    return 2;
  }

  Shell shell{lcm.get(), controller.get(), lockstep};
  shell.config = gait::ConfigMessage(controller->config());
  shell.config.description_path = config;
  shell.config.description_hash = FileHash(config);
  shell.config.lockstep = lockstep;
  shell.config_every = std::max<int64_t>(1, std::llround(controller->config().core.control_rate_hz));
  lcm->subscribe(channels::kTeleop, &Shell::OnTeleop, &shell);
  lcm->subscribe(channels::kJointState, &Shell::OnJointState, &shell);
  lcm->subscribe(channels::kImu, &Shell::OnImu, &shell);
  bus::InstallStopHandlers();
  const double hz = controller->config().core.control_rate_hz;
  std::cerr << "hexapod-gait: " << (lockstep ? "lockstep with the simulator" : "wall clock")
            << " at " << hz << " Hz, deadman " << controller->config().deadman_ticks << " ticks\n";

  if (lockstep) {
    while (!bus::StopRequested()) bus::HandleFor(*lcm, 100);
  } else {
    const int64_t period_us = static_cast<int64_t>(std::llround(1e6 / hz));
    int64_t next = bus::MonotonicMicros() + period_us;
    while (!bus::StopRequested()) {
      shell.HandleUntil(next);
      if (bus::StopRequested()) break;
      shell.Publish(controller->Tick(shell.tick++, bus::WallTimeMicros()));
      next += period_us;
      const int64_t now = bus::MonotonicMicros();
      if (now > next) {  // fell behind by a whole period: count it and restart the schedule
        ++shell.overruns;
        next = now + period_us;
      }
    }
  }
  std::cerr << "hexapod-gait: stopped after " << shell.tick << " ticks, " << shell.overruns
            << " overruns, " << controller->reject_total() << " rejected inputs\n";
  return 0;
}
