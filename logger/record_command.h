#pragma once

// `hexapod-log record`: its flags and its run (the recorder is recorder.h).

#include <CLI/CLI.hpp>
#include <string>

#include "logger/recorder.h"

namespace hexapod::logger {

class RecordCommand {
 public:
  /// Adds the subcommand and its flags to `parent`.
  explicit RecordCommand(CLI::App& parent);
  bool chosen() const { return app_->parsed(); }
  int Run();

 private:
  CLI::App* app_ = nullptr;
  RecordOptions rec_;
  std::string robot_;
};

}  // namespace hexapod::logger
