// hexapod-twin-compare: prints how far the simulated and hardware joint states diverge.

#include <CLI/CLI.hpp>
#include <array>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "bus/channels.h"
#include "bus/flags.h"
#include "bus/inbox.h"
#include "bus/lcm_shell.h"
#include "bus/robot_channels.h"
#include "hexapod/gait_status_t.hpp"
#include "launch/twin_compare.h"

int main(int argc, char** argv) {
  CLI::App app{
      "hexapod-twin-compare: pairs HEXAPOD_JOINT_STATE from the simulator and the servo "
      "driver by the command tick they executed and reports their divergence (radians); also "
      "interpolates the simulator at the hardware's sample instants (period x cmd_tick + "
      "sample offset) for rms and max per joint and per gait phase, the lag and the offset."};
  std::string json_path;
  hexapod::bus::BusFlags bus_flags;
  double duration_s = 0, report_period_s = 5;
  hexapod::bus::AddBusFlags(app, &bus_flags);
  app.add_option("--duration", duration_s, "Stop after this many seconds (0 = until Ctrl-C)")
      ->check(hexapod::bus::FiniteRange(0.0, 1e9));
  app.add_option("--report-every", report_period_s, "Seconds between printed reports")
      ->check(hexapod::bus::FiniteRange(0.01, 3600.0))
      ->capture_default_str();
  hexapod::launch::TwinConfig config;
  app.add_option("--command-period", config.command_period_s,
                 "The controller's period in seconds: the time of one command tick")
      ->check(hexapod::bus::FiniteRange(1e-4, 10.0))
      ->capture_default_str();
  app.add_option("--json", json_path, "Write the final figures to this file as JSON");
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;

  std::unique_ptr<lcm::LCM> lcm;
  try {
    lcm.reset(hexapod::bus::OpenLcm(bus_flags.lcm_url));
  } catch (const std::exception& e) {
    std::cerr << "hexapod-twin-compare: " << e.what() << "\n";
    return 1;
  }
  hexapod::launch::TwinComparer comparer(config);
  const auto ch = hexapod::bus::RobotChannels(bus_flags.robot);
  hexapod::bus::Inbox<hexapod::joint_state_t> states(
      *lcm, ch(hexapod::channels::kJointState),
      [&](const hexapod::joint_state_t& s) { comparer.Add(s); });
  // The gait phase of each command tick, for the stance and swing figures.
  hexapod::bus::Inbox<hexapod::gait_status_t> gait(
      *lcm, ch(hexapod::channels::kGaitStatus), [&](const hexapod::gait_status_t& g) {
        std::array<bool, hexapod::kNumLegs> lifted{};
        for (int leg = 0; leg < hexapod::kNumLegs; ++leg) lifted[leg] = g.lifted[leg];
        comparer.AddPhase(g.tick, lifted);
      });
  hexapod::bus::InstallStopHandlers();

  auto print = [&](const hexapod::launch::TwinStats& s) {
    std::cout << "twin: " << s.pairs << " pairs, rms " << s.rms_rad << " rad, max " << s.max_abs_rad
              << " rad, rejected " << states.undecodable() << std::endl;
    const auto& m = s.measured;
    std::cout << "twin measured: " << m.samples << " samples, rms " << m.rms_rad << " rad, max "
              << m.max_abs_rad << " rad, lag " << m.lag_s * 1e3
              << " ms, rms without lag and offset " << m.rms_after_lag_offset_rad << " rad"
              << std::endl;
  };
  const int64_t start = hexapod::bus::MonotonicMicros();
  int64_t next_report = start + static_cast<int64_t>(report_period_s * 1e6);
  while (!hexapod::bus::StopRequested()) {
    hexapod::bus::HandleFor(*lcm, 100);
    const int64_t now = hexapod::bus::MonotonicMicros();
    if (now >= next_report) {
      print(comparer.Stats());
      next_report = now + static_cast<int64_t>(report_period_s * 1e6);
    }
    if (duration_s > 0 && now - start > duration_s * 1e6) break;
  }
  const auto s = comparer.Stats();
  print(s);
  if (!json_path.empty()) {
    nlohmann::json j = {{"pairs", s.pairs},
                        {"rms_rad", s.rms_rad},
                        {"max_abs_rad", s.max_abs_rad},
                        {"max_abs_per_joint_rad", s.max_abs_per_joint_rad},
                        {"rms_per_joint_rad", s.rms_per_joint_rad},
                        {"rejected", states.undecodable()}};
    const auto& m = s.measured;
    j["measured"] = {{"samples", m.samples},
                     {"rms_rad", m.rms_rad},
                     {"max_abs_rad", m.max_abs_rad},
                     {"rms_per_joint_rad", m.rms_per_joint_rad},
                     {"max_abs_per_joint_rad", m.max_abs_per_joint_rad},
                     {"stance_samples", m.stance_samples},
                     {"swing_samples", m.swing_samples},
                     {"stance_rms_per_joint_rad", m.stance_rms_per_joint_rad},
                     {"stance_max_abs_per_joint_rad", m.stance_max_abs_per_joint_rad},
                     {"swing_rms_per_joint_rad", m.swing_rms_per_joint_rad},
                     {"swing_max_abs_per_joint_rad", m.swing_max_abs_per_joint_rad},
                     {"lag_s", m.lag_s},
                     {"offset_per_joint_rad", m.offset_per_joint_rad},
                     {"rms_after_lag_offset_rad", m.rms_after_lag_offset_rad},
                     {"rms_after_lag_offset_per_joint_rad", m.rms_after_lag_offset_per_joint_rad},
                     {"dropped", comparer.dropped()}};
    std::ofstream(json_path) << j.dump(2) << "\n";
  }
  return 0;
}
