// hexapod-teleop-play: plays a command script (teleop/command_script.h) on HEXAPOD_TELEOP
// following the simulator's clock, and reports the simulated body pose. A documentation tool
// for make_pictures.sh. With --monitor it publishes nothing and only reports, following the
// same script's clock, beside `hexapod-teleop --script FILE --sim-clock` (which make_pictures.sh
// uses to publish when it is built).
//
// One teleop_cmd_t per new HEXAPOD_JOINT_STATE tick from the simulator: script time is the
// sim time since the first state heard, utime is the state's sim time, seq counts from 1. So
// with `hexapod-sim --lockstep` and `hexapod-gait --lockstep` every script line acts on the
// same controller ticks, run after run, however loaded the machine is.
//
// Report lines on stdout (flushed), every --report seconds of script time and whenever a
// script line comes into force:
//   t=<s> line=<n> mode=<m> offset=<x,y,z,roll,pitch,yaw> truth z=<m> roll=<rad> pitch=<rad>
//   yaw=<rad> contacts=<n>
// offset is the controller's body offset (HEXAPOD_GAIT_STATUS), truth is the simulator's
// (HEXAPOD_SIM_TRUTH; roll, pitch, yaw are Z-Y-X Euler angles of the body in the world).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "bus/flags.h"
#include "bus/channels.h"
#include "bus/lcm_shell.h"
#include "hexapod/gait_status_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/sim_truth_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"
#include "teleop/command_script.h"

namespace {

struct Player {
  lcm::LCM* lcm = nullptr;
  hexapod::teleop::CommandScript script;
  std::string sender;
  double report_s = 0.5;
  bool monitor = false;

  int64_t first_utime = -1;
  int64_t last_tick = -1;
  int64_t seq = 0;
  int last_line = -1;
  double next_report = 0;
  bool done = false;
  bool have_truth = false, have_status = false;
  hexapod::sim_truth_t truth{};
  hexapod::gait_status_t status{};

  void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    hexapod::joint_state_t m;
    if (hexapod::bus::SafeDecode(rbuf, &m) != hexapod::bus::DecodeStatus::kOk) return;
    if (m.source != hexapod::joint_state_t::SOURCE_SIM || m.tick == last_tick) return;
    last_tick = m.tick;
    if (first_utime < 0) first_utime = m.utime;
    const double t = 1e-6 * static_cast<double>(m.utime - first_utime);
    if (script.has_end && t > script.end_s) {
      done = true;
      return;
    }
    if (!monitor) {
      hexapod::teleop_cmd_t cmd = hexapod::teleop::CommandAt(script, t);
      cmd.utime = m.utime;
      cmd.seq = ++seq;
      cmd.sender = sender;
      lcm->publish(hexapod::channels::kTeleop, &cmd);
    }

    int line = 0;
    for (const auto& s : script.steps)
      if (s.t_s <= t) line = s.line;
    if (line != last_line || t + 1e-9 >= next_report) {
      Report(t, line);
      last_line = line;
      next_report = (std::floor(t / report_s + 1e-9) + 1) * report_s;
    }
  }
  void OnTruth(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    if (hexapod::bus::SafeDecode(rbuf, &truth) == hexapod::bus::DecodeStatus::kOk) have_truth = true;
  }
  void OnStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    if (hexapod::bus::SafeDecode(rbuf, &status) == hexapod::bus::DecodeStatus::kOk) have_status = true;
  }

  void Report(double t, int line) const {
    std::printf("t=%.2f line=%d", t, line);
    if (have_status) {
      const double* o = status.body_offset;
      std::printf(" mode=%d offset=%.4f,%.4f,%.4f,%.4f,%.4f,%.4f", status.mode, o[0], o[1], o[2],
                  o[3], o[4], o[5]);
    }
    if (have_truth) {
      const double w = truth.orientation[0], x = truth.orientation[1], y = truth.orientation[2],
                   z = truth.orientation[3];
      const double roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
      const double pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
      const double yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
      int contacts = 0;
      for (bool c : truth.foot_contact) contacts += c ? 1 : 0;
      std::printf(" truth z=%.4f roll=%.4f pitch=%.4f yaw=%.4f contacts=%d", truth.position[2],
                  roll, pitch, yaw, contacts);
    }
    std::printf("\n");
    std::fflush(stdout);
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string lcm_url, script_path, sender = "teleop-play";
  double report_s = 0.5;
  bool monitor = false;
  CLI::App app{
      "hexapod-teleop-play: plays a command script (format: teleop/command_script.h) on\n"
      "HEXAPOD_TELEOP, one message per simulator tick (HEXAPOD_JOINT_STATE), script time = sim\n"
      "time since the first state heard; prints the controller's body offset and the\n"
      "simulator's body pose. Exits at the script's `end`, or on SIGINT/SIGTERM."};
  app.add_option("script", script_path, "command script file")->required();
  hexapod::bus::AddLcmUrlFlag(app, &lcm_url);
  app.add_option("--sender", sender, "teleop sender id")->capture_default_str();
  app.add_option("--report", report_s, "seconds of script time between report lines")
      ->check(hexapod::bus::FiniteRange(0.02, 3600.0))
      ->capture_default_str();
  app.add_flag("--monitor", monitor,
               "publish nothing: only follow the script's clock and report (beside another "
               "teleop, e.g. hexapod-teleop --script FILE --sim-clock)");
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;

  Player p;
  try {
    p.script = hexapod::teleop::LoadCommandScript(script_path);
  } catch (const hexapod::teleop::ScriptError& e) {
    std::cerr << "hexapod-teleop-play: " << e.what() << "\n";
    return 2;
  }
  std::unique_ptr<lcm::LCM> lcm;
  try {
    lcm.reset(hexapod::bus::OpenLcm(lcm_url));
  } catch (const std::exception& e) {
    std::cerr << "hexapod-teleop-play: " << e.what() << "\n";
    return 1;
  }
  p.lcm = lcm.get();
  p.sender = sender;
  p.report_s = report_s;
  p.monitor = monitor;
  hexapod::bus::InstallStopHandlers();
  lcm->subscribe(hexapod::channels::kJointState, &Player::OnState, &p);
  lcm->subscribe(hexapod::channels::kSimTruth, &Player::OnTruth, &p);
  lcm->subscribe(hexapod::channels::kGaitStatus, &Player::OnStatus, &p);
  while (!p.done && !hexapod::bus::StopRequested()) hexapod::bus::HandleFor(*lcm, 100);
  return 0;
}
