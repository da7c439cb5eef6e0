#include "servo_driver/identify_command.h"

#include <chrono>
#include <cstdio>
#include <fstream>

#include "servo_driver/identify_report.h"
#include "servo_driver/serial_bus.h"

namespace hexapod::servo {

int RunIdentifyCommand(const Options& o, const RobotDescription& robot, const Calibration& cal) {
  auto say = [](const std::string& text) {
    std::fprintf(stderr, "hexapod-servo: identify: %s\n", text.c_str());
    std::fflush(stderr);
  };
  std::string error;
  const auto joints = identify::ParseJoints(o.identify, cal, &error);
  if (!joints) {
    say(error);
    return 2;
  }
  if (const std::string bad = identify::CheckSettings(o.plan); !bad.empty()) {
    say(bad);
    return 2;
  }
  const identify::Plan plan = identify::MakePlan(o.plan);
  SerialBus serial(o.port, o.baud);
  if (!serial.Open(&error)) {
    say("cannot open " + o.port + ": " + error);
    return 1;
  }
  BusTiming timing;
  timing.baud = o.baud;
  timing.margin_us = o.reply_margin_us;
  BusClient client(serial, timing);

  std::vector<identify::JointResult> results;
  for (int j : *joints) {
    identify::JointResult r;
    r.name = JointName(j);
    say(r.name + ": running the experiment (" + std::to_string(plan.duration_s) + " s)");
    if (!identify::RunJoint(client, serial, cal.joints[j], plan, &r.run, &error)) {
      say(error);
      return 1;
    }
    const auto t0 = std::chrono::steady_clock::now();
    r.fit = identify::Fit(r.run.record, identify::StartParams(robot, j, r.run.table));
    r.fit_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!r.fit.ok) {
      say(r.name + ": too few position reads to fit (" +
          std::to_string(r.run.record.positions.size()) + ")");
      return 1;
    }
    say(identify::SummaryLine(r));
    results.push_back(r);
  }
  const std::string toml = identify::ReportToml(results);
  if (o.identify_out.empty()) {
    std::fputs(toml.c_str(), stdout);
  } else {
    std::ofstream out(o.identify_out);
    out << toml;
    if (!out.flush()) {
      say("cannot write " + o.identify_out);
      return 1;
    }
    say("wrote " + o.identify_out);
  }
  return 0;
}

}  // namespace hexapod::servo
