// `hexapod-log replay` (replay_command.h).
#include "logger/replay_command.h"

#include <chrono>
#include <cstdio>

#include "bus/auth.h"
#include "bus/channels.h"
#include "bus/flags.h"
#include "logger/log_files.h"
#include "robot_model/description.h"

namespace hexapod::logger {

ReplayCommand::ReplayCommand(CLI::App& parent) {
  app_ = parent.add_subcommand(
      "replay",
      "Recompute every HEXAPOD_JOINT_CMD of LOG with the gait controller core, fed the logged "
      "teleop commands and joint states in the order and at the ticks the commands record, "
      "and compare: exit 0 when all are identical, 1 and the first divergence (tick, joint, "
      "logged vs recomputed) otherwise, 3 when inputs named by the commands are missing from "
      "the log. The controller settings are those of the recorded run's HEXAPOD_GAIT_CONFIG "
      "when the log has one (else hexapod-gait's defaults, from --config); the flags below "
      "override them.");
  app_->add_option("LOG", log_, "LCM log file")->required()->check(CLI::ExistingFile);
  app_->add_option("--tolerance", options_.tolerance_rad,
                   "Accept joint positions within this many radians (0: byte for byte)")
      ->check(hexapod::bus::FiniteRange(0.0, 3.15));
  hexapod::bus::AddRobotFlag(*app_, &robot_);
  app_->add_option("--key", key_path_,
                   "The key of a log recorded with signed commands: checks the teleop tags "
                   "too (without it, all but the tags)")
      ->check(CLI::ExistingFile);
  app_->add_option("--write", write_path_,
                   "Write the log with the recomputed joint commands and gait status here "
                   "(to update a golden log on purpose)");
  gait::AddControllerFlags(*app_, &controller_flags_);
}

int ReplayCommand::Run(const std::string& config) {
  const auto start = std::chrono::steady_clock::now();
  const std::string description = config.empty() ? DefaultConfigPath() : config;
  RobotDescription robot = LoadRobotDescription(description);
  const LoadedLog log = LoadLog(log_, robot_);
  // The recorded run's settings (its HEXAPOD_GAIT_CONFIG when the controller published
  // one); flags given here override them one by one.
  RecordedSettings recorded = RecordedConfig(log.input, &robot, controller_flags_.rate_hz);
  gait::ControllerConfig& cfg = recorded.config;
  const bool logged = recorded.from_log;
  if (logged)
    std::printf("settings: from the log's %s\n", hexapod::channels::kGaitConfig);
  else
    std::printf("settings: hexapod-gait's defaults (none in the log)\n");
  if (!recorded.warning.empty())
    std::fprintf(stderr, "hexapod-log: %s\n", recorded.warning.c_str());
  if (recorded.message && recorded.message->description_hash != 0 &&
      recorded.message->description_hash != hexapod::FileHash(description)) {
    std::fprintf(stderr,
                 "hexapod-log: warning: the run used another robot description (%s) than %s\n",
                 recorded.message->description_path.c_str(), description.c_str());
  }
  if (logged) {
    for (const CLI::Option* opt : app_->get_options()) {
      if (opt->count() > 0 && opt->get_name() != "--write" && opt->get_name() != "--tolerance" &&
          opt->get_name() != "--key" && opt->get_name() != "--robot" && opt->get_name() != "LOG" &&
          opt->get_name() != "--config")
        std::printf("settings: %s given: overrides the log's\n", opt->get_name().c_str());
    }
  }
  gait::ApplyControllerFlags(*app_, controller_flags_, /*only_given=*/logged, &cfg);
  if (!key_path_.empty()) options_.key = hexapod::bus::AuthKey::Load(key_path_);
  const ReplayResult result = ReplayLog(log, robot, cfg, options_, write_path_);
  const double cpu_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s", FormatReplay(result).c_str());
  const double run_s = static_cast<double>(result.compared) * result.period_s;
  if (result.compared > 0 && cpu_s > 0) {
    std::printf(
        "replayed %.2f s of control in %.3f s (reading the log included): %.0fx real "
        "time\n",
        run_s, cpu_s, run_s / cpu_s);
  }
  if (!write_path_.empty()) std::printf("wrote %s\n", write_path_.c_str());
  if (result.ok()) return 0;
  return result.diverged > 0 ? 1 : 3;
}

}  // namespace hexapod::logger
