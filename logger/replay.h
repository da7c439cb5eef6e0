#pragma once

// `hexapod-log replay`: recomputes every HEXAPOD_JOINT_CMD of a log with the gait controller
// core (gait::ControllerLcm) and compares it with the logged one.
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
// - IMU: the logged HEXAPOD_IMU samples up to and including the one the command names
//   (imu_seq), in log order; only body levelling reads them, so a log recorded without
//   levelling replays without them.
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
// Pure: the log's events in, the result (and the recomputed events) out. Replay reads the
// events (replay_input.h), feeds them by the rules above (replay_feed.h), compares
// (replay_compare.h) and rewrites; log_files.h reads and writes the files.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bus/auth.h"
#include "gait_controller/controller_lcm.h"
#include "logger/replay_compare.h"
#include "logger/replay_input.h"
#include "robot_model/description.h"

namespace hexapod::logger {

struct ReplayOptions {
  double tolerance_rad = 0;      // 0: byte for byte; > 0: positions within this, the rest exact
  bool keep_recomputed = false;  // fill ReplayResult::recomputed (for --write)
  // A log recorded with signed teleop: with the key its tags are checked too; without it
  // everything but the tags (key id, order, replays, age), as bus::Verifier::WithoutTags.
  std::optional<bus::AuthKey> key;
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
  int64_t teleop_refused = 0;            // failed the recorded controller's signature check
  int64_t teleop_skipped = 0;            // logged before the controller was running: never received
  int64_t other_controller_cmds = 0;     // another controller's commands in the log: not replayed
  std::vector<std::string> read_issues;  // damaged regions of the log file (the shell's)
  /// With keep_recomputed: event index -> recomputed bytes, for the joint commands and the
  /// gait statuses of the replayed ticks.
  std::map<size_t, std::vector<uint8_t>> recomputed;

  /// True when every logged command was recomputed identically and nothing was missing.
  bool ok() const { return commands > 0 && diverged == 0 && problems.empty(); }
};

/// The controller configuration replay uses by default: the process's defaults for
/// `robot` (ControllerConfig::FromDescription).
gait::ControllerConfig DefaultReplayConfig(const RobotDescription& robot);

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
RecordedSettings RecordedConfig(const ReplayInput& input, RobotDescription* robot, double rate_hz);

/// Replays the log's events (`input` = IndexLog(events)).
ReplayResult Replay(const std::vector<LoggedEvent>& events, const ReplayInput& input,
                    const RobotDescription& robot, const gait::ControllerConfig& config,
                    const ReplayOptions& options);

/// The log with the recomputed joint commands and gait statuses in place of the logged ones
/// (result from Replay with keep_recomputed).
std::vector<LoggedEvent> RewrittenLog(const std::vector<LoggedEvent>& events,
                                      const ReplayResult& result);

/// A multi-line report: counts, the first divergence (tick, joint, logged vs recomputed).
std::string FormatReplay(const ReplayResult& result);

}  // namespace hexapod::logger
