#pragma once

// The three ways hexapod-teleop runs, one per input: a gamepad (SDL2, or a virtual one fed
// from a file), the terminal keyboard, a command script. Shell code: each loops on a clock,
// reads its input, maps it with the pure core (mapping.h, keyboard.h, script_player.h) and
// publishes. main.cpp only parses flags and picks one.

#include <cstdint>
#include <functional>
#include <lcm/lcm-cpp.hpp>
#include <optional>
#include <string>

#include "bus/auth.h"
#include "bus/publisher.h"
#include "bus/robot_channels.h"
#include "hexapod/gait_status_t.hpp"
#include "hexapod/gamepad_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"
#include "teleop/command_script.h"
#include "teleop/mapping.h"
#include "teleop/teleop_clock.h"

namespace hexapod::teleop {

/// Stamps every message with the sender and a utime, and numbers it per channel.
class TeleopPublisher {
 public:
  /// Publishes on `channels` (the robot's names); signs HEXAPOD_TELEOP when `signer` is set.
  TeleopPublisher(lcm::LCM& lcm, std::string sender, const bus::RobotChannels& channels,
                  std::optional<bus::Signer> signer);
  void Teleop(teleop_cmd_t cmd, int64_t utime);
  void Gamepad(gamepad_t raw, int64_t utime);
  int64_t errors() const { return teleop_.errors() + gamepad_.errors(); }
  const std::string& teleop_channel() const { return teleop_.channel(); }
  bool signing() const { return signer_.has_value(); }

 private:
  std::string sender_;
  std::optional<bus::Signer> signer_;
  bus::NumberedPublisher<teleop_cmd_t> teleop_;
  bus::NumberedPublisher<gamepad_t> gamepad_;
};

struct RunContext {
  lcm::LCM* lcm = nullptr;
  TeleopPublisher* pub = nullptr;
  std::string gait_status_channel;  // keyboard mode shows the controller's state from it
  MappingConfig mapping;
  GaitLimits limits;
  double period_s = 0.02;         // the fixed publish rate
  double min_interval_s = 0.005;  // the cap on publishing on change
  bool quiet = false;
  double report_period_s = 0;  // script mode: print "t=<script time>" this often (0: never)
  std::function<bool()> stop;  // SIGINT, SIGTERM or SIGHUP seen
  std::function<void(const std::string&)> log;
};

/// Interactive modes end by asking for nothing and giving up the driver lock.
void PublishGoodbye(RunContext& ctx, teleop_cmd_t last);

int RunGamepad(RunContext& ctx, const std::string& device, const std::string& controller_db,
               const std::string& virtual_file);
int RunKeyboard(RunContext& ctx);
/// Plays `script` on `clock` (the wall clock, or the simulator's with --sim-clock) and
/// returns at its end.
int RunScript(RunContext& ctx, const CommandScript& script, TeleopClock& clock);

}  // namespace hexapod::teleop
