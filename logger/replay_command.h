#pragma once

// `hexapod-log replay`: its flags and its run (replay itself is replay.h).

#include <CLI/CLI.hpp>
#include <string>

#include "gait_controller/controller_flags.h"
#include "logger/replay.h"

namespace hexapod::logger {

class ReplayCommand {
 public:
  /// Adds the subcommand and its flags to `parent`.
  explicit ReplayCommand(CLI::App& parent);
  bool chosen() const { return app_->parsed(); }
  /// `config`: --config of hexapod-log ("" = the default description).
  int Run(const std::string& config);

 private:
  CLI::App* app_ = nullptr;
  std::string log_, robot_, key_path_, write_path_;
  ReplayOptions options_;
  gait::ControllerFlags controller_flags_;  // the recorded run's, where the log has none
};

}  // namespace hexapod::logger
