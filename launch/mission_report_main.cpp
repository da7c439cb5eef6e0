// hexapod-mission-report LOG: the main job's summary of a recorded mission.

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <memory>

#include "bus/channels.h"
#include "bus/decode.h"
#include "bus/flags.h"
#include "launch/mission_report.h"
#include "logger/log_reader.h"

int main(int argc, char** argv) {
  CLI::App app{
      "hexapod-mission-report: distance, speed, tilt, feet in contact during body poses and "
      "rejected messages of a recorded simulator run."};
  std::string log_path, json_path;
  app.add_option("LOG", log_path, "LCM log of the run")->required()->check(CLI::ExistingFile);
  app.add_option("--json", json_path, "Also write the figures to this file as JSON");
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;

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
