// hexapod-log: capture (lcm-logger, stopped losslessly), summary, export, plots and
// deterministic replay of LCM logs. Only parses flags and calls the library.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "bus/auth.h"
#include "bus/channels.h"
#include "bus/flags.h"
#include "bus/robot_channels.h"
#include "gait_controller/controller_flags.h"
#include "logger/export.h"
#include "logger/gnuplot.h"
#include "logger/log_files.h"
#include "logger/plot.h"
#include "logger/recorder.h"
#include "logger/replay.h"
#include "logger/summary.h"
#include "robot_model/description.h"

namespace {

using namespace hexapod::logger;
using hexapod::DefaultConfigPath;
using hexapod::LoadRobotDescription;
using hexapod::RobotDescription;
namespace gait = hexapod::gait;

int Main(int argc, char** argv) {
  CLI::App app{
      "hexapod-log: records the hexapod's LCM traffic losslessly (lcm-logger's file format) and "
      "works on the logs: summary, export to JSON lines / CSV, gnuplot plots, and replay of the "
      "gait controller against a log. See logger/README.md."};
  app.require_subcommand(1);
  std::string config;
  app.add_option("--config", config,
                 "Robot description (TOML) for the subcommands that need one (replay); "
                 "default: $HEXAPOD_CONFIG or the shipped config/tigerbug.toml")
      ->check(CLI::ExistingFile);
  app.fallthrough();  // `replay LOG --config FILE` as well as `--config FILE replay LOG`

  // record
  RecordOptions rec;
  CLI::App* record = app.add_subcommand(
      "record",
      "Record the hexapod channels to an LCM log until SIGINT/SIGTERM (or --duration), then stop "
      "without losing anything published before the stop request: a marker is published and "
      "the log is closed only once the marker is in it. Writes lcm-logger's format itself by "
      "default, or runs lcm-logger (--writer lcm-logger).");
  record->add_option("--dir", rec.dir, "Directory for the log files (created if missing)")
      ->capture_default_str();
  record->add_option("--prefix", rec.prefix, "File name prefix: PREFIX-YYYYmmdd-HHMMSS.lcmlog")
      ->capture_default_str();
  record->add_option("--file", rec.file, "Explicit file name in --dir instead of the dated one");
  record->add_option("--channels", rec.channels,
                     "Regular expression of the channels to log (default: HEXAPOD_.*)");
  hexapod::bus::AddLcmUrlFlag(*record, &rec.lcm_url);
  std::string record_robot;
  hexapod::bus::AddRobotFlag(*record, &record_robot);
  record
      ->add_option("--split-mb", rec.split_mb,
                   "Start a new file (NAME.00, NAME.01, ...) when the current one exceeds this "
                   "many MB (0: one file)")
      ->check(hexapod::bus::FiniteRange(0.0, 1e9));
  record
      ->add_option("--rotate", rec.rotate,
                   "Keep at most N files PREFIX.lcmlog.0 (newest) .. .N-1, rotating at start "
                   "and, with --split-mb, when one is full (0: no rotation)")
      ->check(hexapod::bus::FiniteRange(0.0, 1e9));
  record
      ->add_option("--duration", rec.duration_s,
                   "Stop by itself after this many seconds (0: never)")
      ->check(hexapod::bus::FiniteRange(0.0, 1e9));
  record
      ->add_option("--stop-timeout", rec.stop_timeout_s,
                   "Seconds to wait for the log to catch up when stopping before giving up "
                   "(exit code 1)")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(0.01, 3600.0));
  record
      ->add_option("--flush-interval", rec.flush_interval_ms,
                   "lcm-logger's flush interval, milliseconds")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(1.0, 60000.0));
  record
      ->add_option("--lcm-logger", rec.logger_binary,
                   "The lcm-logger executable (with --writer lcm-logger)")
      ->capture_default_str();
  record
      ->add_option("--writer", rec.writer,
                   "native (default: our own writer of lcm-logger's file format, with a "
                   "100000-message receive queue instead of LCM's 30) or lcm-logger (run "
                   "Debian's lcm-logger 1.3.1, which drops bursts; see logger/README.md)")
      ->capture_default_str()
      ->check(CLI::IsMember({"lcm-logger", "native"}));
  record->add_flag("-q,--quiet", rec.quiet, "Only report errors");

  // summary
  std::string summary_log;
  CLI::App* summary = app.add_subcommand(
      "summary",
      "Channels, types, counts, rates, gaps and dropped sequence numbers (seq or tick) per "
      "channel; damaged regions of the file.");
  summary->add_option("LOG", summary_log, "LCM log file")->required()->check(CLI::ExistingFile);

  // export
  std::string export_log;
  std::string export_channel;
  std::string export_format = "jsonl";
  std::string export_out;
  CLI::App* exp = app.add_subcommand(
      "export",
      "Decode every event of one channel: JSON lines (channel, log_utime = the event's log "
      "timestamp in µs, then every field by name) or CSV (one column per field, arrays "
      "flattened as name_0, name_1, ...).");
  exp->add_option("LOG", export_log, "LCM log file")->required()->check(CLI::ExistingFile);
  exp->add_option("--channel", export_channel, "Channel to export, e.g. HEXAPOD_JOINT_CMD")
      ->required();
  exp->add_option("--format", export_format, "jsonl or csv")
      ->capture_default_str()
      ->check(CLI::IsMember({"jsonl", "csv"}));
  exp->add_option("-o,--out", export_out, "Output file (default: standard output)");

  // plot
  std::string plot_log;
  std::string plot_out = "plots";
  std::string plot_time = "log";
  std::string gnuplot = "gnuplot";
  CLI::App* plot = app.add_subcommand(
      "plot",
      "PNG plots with gnuplot: foot_height.png (foot z per leg, from HEXAPOD_GAIT_STATUS), "
      "gait_diagram.png (feet in the air), joints.png (HEXAPOD_JOINT_CMD vs HEXAPOD_JOINT_STATE), "
      "body_pose.png (HEXAPOD_SIM_TRUTH, else HEXAPOD_IMU). Data and scripts are kept next to "
      "the PNGs.");
  plot->add_option("LOG", plot_log, "LCM log file")->required()->check(CLI::ExistingFile);
  plot->add_option("--out", plot_out, "Output directory (created if missing)")
      ->capture_default_str();
  plot->add_option("--time", plot_time,
                   "Time axis: log (the events' log timestamps, one clock for all channels) or "
                   "utime (each message's own time: controller/sim time)")
      ->capture_default_str()
      ->check(CLI::IsMember({"log", "utime"}));
  plot->add_option("--gnuplot", gnuplot, "The gnuplot executable")->capture_default_str();

  // replay
  std::string replay_log;
  ReplayOptions replay_options;
  std::string replay_key_path;
  gait::ControllerFlags controller_flags;  // the recorded run's, where the log has none
  CLI::App* replay = app.add_subcommand(
      "replay",
      "Recompute every HEXAPOD_JOINT_CMD of LOG with the gait controller core, fed the logged "
      "teleop commands and joint states in the order and at the ticks the commands record, "
      "and compare: exit 0 when all are identical, 1 and the first divergence (tick, joint, "
      "logged vs recomputed) otherwise, 3 when inputs named by the commands are missing from "
      "the log. The controller settings are those of the recorded run's HEXAPOD_GAIT_CONFIG "
      "when the log has one (else hexapod-gait's defaults, from --config); the flags below "
      "override them.");
  replay->add_option("LOG", replay_log, "LCM log file")->required()->check(CLI::ExistingFile);
  replay
      ->add_option("--tolerance", replay_options.tolerance_rad,
                   "Accept joint positions within this many radians (0: byte for byte)")
      ->check(hexapod::bus::FiniteRange(0.0, 3.15));
  std::string replay_robot;
  hexapod::bus::AddRobotFlag(*replay, &replay_robot);
  replay->add_option("--key", replay_key_path,
                     "The key of a log recorded with signed commands: checks the teleop tags "
                     "too (without it, all but the tags)")
      ->check(CLI::ExistingFile);
  std::string write_path;
  replay->add_option("--write", write_path,
                     "Write the log with the recomputed joint commands and gait status here "
                     "(to update a golden log on purpose)");
  gait::AddControllerFlags(*replay, &controller_flags);

  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;

  if (*record) {
    if (!record_robot.empty()) {
      if (!rec.channels.empty()) {
        std::cerr << "hexapod-log record: give --robot or --channels, not both\n";
        return 2;
      }
      rec.channels = hexapod::bus::RobotChannels(record_robot).AllPattern();
    }
    return RunRecorder(rec);
  }
  if (*summary) {
    std::cout << FormatSummary(Summarize(summary_log));
    return 0;
  }
  if (*exp) {
    const ExportFormat format = export_format == "csv" ? ExportFormat::kCsv : ExportFormat::kJsonl;
    if (export_out.empty()) {
      ExportChannel(export_log, export_channel, format, std::cout, std::cerr);
    } else {
      std::ofstream out(export_out);
      if (!out) throw std::runtime_error("cannot write '" + export_out + "'");
      ExportChannel(export_log, export_channel, format, out, std::cerr);
      if (!out.flush()) throw std::runtime_error("error writing '" + export_out + "'");
    }
    return 0;
  }
  if (*plot) {
    const TimeBase base = plot_time == "utime" ? TimeBase::kUtime : TimeBase::kLog;
    std::vector<std::string> notes;
    const PlotData data = ExtractPlotData(plot_log, base);
    const auto files = MakePlotFiles(data, base, &notes);
    for (const std::string& note : notes)
      std::fprintf(stderr, "hexapod-log plot: %s\n", note.c_str());
    if (data.skipped > 0) {
      std::fprintf(stderr, "hexapod-log plot: %lld events did not decode (skipped)\n",
                   static_cast<long long>(data.skipped));
    }
    if (files.empty()) throw std::runtime_error(plot_log + ": nothing to plot");
    for (const std::string& png : RunGnuplot(files, plot_out, gnuplot))
      std::printf("%s\n", png.c_str());
    return 0;
  }
  if (*replay) {
    const auto start = std::chrono::steady_clock::now();
    const std::string description = config.empty() ? DefaultConfigPath() : config;
    RobotDescription robot = LoadRobotDescription(description);
    const LoadedLog log = LoadLog(replay_log, replay_robot);
    // The recorded run's settings (its HEXAPOD_GAIT_CONFIG when the controller published
    // one); flags given here override them one by one.
    RecordedSettings recorded = RecordedConfig(log.input, &robot, controller_flags.rate_hz);
    gait::ControllerConfig& cfg = recorded.config;
    const bool logged = recorded.from_log;
    if (logged)
      std::printf("settings: from the log's %s\n", hexapod::channels::kGaitConfig);
    else
      std::printf("settings: hexapod-gait's defaults (none in the log)\n");
    if (!recorded.warning.empty()) std::fprintf(stderr, "hexapod-log: %s\n", recorded.warning.c_str());
    if (recorded.message && recorded.message->description_hash != 0 &&
        recorded.message->description_hash != hexapod::FileHash(description)) {
      std::fprintf(stderr,
                   "hexapod-log: warning: the run used another robot description (%s) than %s\n",
                   recorded.message->description_path.c_str(), description.c_str());
    }
    if (logged) {
      for (const CLI::Option* opt : replay->get_options()) {
        if (opt->count() > 0 && opt->get_name() != "--write" && opt->get_name() != "--tolerance" &&
            opt->get_name() != "--key" && opt->get_name() != "--robot" &&
            opt->get_name() != "LOG" && opt->get_name() != "--config")
          std::printf("settings: %s given: overrides the log's\n", opt->get_name().c_str());
      }
    }
    gait::ApplyControllerFlags(*replay, controller_flags, /*only_given=*/logged, &cfg);
    if (!replay_key_path.empty()) replay_options.key = hexapod::bus::AuthKey::Load(replay_key_path);
    const ReplayResult result = ReplayLog(log, robot, cfg, replay_options, write_path);
    const double cpu_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s", FormatReplay(result).c_str());
    const double run_s = static_cast<double>(result.compared) * result.period_s;
    if (result.compared > 0 && cpu_s > 0) {
      std::printf("replayed %.2f s of control in %.3f s (reading the log included): %.0fx real "
                  "time\n",
                  run_s, cpu_s, run_s / cpu_s);
    }
    if (!write_path.empty()) std::printf("wrote %s\n", write_path.c_str());
    if (result.ok()) return 0;
    return result.diverged > 0 ? 1 : 3;
  }
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Main(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hexapod-log: error: %s\n", e.what());
    return 1;
  }
}
