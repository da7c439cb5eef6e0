// hexapod-twin-compare: prints how far the simulated and hardware joint states diverge.

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "bus/channels.h"
#include "bus/flags.h"
#include "bus/inbox.h"
#include "bus/lcm_shell.h"
#include "bus/robot_channels.h"
#include "launch/twin_compare.h"

int main(int argc, char** argv) {
  CLI::App app{
      "hexapod-twin-compare: pairs HEXAPOD_JOINT_STATE from the simulator and the servo "
      "driver by the command tick they executed and reports their divergence (radians)."};
  std::string json_path;
  hexapod::bus::BusFlags bus_flags;
  double duration_s = 0, report_period_s = 5;
  hexapod::bus::AddBusFlags(app, &bus_flags);
  app.add_option("--duration", duration_s, "Stop after this many seconds (0 = until Ctrl-C)")
      ->check(hexapod::bus::FiniteRange(0.0, 1e9));
  app.add_option("--report-every", report_period_s, "Seconds between printed reports")
      ->check(hexapod::bus::FiniteRange(0.01, 3600.0))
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
  hexapod::launch::TwinComparer comparer;
  hexapod::bus::Inbox<hexapod::joint_state_t> states(
      *lcm, hexapod::bus::RobotChannels(bus_flags.robot)(hexapod::channels::kJointState),
      [&](const hexapod::joint_state_t& s) { comparer.Add(s); });
  hexapod::bus::InstallStopHandlers();

  auto print = [&](const hexapod::launch::TwinStats& s) {
    std::cout << "twin: " << s.pairs << " pairs, rms " << s.rms_rad << " rad, max " << s.max_abs_rad
              << " rad, rejected " << states.undecodable() << std::endl;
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
    std::ofstream(json_path) << j.dump(2) << "\n";
  }
  return 0;
}
