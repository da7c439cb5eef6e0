#pragma once

// `hexapod-log replay`: recomputes every HEXAPOD_JOINT_CMD of a log with the gait controller
// core (gait::Controller) and compares it with the logged one.
//
// What is fed, for each logged joint command in tick order (see gait_controller/README.md):
// - teleop: the command names the last teleop message the controller accepted before that
//   tick (teleop_sender, teleop_seq, teleop_utime). All logged HEXAPOD_TELEOP messages up to
//   and including that one (in log order) that were not fed yet are fed, then the tick runs.
//   Messages that the controller ignored (another sender, old seq, invalid) only change its
//   reject counters, so their exact position does not matter for the joint commands.
// - joint states: in lockstep (state_tick >= 0) the logged HEXAPOD_JOINT_STATE up to and
//   including the simulator's with tick == state_tick; on the wall clock exactly those the
//   command says the controller had received (sim_state_seq, hw_state_seq: per source, by
//   seq), in log order (a state may reach the logger before a command and the controller
//   only after that tick).
// - settings: `hexapod-log replay` takes them from the log's HEXAPOD_GAIT_CONFIG when it has
//   one (LoggedGaitConfig), so a run made with non-default flags replays without them.
// - start-up: the controller publishes joint commands only once started, but a gait status
//   every tick. The statuses before the first command give the unpublished ticks, which are
//   replayed with the inputs logged before each. On the wall clock (state_tick < 0) the
//   controller ticks one period after it starts, so teleop messages logged more than two
//   periods before its first output were sent before it ran and are not fed. Without
//   statuses in the log: when no joint state precedes the first command it started from
//   the rest pose after its start-up window (startup_window_ticks unpublished ticks).
// Then Tick(tick, utime, state_tick) with the logged values, encode, compare.
//
// Pure apart from reading (and, for --write, writing) log files: no clock, no socket.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gait_controller/controller.h"
#include "robot_model/description.h"

namespace hexapod::logger {

struct ReplayOptions {
  double tolerance_rad = 0;  // 0: byte for byte; > 0: positions within this, the rest exact
  std::string write_path;    // non-empty: write the log with the recomputed commands here
};

struct Divergence {
  int64_t tick = -1;
  std::string field;   // e.g. "position_7" or "teleop_seq" ("" when the event is unusable)
  int joint = -1;      // 0..17 when the field is a joint position
  std::string logged;  // value as text
  std::string recomputed;
  std::string what;  // one line, human-readable
};

struct ReplayResult {
  int64_t commands = 0;   // logged joint commands
  int64_t compared = 0;   // recomputed and compared
  int64_t identical = 0;  // byte-identical (or within the tolerance)
  int64_t diverged = 0;
  std::optional<Divergence> first;    // the first divergence, in tick order
  std::vector<std::string> problems;  // inputs missing from the log, unusable events
  int64_t first_tick = -1, last_tick = -1;
  double period_s = 0;  // control period of the logged commands
  int64_t teleop_fed = 0, states_fed = 0, startup_ticks = 0;
  int64_t teleop_skipped = 0;            // logged before the controller was running: never received
  std::vector<std::string> read_issues;  // damaged regions of the log file

  /// True when every logged command was recomputed identically and nothing was missing.
  bool ok() const { return commands > 0 && diverged == 0 && problems.empty(); }
};

/// The controller configuration replay uses by default: the process's defaults for
/// `robot` (ControllerConfig::FromDescription).
gait::ControllerConfig DefaultReplayConfig(const RobotDescription& robot);

/// period_s of the first decodable HEXAPOD_JOINT_CMD of the log (0 when none).
double FirstCommandPeriod(const std::string& path);

/// The first decodable HEXAPOD_GAIT_CONFIG of a log (the recorded run's controller settings),
/// if it has one.
std::optional<gait_config_t> LoggedGaitConfig(const std::string& path);

/// The settings to replay a log with: hexapod-gait's defaults for the description at the
/// recorded control rate (rate_hz > 0 forces one; else the log's HEXAPOD_GAIT_CONFIG, else
/// its first command's period), with the log's HEXAPOD_GAIT_CONFIG applied when it has a
/// valid one. Sets robot->gait.control_rate_hz to the rate used.
struct RecordedSettings {
  gait::ControllerConfig config;
  std::optional<gait_config_t> message;  // the log's HEXAPOD_GAIT_CONFIG, if any
  bool from_log = false;                 // message applied
  std::string warning;                   // why a message could not be applied
};
RecordedSettings RecordedConfig(const std::string& path, RobotDescription* robot, double rate_hz);

/// Replays the log at `path`. Throws std::runtime_error when the log cannot be read or
/// (with write_path) written; content problems are reported in the result.
ReplayResult Replay(const std::string& path, const RobotDescription& robot,
                    const gait::ControllerConfig& config, const ReplayOptions& options);

/// A multi-line report: counts, the first divergence (tick, joint, logged vs recomputed).
std::string FormatReplay(const ReplayResult& result);

}  // namespace hexapod::logger
