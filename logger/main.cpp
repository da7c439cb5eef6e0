// hexapod-log: capture (lcm-logger, stopped losslessly), summary, export, plots and
// deterministic replay of LCM logs. Only parses flags and calls the library.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "bus/channels.h"
#include "bus/flags.h"
#include "logger/export.h"
#include "logger/gnuplot.h"
#include "logger/log_files.h"
#include "logger/plot.h"
#include "logger/record_command.h"
#include "logger/replay_command.h"
#include "logger/summary.h"
#include "robot_model/description.h"

namespace {

using namespace hexapod::logger;

int Main(int argc, char** argv) {
  CLI::App app{
      "hexapod-log: records the hexapod's LCM traffic losslessly (lcm-logger's file format) and "
      "works on the logs: summary, export to JSON lines / CSV, gnuplot plots, and replay of the "
      "gait controller against a log. See logger/README.md."};
  app.require_subcommand(1);
  std::string config;
  app.add_option(
         "--config", config,
         "Robot description (TOML) for the subcommands that need one (replay; plot: the foot "
         "radius); "
         "default: $HEXAPOD_CONFIG or the shipped config/tigerbug.toml")
      ->check(CLI::ExistingFile);
  app.fallthrough();  // `replay LOG --config FILE` as well as `--config FILE replay LOG`

  RecordCommand record(app);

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
  auto* channel_opt =
      exp->add_option("--channel", export_channel, "Channel to export, e.g. HEXAPOD_JOINT_CMD");
  bool export_all = false;
  exp->add_flag("--all", export_all,
                "Every channel, in log order, as JSON lines (each line names its channel)")
      ->excludes(channel_opt);
  exp->add_option("--format", export_format, "jsonl or csv")
      ->capture_default_str()
      ->check(CLI::IsMember({"jsonl", "csv"}));
  exp->add_option("-o,--out", export_out, "Output file (default: standard output)");

  // plot
  std::string plot_log;
  std::string plot_out = "plots";
  std::string plot_time = "utime";
  std::string gnuplot = "gnuplot";
  CLI::App* plot = app.add_subcommand(
      "plot",
      "PNG plots with gnuplot: foot_height.png (feet above the ground per leg: HEXAPOD_SIM_TRUTH, "
      "else HEXAPOD_GAIT_STATUS above the lowest foot), gait_diagram.png (feet in the air), "
      "joints.png (HEXAPOD_JOINT_CMD vs HEXAPOD_JOINT_STATE, one line per source), "
      "body_pose.png (HEXAPOD_SIM_TRUTH, else HEXAPOD_IMU). Data and scripts are kept next to "
      "the PNGs. The foot radius comes from --config.");
  plot->add_option("LOG", plot_log, "LCM log file")->required()->check(CLI::ExistingFile);
  plot->add_option("--out", plot_out, "Output directory (created if missing)")
      ->capture_default_str();
  plot->add_option("--time", plot_time,
                   "Time axis. utime: the messages' own time, i.e. control/sim time (lockstep "
                   "runs at their true length), on the clock of HEXAPOD_JOINT_CMD (else the "
                   "first of gait status, sim truth, joint states, IMU); a message whose utime "
                   "is more than 10 s from its log time mapped onto that clock (wall-clock µs "
                   "since 1970 vs sim time, a restarted simulator) is placed by its log time. "
                   "log: the logger's receive time, one clock for every channel (a lockstep run "
                   "looks shorter)")
      ->capture_default_str()
      ->check(CLI::IsMember({"log", "utime"}));
  plot->add_option("--gnuplot", gnuplot, "The gnuplot executable")->capture_default_str();

  ReplayCommand replay(app);

  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;

  if (record.chosen()) return record.Run();
  if (*summary) {
    std::cout << FormatSummary(Summarize(summary_log));
    return 0;
  }
  if (*exp) {
    const ExportFormat format = export_format == "csv" ? ExportFormat::kCsv : ExportFormat::kJsonl;
    if (!export_all && export_channel.empty()) {
      std::cerr << "hexapod-log export: give --channel NAME or --all\n";
      return 2;
    }
    if (export_all && format == ExportFormat::kCsv) {
      std::cerr << "hexapod-log export: --all writes JSON lines (a CSV holds one type)\n";
      return 2;
    }
    std::ofstream file;
    if (!export_out.empty()) {
      file.open(export_out);
      if (!file) throw std::runtime_error("cannot write '" + export_out + "'");
    }
    std::ostream& out = export_out.empty() ? std::cout : file;
    if (export_all) {
      ExportAllChannels(export_log, out, std::cerr);
    } else {
      ExportChannel(export_log, export_channel, format, out, std::cerr);
    }
    if (!out.flush()) throw std::runtime_error("error writing '" + export_out + "'");
    return 0;
  }
  if (*plot) {
    const TimeBase base = plot_time == "utime" ? TimeBase::kUtime : TimeBase::kLog;
    std::vector<std::string> notes;
    const double foot_radius_m =
        hexapod::LoadRobotDescription(config.empty() ? hexapod::DefaultConfigPath() : config)
            .foot_radius_m;
    const PlotData data = ExtractPlotData(plot_log, base, foot_radius_m);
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
  if (replay.chosen()) return replay.Run(config);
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
