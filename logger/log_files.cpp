#include "logger/log_files.h"

#include <lcm/lcm-cpp.hpp>
#include <ostream>
#include <stdexcept>

#include "bus/channels.h"

namespace hexapod::logger {

LoadedLog LoadLog(const std::string& path, const std::string& robot) {
  LoadedLog log;
  LogReader reader(path);
  while (const Event* ev = reader.Next()) {
    log.events.push_back({ev->log_utime, ev->channel, {ev->data, ev->data + ev->size}});
  }
  for (const ReadIssue& issue : reader.issues()) log.issues.push_back(issue.what);
  log.input = IndexLog(log.events, bus::RobotChannels(robot));
  return log;
}

void WriteLog(const std::string& path, const std::vector<LoggedEvent>& events) {
  lcm::LogFile out(path, "w");
  if (!out.good()) throw std::runtime_error("cannot write '" + path + "'");
  for (const LoggedEvent& e : events) {
    lcm::LogEvent ev{};
    ev.timestamp = e.log_utime;
    ev.channel = e.channel;
    ev.datalen = static_cast<int32_t>(e.data.size());
    ev.data = const_cast<uint8_t*>(e.data.data());  // LCM's API is not const; it only reads
    if (out.writeEvent(&ev) != 0) throw std::runtime_error("error writing '" + path + "'");
  }
}

ReplayResult ReplayLog(const LoadedLog& log, const RobotDescription& robot,
                       const gait::ControllerConfig& config, ReplayOptions options,
                       const std::string& write_path) {
  options.keep_recomputed = !write_path.empty();
  ReplayResult result = Replay(log.events, log.input, robot, config, options);
  result.read_issues = log.issues;
  if (!write_path.empty()) WriteLog(write_path, RewrittenLog(log.events, result));
  return result;
}

LogSummary Summarize(const std::string& path) {
  LogReader reader(path);
  LogSummarizer summarizer;
  while (const Event* ev = reader.Next()) summarizer.Add(*ev);
  LogSummary out = summarizer.Finish();
  out.path = path;
  out.file_bytes = reader.file_size();
  out.issues = reader.issues();
  return out;
}

ExportStats ExportChannel(const std::string& path, const std::string& channel, ExportFormat format,
                          std::ostream& out, std::ostream& diagnostics) {
  ChannelExporter exporter(channel, format);
  {
    LogReader reader(path);  // JSON lines: the only pass; CSV: the columns
    while (const Event* ev = reader.Next()) out << exporter.Scan(*ev);
    diagnostics << FormatIssues(reader);
  }
  std::string header;
  try {
    header = exporter.Header();
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (format == ExportFormat::kCsv) {
    out << header;
    LogReader reader(path);
    while (const Event* ev = reader.Next()) {
      if (auto row = exporter.Row(*ev)) out << *row;
    }
  }
  for (const std::string& line : exporter.Skipped()) diagnostics << path << ": " << line << "\n";
  return exporter.stats();
}

int64_t ExportAllChannels(const std::string& path, std::ostream& out, std::ostream& diagnostics) {
  LogReader reader(path);
  int64_t exported = 0, skipped = 0;
  while (const Event* ev = reader.Next()) {
    if (ev->channel == channels::kLoggerMark) continue;
    if (const auto line = JsonLine(*ev)) {
      out << *line;
      ++exported;
    } else {
      ++skipped;
    }
  }
  diagnostics << FormatIssues(reader);
  if (skipped > 0)
    diagnostics << path << ": " << skipped << " events of no known type or damaged, skipped\n";
  return exported;
}

PlotData ExtractPlotData(const std::string& path, TimeBase time_base, double foot_radius_m) {
  LogReader reader(path);
  PlotDataBuilder builder(time_base, foot_radius_m);
  while (const Event* ev = reader.Next()) builder.Add(*ev);
  return builder.Finish();
}

}  // namespace hexapod::logger
