// `hexapod-log record` (record_command.h).
#include "logger/record_command.h"

#include <iostream>

#include "bus/flags.h"
#include "bus/robot_channels.h"

namespace hexapod::logger {

RecordCommand::RecordCommand(CLI::App& parent) {
  app_ = parent.add_subcommand(
      "record",
      "Record the hexapod channels to an LCM log until SIGINT/SIGTERM (or --duration), then stop "
      "without losing anything published before the stop request: a marker is published and "
      "the log is closed only once the marker is in it. Writes lcm-logger's format itself by "
      "default, or runs lcm-logger (--writer lcm-logger).");
  app_->add_option("--dir", rec_.dir, "Directory for the log files (created if missing)")
      ->capture_default_str();
  app_->add_option("--prefix", rec_.prefix, "File name prefix: PREFIX-YYYYmmdd-HHMMSS.lcmlog")
      ->capture_default_str();
  app_->add_option("--file", rec_.file, "Explicit file name in --dir instead of the dated one");
  app_->add_option("--channels", rec_.channels,
                   "Regular expression of the channels to log (default: HEXAPOD_.*)");
  hexapod::bus::AddLcmUrlFlag(*app_, &rec_.lcm_url);
  hexapod::bus::AddRobotFlag(*app_, &robot_);
  app_->add_option("--split-mb", rec_.split_mb,
                   "Start a new file (NAME.00, NAME.01, ...) when the current one exceeds this "
                   "many MB (0: one file)")
      ->check(hexapod::bus::FiniteRange(0.0, 1e9));
  app_->add_option("--rotate", rec_.rotate,
                   "Keep at most N files PREFIX.lcmlog.0 (newest) .. .N-1, rotating at start "
                   "and, with --split-mb, when one is full (0: no rotation)")
      ->check(hexapod::bus::FiniteRange(0.0, 1e9));
  app_->add_option("--duration", rec_.duration_s,
                   "Stop by itself after this many seconds (0: never)")
      ->check(hexapod::bus::FiniteRange(0.0, 1e9));
  app_->add_option("--stop-timeout", rec_.stop_timeout_s,
                   "Seconds to wait for the log to catch up when stopping before giving up "
                   "(exit code 1)")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(0.01, 3600.0));
  app_->add_option("--flush-interval", rec_.flush_interval_ms,
                   "lcm-logger's flush interval, milliseconds")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(1.0, 60000.0));
  app_->add_option("--lcm-logger", rec_.logger_binary,
                   "The lcm-logger executable (with --writer lcm-logger)")
      ->capture_default_str();
  app_->add_option("--writer", rec_.writer,
                   "native (default: our own writer of lcm-logger's file format, with a "
                   "100000-message receive queue instead of LCM's 30) or lcm-logger (run "
                   "Debian's lcm-logger 1.3.1, which drops bursts; see logger/README.md)")
      ->capture_default_str()
      ->check(CLI::IsMember({"lcm-logger", "native"}));
  app_->add_flag("-q,--quiet", rec_.quiet, "Only report errors");
}

int RecordCommand::Run() {
  if (!robot_.empty()) {
    if (!rec_.channels.empty()) {
      std::cerr << "hexapod-log record: give --robot or --channels, not both\n";
      return 2;
    }
    rec_.channels = hexapod::bus::RobotChannels(robot_).AllPattern();
  }
  return RunRecorder(rec_);
}

}  // namespace hexapod::logger
