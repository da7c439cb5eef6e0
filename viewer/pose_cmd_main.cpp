// hexapod-pose-cmd: commands one kinematic preview pose (viewer/preview.h) on
// HEXAPOD_JOINT_CMD, ramping to it from where the robot is, then holding it. A documentation
// tool: make_pictures.sh uses it to put the simulated robot into the body poses of the
// paper's Figs. 5-7 when no gait controller runs. Never run it beside hexapod-gait (two
// controllers on one channel: the servos follow whichever holds their lock).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "bus/bus_auth.h"
#include "bus/channels.h"
#include "bus/flags.h"
#include "bus/inbox.h"
#include "bus/lcm_shell.h"
#include "bus/robot_channels.h"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "robot_model/description.h"
#include "robot_model/kinematics.h"
#include "viewer/preview.h"

int main(int argc, char** argv) {
  hexapod::bus::BusFlags bus_flags;
  std::string config = hexapod::DefaultConfigPath(), pose;
  double ramp_s = 1.5, hold_s = 0, rate_hz = 50;
  CLI::App app{
      "hexapod-pose-cmd: ramps the robot to a pose computed from the kinematics and holds it,\n"
      "publishing HEXAPOD_JOINT_CMD (starting from the first HEXAPOD_JOINT_STATE it hears, else\n"
      "from home). For pictures of the simulator without a gait controller; never run it\n"
      "beside hexapod-gait."};
  app.add_option("pose", pose, "pose name")
      ->required()
      ->check(CLI::IsMember(hexapod::viewer::PreviewNames()));
  hexapod::bus::AddBusFlags(app, &bus_flags);
  hexapod::bus::AddAuthFlags(app, &bus_flags);
  app.add_option("--config", config, "robot description (TOML)")->capture_default_str();
  app.add_option("--ramp", ramp_s, "seconds to move from the start pose to the target")
      ->check(hexapod::bus::FiniteRange(0.0, 60.0))
      ->capture_default_str();
  app.add_option("--hold", hold_s,
                 "seconds to hold the target, then exit (0 = until SIGINT/SIGTERM)")
      ->check(hexapod::bus::FiniteRange(0.0, 3600.0))
      ->capture_default_str();
  app.add_option("--rate", rate_hz, "publish rate, Hz")
      ->check(hexapod::bus::FiniteRange(1.0, 1000.0))
      ->capture_default_str();
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;

  try {
    const hexapod::RobotKinematics kin(hexapod::LoadRobotDescription(config));
    const auto target = hexapod::viewer::MakePreview(kin, pose).q;
    const hexapod::bus::BusAuth auth = hexapod::bus::ResolveAuth(bus_flags);
    const hexapod::bus::RobotChannels ch(bus_flags.robot);
    std::unique_ptr<lcm::LCM> lcm(hexapod::bus::OpenLcm(bus_flags.lcm_url));
    hexapod::bus::InstallStopHandlers();

    // Start where the robot is, so the ramp is bumpless.
    std::array<double, 18> start = hexapod::viewer::MakePreview(kin, "home").q;
    bool heard = false;
    {
      hexapod::bus::Inbox<hexapod::joint_state_t> states(
          *lcm, ch(hexapod::channels::kJointState), [&](const hexapod::joint_state_t& m) {
            if (heard) return;
            for (int i = 0; i < 18; ++i) {
              if (!m.valid[i] || !std::isfinite(m.position[i])) return;
            }
            for (int i = 0; i < 18; ++i) start[i] = m.position[i];
            heard = true;
          });
      const int64_t listen_until = hexapod::bus::MonotonicMicros() + 1'000'000;
      while (!heard && hexapod::bus::MonotonicMicros() < listen_until) lcm->handleTimeout(50);
    }
    // Never faster than half the servos' no-load speed, whatever --ramp says.
    double largest_move = 0;
    for (int i = 0; i < 18; ++i)
      largest_move = std::max(largest_move, std::abs(target[i] - start[i]));
    ramp_s = std::max(ramp_s, largest_move / (0.5 * kin.robot().servo.no_load_speed_rad_s));
    std::cerr << "hexapod-pose-cmd: " << pose << " from " << (heard ? "the measured pose" : "home")
              << ", ramp " << ramp_s << " s\n";

    const int64_t period_us = static_cast<int64_t>(1e6 / rate_hz);
    const int64_t t0 = hexapod::bus::MonotonicMicros();
    hexapod::bus::Pacer pacer(period_us);
    std::optional<hexapod::bus::Signer> signer;
    if (auth.key) signer.emplace(*auth.key, hexapod::bus::WallTimeMicros());
    hexapod::joint_cmd_t cmd{};
    cmd.controller_id = hexapod::bus::RandomId();  // a controller to the servos' lock
    cmd.period_s = period_us * 1e-6;
    cmd.teleop_seq = -1;
    cmd.state_tick = -1;
    cmd.torque_enable = 1;
    for (int64_t tick = 0; !hexapod::bus::StopRequested(); ++tick) {
      const double t = (hexapod::bus::MonotonicMicros() - t0) * 1e-6;
      if (hold_s > 0 && t > ramp_s + hold_s) break;
      const auto q = hexapod::viewer::RampPose(kin, start, target, ramp_s > 0 ? t / ramp_s : 1.0);
      cmd.utime = hexapod::bus::WallTimeMicros();
      cmd.tick = tick;
      for (int i = 0; i < 18; ++i) cmd.position[i] = q[i];
      const std::string channel = ch(hexapod::channels::kJointCmd);
      if (signer) signer->Sign(&cmd, channel, hexapod::bus::WallTimeMicros());
      lcm->publish(channel, &cmd);
      pacer.WaitAndHandle(*lcm);
    }
  } catch (const hexapod::ConfigError& e) {
    std::cerr << "hexapod-pose-cmd: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hexapod-pose-cmd: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
