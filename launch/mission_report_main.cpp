// hexapod-mission-report LOG: the main job's summary of a recorded mission.
// hexapod-mission-report --live: a progress line while a mission runs, from the bus.

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <memory>

#include "bus/channels.h"
#include "bus/decode.h"
#include "bus/flags.h"
#include "bus/inbox.h"
#include "bus/lcm_shell.h"
#include "bus/robot_channels.h"
#include "launch/mission_progress.h"
#include "launch/mission_report.h"
#include "logger/log_reader.h"

namespace {

int ReportLog(const std::string& log_path, const std::string& json_path) {
  std::unique_ptr<hexapod::logger::LogReader> log;
  try {
    log = std::make_unique<hexapod::logger::LogReader>(log_path);
  } catch (const std::exception& e) {
    std::cerr << "hexapod-mission-report: " << e.what() << "\n";
    return 1;
  }
  hexapod::launch::MissionReporter reporter;
  int64_t malformed = 0;
  // Decodes one event as T and hands it to the reporter, or counts it.
  auto feed = [&](const hexapod::logger::Event& e, auto* msg, auto&& to_reporter) {
    if (hexapod::bus::DecodeMessage(e.data, e.size, msg) == hexapod::bus::DecodeStatus::kOk) {
      to_reporter(*msg);
    } else {
      ++malformed;
    }
  };
  while (const hexapod::logger::Event* e = log->Next()) {
    if (e->channel == hexapod::channels::kSimTruth) {
      hexapod::sim_truth_t m;
      feed(*e, &m, [&](const auto& x) { reporter.OnTruth(x); });
    } else if (e->channel == hexapod::channels::kGaitStatus) {
      hexapod::gait_status_t m;
      feed(*e, &m, [&](const auto& x) { reporter.OnStatus(x); });
    } else if (e->channel == hexapod::channels::kJointCmd) {
      hexapod::joint_cmd_t m;
      feed(*e, &m, [&](const auto& x) { reporter.OnJointCmd(x); });
    }
  }
  const auto report = reporter.Report();
  std::cout << hexapod::launch::FormatReport(report);
  if (malformed) std::cout << "  undecodable events in the log: " << malformed << "\n";
  if (!json_path.empty()) std::ofstream(json_path) << hexapod::launch::ReportJson(report) << "\n";
  return 0;
}

// Prints a progress line every `every_s` of sim time until SIGINT/SIGTERM, then the last one.
int FollowBus(const hexapod::bus::BusFlags& bus_flags, double every_s) {
  std::unique_ptr<lcm::LCM> lcm;
  try {
    lcm.reset(hexapod::bus::OpenLcm(bus_flags.lcm_url));
  } catch (const std::exception& e) {
    std::cerr << "hexapod-mission-report: " << e.what() << "\n";
    return 1;
  }
  const hexapod::bus::RobotChannels ch(bus_flags.robot);
  hexapod::launch::MissionProgress progress(every_s);
  hexapod::bus::Inbox<hexapod::sim_truth_t> truths(*lcm, ch(hexapod::channels::kSimTruth),
                                                   [&](const hexapod::sim_truth_t& t) {
                                                     if (auto line = progress.OnTruth(t))
                                                       std::cout << *line << std::endl;
                                                   });
  hexapod::bus::Inbox<hexapod::gait_status_t> statuses(
      *lcm, ch(hexapod::channels::kGaitStatus),
      [&](const hexapod::gait_status_t& s) { progress.OnStatus(s); });
  hexapod::bus::InstallStopHandlers();
  while (!hexapod::bus::StopRequested()) hexapod::bus::HandleFor(*lcm, 100);
  const std::string last = progress.Line();
  std::cout << (last.empty() ? "no simulator state seen" : "end: " + last) << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "hexapod-mission-report: distance, speed, tilt, feet in contact during body poses and "
      "rejected messages of a recorded simulator run; with --live, a progress line while one "
      "runs."};
  std::string log_path, json_path;
  bool live = false;
  double every_s = 5;
  hexapod::bus::BusFlags bus_flags;
  auto* log_opt = app.add_option("LOG", log_path, "LCM log of the run")->check(CLI::ExistingFile);
  app.add_option("--json", json_path, "Also write the figures to this file as JSON")
      ->needs(log_opt);
  auto* live_opt = app.add_flag("--live", live,
                                "Follow the bus instead: print a progress line every --every "
                                "seconds of sim time until SIGINT/SIGTERM");
  live_opt->excludes(log_opt);
  app.add_option("--every", every_s, "With --live: seconds of sim time between progress lines")
      ->check(hexapod::bus::FiniteRange(0.1, 3600.0))
      ->needs(live_opt)
      ->capture_default_str();
  hexapod::bus::AddBusFlags(app, &bus_flags);
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;
  if (live) return FollowBus(bus_flags, every_s);
  if (log_path.empty()) {
    std::cerr << "hexapod-mission-report: give a LOG, or --live to follow the bus\n";
    return 2;
  }
  return ReportLog(log_path, json_path);
}
