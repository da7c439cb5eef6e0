// hexapod-mission-report LOG: the main job's summary of a recorded mission.

#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include "bus/flags.h"
#include "bus/channels.h"
#include "bus/lcm_shell.h"
#include "launch/mission_report.h"

int main(int argc, char** argv) {
  CLI::App app{"hexapod-mission-report: distance, speed, tilt, feet in contact during body poses and "
               "rejected messages of a recorded simulator run."};
  std::string log_path, json_path;
  app.add_option("LOG", log_path, "LCM log of the run")->required()->check(CLI::ExistingFile);
  app.add_option("--json", json_path, "Also write the figures to this file as JSON");
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;

  lcm::LogFile log(log_path, "r");
  if (!log.good()) {
    std::cerr << "hexapod-mission-report: cannot read " << log_path << "\n";
    return 1;
  }
  hexapod::launch::MissionReporter reporter;
  int64_t malformed = 0;
  while (const lcm::LogEvent* e = log.readNextEvent()) {
    lcm::ReceiveBuffer rb{e->data, static_cast<uint32_t>(e->datalen), e->timestamp};
    using hexapod::bus::DecodeStatus;
    using hexapod::bus::SafeDecode;
    if (e->channel == hexapod::channels::kSimTruth) {
      hexapod::sim_truth_t m;
      if (SafeDecode(&rb, &m) == DecodeStatus::kOk) reporter.OnTruth(m); else ++malformed;
    } else if (e->channel == hexapod::channels::kGaitStatus) {
      hexapod::gait_status_t m;
      if (SafeDecode(&rb, &m) == DecodeStatus::kOk) reporter.OnStatus(m); else ++malformed;
    } else if (e->channel == hexapod::channels::kJointCmd) {
      hexapod::joint_cmd_t m;
      if (SafeDecode(&rb, &m) == DecodeStatus::kOk) reporter.OnJointCmd(m); else ++malformed;
    }
  }
  const auto report = reporter.Report();
  std::cout << hexapod::launch::FormatReport(report);
  if (malformed) std::cout << "  undecodable events in the log: " << malformed << "\n";
  if (!json_path.empty()) std::ofstream(json_path) << hexapod::launch::ReportJson(report) << "\n";
  return 0;
}
