// hexapod-twin-compare: prints how far the simulated and hardware joint states diverge, live
// (and publishes the figure on HEXAPOD_TWIN_DIVERGENCE) or from a log (--log).

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "bus/channels.h"
#include "bus/decode.h"
#include "bus/flags.h"
#include "bus/inbox.h"
#include "bus/lcm_shell.h"
#include "bus/publisher.h"
#include "bus/robot_channels.h"
#include "launch/twin_compare.h"
#include "launch/twin_compare_lcm.h"
#include "logger/log_reader.h"

namespace {

using hexapod::launch::TwinComparer;
using hexapod::launch::TwinStats;

void Print(const TwinStats& s, int64_t rejected) {
  std::cout << "twin: " << s.pairs << " pairs, rms " << s.rms_rad << " rad, max " << s.max_abs_rad
            << " rad, rejected " << rejected << std::endl;
  const auto& m = s.measured;
  std::cout << "twin measured: " << m.samples << " samples, rms " << m.rms_rad << " rad, max "
            << m.max_abs_rad << " rad, lag " << m.lag_s * 1e3 << " ms, rms without lag and offset "
            << m.rms_after_lag_offset_rad << " rad, " << m.out_of_step
            << " samples out of step (the two sides ran different commands or timings before them)"
            << std::endl;
}

void WriteJson(const std::string& path, const TwinStats& s, int64_t rejected, int64_t dropped) {
  nlohmann::json j = {{"pairs", s.pairs},
                      {"rms_rad", s.rms_rad},
                      {"max_abs_rad", s.max_abs_rad},
                      {"max_abs_per_joint_rad", s.max_abs_per_joint_rad},
                      {"rms_per_joint_rad", s.rms_per_joint_rad},
                      {"rejected", rejected}};
  const auto& m = s.measured;
  j["measured"] = {{"samples", m.samples},
                   {"out_of_step", m.out_of_step},
                   {"rms_rad", m.rms_rad},
                   {"max_abs_rad", m.max_abs_rad},
                   {"worst_joint", m.worst_joint},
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
                   {"dropped", dropped}};
  std::ofstream(path) << j.dump(2) << "\n";
}

// Feeds every joint state and gait status of the log at `path` on the robot's channels;
// returns the joint states that did not decode. Throws when the file cannot be read.
int64_t FeedLog(const std::string& path, const hexapod::bus::RobotChannels& ch,
                TwinComparer* comparer) {
  hexapod::logger::LogReader reader(path);
  const std::string states = ch(hexapod::channels::kJointState);
  const std::string status = ch(hexapod::channels::kGaitStatus);
  int64_t rejected = 0;
  while (const hexapod::logger::Event* e = reader.Next()) {
    if (e->channel == states) {
      hexapod::joint_state_t m;
      if (hexapod::bus::DecodeMessage(e->data, e->size, &m) == hexapod::bus::DecodeStatus::kOk) {
        comparer->Add(m);
      } else {
        ++rejected;
      }
    } else if (e->channel == status) {
      hexapod::gait_status_t m;
      if (hexapod::bus::DecodeMessage(e->data, e->size, &m) == hexapod::bus::DecodeStatus::kOk) {
        hexapod::launch::AddPhase(m, comparer);
      }
    }
  }
  if (!reader.issues().empty()) std::cerr << hexapod::logger::FormatIssues(reader);
  return rejected;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "hexapod-twin-compare: pairs HEXAPOD_JOINT_STATE from the simulator and the servo "
      "driver by the command tick they executed and reports their divergence (radians); also "
      "interpolates the simulator at the hardware's sample instants (period x cmd_tick + "
      "sample offset) for rms and max per joint and per gait phase, the lag and the offset. "
      "Live, it publishes the figure of the last --window seconds on "
      "HEXAPOD_TWIN_DIVERGENCE once a second; with --log it reads a recorded twin run."};
  std::string json_path, log_path;
  hexapod::bus::BusFlags bus_flags;
  double duration_s = 0, report_period_s = 5, window_s = 5;
  hexapod::bus::AddBusFlags(app, &bus_flags);
  app.add_option("--duration", duration_s, "Stop after this many seconds (0 = until Ctrl-C)")
      ->check(hexapod::bus::FiniteRange(0.0, 1e9));
  app.add_option("--report-every", report_period_s, "Seconds between printed reports")
      ->check(hexapod::bus::FiniteRange(0.01, 3600.0))
      ->capture_default_str();
  app.add_option("--window", window_s, "Seconds of command time the published live figure covers")
      ->check(hexapod::bus::FiniteRange(0.1, 3600.0))
      ->capture_default_str();
  hexapod::launch::TwinConfig config;
  app.add_option("--command-period", config.command_period_s,
                 "The controller's period in seconds: the time of one command tick")
      ->check(hexapod::bus::FiniteRange(1e-4, 10.0))
      ->capture_default_str();
  app.add_option("--json", json_path, "Write the final figures to this file as JSON");
  app.add_option("--log", log_path,
                 "Compare the joint states of this LCM log instead of listening, then exit");
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;

  TwinComparer comparer(config);
  const auto ch = hexapod::bus::RobotChannels(bus_flags.robot);
  if (!log_path.empty()) {
    int64_t rejected = 0;
    try {
      rejected = FeedLog(log_path, ch, &comparer);
    } catch (const std::exception& e) {
      std::cerr << "hexapod-twin-compare: " << e.what() << "\n";
      return 2;
    }
    const TwinStats s = comparer.Stats();
    Print(s, rejected);
    if (!json_path.empty()) WriteJson(json_path, s, rejected, comparer.dropped());
    return 0;
  }

  std::unique_ptr<lcm::LCM> lcm;
  try {
    lcm.reset(hexapod::bus::OpenLcm(bus_flags.lcm_url));
  } catch (const std::exception& e) {
    std::cerr << "hexapod-twin-compare: " << e.what() << "\n";
    return 1;
  }
  hexapod::bus::Inbox<hexapod::joint_state_t> states(
      *lcm, ch(hexapod::channels::kJointState),
      [&](const hexapod::joint_state_t& s) { comparer.Add(s); });
  // The gait phase of each command tick, for the stance and swing figures.
  hexapod::bus::Inbox<hexapod::gait_status_t> gait(
      *lcm, ch(hexapod::channels::kGaitStatus),
      [&](const hexapod::gait_status_t& g) { hexapod::launch::AddPhase(g, &comparer); });
  hexapod::bus::NumberedPublisher<hexapod::twin_divergence_t> divergence(
      *lcm, ch(hexapod::channels::kTwinDivergence));
  hexapod::bus::InstallStopHandlers();

  constexpr int64_t kPublishPeriodUs = 1000000;
  const int64_t start = hexapod::bus::MonotonicMicros();
  int64_t next_report = start + static_cast<int64_t>(report_period_s * 1e6);
  int64_t next_publish = start + kPublishPeriodUs;
  while (!hexapod::bus::StopRequested()) {
    hexapod::bus::HandleFor(*lcm, 100);
    const int64_t now = hexapod::bus::MonotonicMicros();
    if (now >= next_publish) {
      if (comparer.newest_hardware_us() >= 0)
        divergence.Publish(hexapod::launch::ToDivergence(comparer, window_s, states.undecodable()));
      next_publish = now + kPublishPeriodUs;
    }
    if (now >= next_report) {
      Print(comparer.Stats(), states.undecodable());
      next_report = now + static_cast<int64_t>(report_period_s * 1e6);
    }
    if (duration_s > 0 && now - start > duration_s * 1e6) break;
  }
  const TwinStats s = comparer.Stats();
  Print(s, states.undecodable());
  if (!json_path.empty()) WriteJson(json_path, s, states.undecodable(), comparer.dropped());
  return 0;
}
