#include "logger/replay.h"

#include <algorithm>
#include <cmath>

#include "bus/channels.h"
#include "bus/decode.h"
#include "gait_controller/controller_lcm.h"
#include "logger/replay_feed.h"

namespace hexapod::logger {
namespace {

template <class T>
std::vector<uint8_t> Encoded(const T& msg) {
  std::vector<uint8_t> bytes(msg.getEncodedSize());
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

// The divergence of one recomputed command, if any.
std::optional<Divergence> Check(const joint_cmd_t& logged, const std::vector<uint8_t>& logged_bytes,
                                const joint_cmd_t& recomputed,
                                const std::vector<uint8_t>& recomputed_bytes, bool started,
                                double tolerance_rad) {
  const std::string tick = "tick " + std::to_string(logged.tick);
  if (!started) {
    return Divergence{logged.tick,
                      "",
                      -1,
                      "published",
                      "not started",
                      tick +
                          ": the recomputed controller has not started yet (start-up window "
                          "or joint states differ)"};
  }
  if (recomputed_bytes == logged_bytes) return std::nullopt;
  std::optional<Divergence> d = Compare(logged, recomputed, tolerance_rad);
  if (!d && tolerance_rad == 0) {
    d = Divergence{logged.tick, "", -1, "", "", tick + ": same field values but different bytes"};
  }
  return d;
}

// The signature is the shell's envelope (the key and the wall clock), not the controller's
// output: the recomputed command carries the logged one's.
void CopyAuthEnvelope(const joint_cmd_t& from, joint_cmd_t* to) {
  to->auth_key_id = from.auth_key_id;
  to->auth_epoch = from.auth_epoch;
  to->auth_counter = from.auth_counter;
  std::copy(std::begin(from.auth_tag), std::end(from.auth_tag), to->auth_tag);
}

}  // namespace

gait::ControllerConfig DefaultReplayConfig(const RobotDescription& robot) {
  return gait::ControllerConfig::FromDescription(robot);
}

RecordedSettings RecordedConfig(const ReplayInput& input, RobotDescription* robot, double rate_hz) {
  RecordedSettings out;
  out.message = input.gait_config;
  if (rate_hz <= 0 && out.message && std::isfinite(out.message->control_rate_hz))
    rate_hz = out.message->control_rate_hz;
  if (rate_hz <= 0) {
    for (const auto& c : input.cmds) {
      if (std::isfinite(c.msg.period_s) && c.msg.period_s > 0) {
        rate_hz = 1.0 / c.msg.period_s;
        break;
      }
    }
  }
  if (rate_hz > 0) robot->gait.control_rate_hz = rate_hz;
  out.config = DefaultReplayConfig(*robot);
  if (out.message) {
    std::string why;
    gait_config_t m = *out.message;
    m.control_rate_hz = out.config.core.control_rate_hz;  // a forced rate wins
    out.from_log = gait::ApplyConfigMessage(m, &out.config, &why);
    if (!out.from_log)
      out.warning = "the log's " + std::string(channels::kGaitConfig) + " is unusable (" + why +
                    "): hexapod-gait's defaults instead";
  }
  return out;
}

ReplayResult Replay(const std::vector<LoggedEvent>& events, const ReplayInput& in,
                    const RobotDescription& robot, const gait::ControllerConfig& config,
                    const ReplayOptions& options) {
  ReplayResult result;
  // A logged command that does not decode counts as diverged, named after the one before it.
  for (size_t index : in.undecodable_cmds) {
    const Indexed<joint_cmd_t>* before = nullptr;
    for (const auto& c : in.cmds) {
      if (c.index > index) break;
      before = &c;
    }
    const std::string after =
        before ? "after tick " + std::to_string(before->msg.tick) : "before the first readable one";
    ++result.diverged;
    result.problems.push_back("a logged joint command " + after + " does not decode");
    if (!result.first) {
      Divergence d;
      d.tick = before ? before->msg.tick + 1 : -1;
      d.what = "logged joint command " + after + " does not decode (damaged event)";
      result.first = d;
    }
  }
  result.commands = static_cast<int64_t>(in.cmds.size() + in.undecodable_cmds.size());
  if (in.cmds.empty()) {
    result.problems.push_back("no decodable HEXAPOD_JOINT_CMD in the log: nothing to replay");
    return result;
  }
  result.first_tick = in.cmds.front().msg.tick;
  result.last_tick = in.cmds.back().msg.tick;
  result.period_s = in.cmds.front().msg.period_s;

  // The controller's id is its own choice at start-up: the recorded run's.
  gait::ControllerConfig recorded = config;
  recorded.controller_id = in.cmds.front().msg.controller_id;
  if (recorded.controller_id == 0) recorded.controller_id = config.controller_id;  // old logs
  gait::ControllerLcm controller(robot, recorded);
  std::optional<bus::Verifier> verifier;
  if (in.gait_config && in.gait_config->auth_required) {
    const int64_t key_id = in.gait_config->auth_key_id;
    if (options.key && options.key->id() != key_id)
      result.problems.push_back("--key is not the key the log was recorded with (key id " +
                                std::to_string(options.key->id()) + ", the log's " +
                                std::to_string(key_id) + "): tags not checked");
    verifier = options.key && options.key->id() == key_id
                   ? bus::Verifier(*options.key, bus::kAuthWindowUs)
                   : bus::Verifier::WithoutTags(key_id, bus::kAuthWindowUs);
  }
  ReplayFeeder feeder(events, in, &controller, std::move(verifier));
  feeder.StartUp();
  std::map<int64_t, std::vector<uint8_t>> status_by_tick;
  for (size_t c = 0; c < in.cmds.size(); ++c) {
    const joint_cmd_t& logged = in.cmds[c].msg;
    if (c > 0 && logged.tick <= in.cmds[c - 1].msg.tick) {
      result.problems.push_back("tick " + std::to_string(logged.tick) + " follows tick " +
                                std::to_string(in.cmds[c - 1].msg.tick) +
                                ": not one controller run (restarted?); replay stops there");
      break;
    }
    for (std::string& missing : feeder.FeedFor(c)) result.problems.push_back(std::move(missing));
    feeder.StartFromRestIfNeeded(c, config.startup_window_ticks);

    joint_cmd_t recomputed = controller.Tick(logged.tick, logged.utime, logged.state_tick);
    CopyAuthEnvelope(logged, &recomputed);
    ++result.compared;
    std::vector<uint8_t> bytes = Encoded(recomputed);
    const std::optional<Divergence> divergence =
        Check(logged, events[in.cmds[c].index].data, recomputed, bytes, controller.started(),
              options.tolerance_rad);
    if (divergence) {
      ++result.diverged;
      if (!result.first) result.first = divergence;
    } else {
      ++result.identical;
    }
    if (options.keep_recomputed) {
      result.recomputed[in.cmds[c].index] = std::move(bytes);
      status_by_tick[logged.tick] = Encoded(controller.Status());
    }
  }
  const FeedCounts& fed = feeder.counts();
  result.teleop_fed = fed.teleop_fed;
  result.states_fed = fed.states_fed;
  result.startup_ticks = fed.startup_ticks;
  result.teleop_skipped = fed.teleop_skipped;
  result.teleop_refused = fed.teleop_refused;
  result.other_controller_cmds = in.other_controller_cmds;
  if (options.keep_recomputed) {
    for (const auto& st : in.statuses) {
      if (auto s = status_by_tick.find(st.msg.tick); s != status_by_tick.end())
        result.recomputed[st.index] = s->second;
    }
  }
  return result;
}

std::vector<LoggedEvent> RewrittenLog(const std::vector<LoggedEvent>& events,
                                      const ReplayResult& result) {
  std::vector<LoggedEvent> out = events;
  for (const auto& [index, bytes] : result.recomputed) out[index].data = bytes;
  return out;
}

std::string FormatReplay(const ReplayResult& r) {
  std::string text = std::to_string(r.commands) + " joint commands (ticks " +
                     std::to_string(r.first_tick) + ".." + std::to_string(r.last_tick) + ", " +
                     Text(r.period_s) + " s period): " + std::to_string(r.identical) +
                     " identical, " + std::to_string(r.diverged) + " diverged; fed " +
                     std::to_string(r.teleop_fed) + " teleop and " + std::to_string(r.states_fed) +
                     " joint state messages";
  if (r.startup_ticks > 0) text += ", " + std::to_string(r.startup_ticks) + " start-up ticks";
  if (r.teleop_skipped > 0) {
    text += ", " + std::to_string(r.teleop_skipped) +
            " teleop messages logged before the controller ran skipped";
  }
  if (r.teleop_refused > 0) {
    text += ", " + std::to_string(r.teleop_refused) +
            " teleop messages refused by the signature check, as recorded";
  }
  if (r.other_controller_cmds > 0) {
    text += ", " + std::to_string(r.other_controller_cmds) +
            " commands of another controller not replayed";
  }
  text += "\n";
  if (r.first) text += "first divergence: " + r.first->what + "\n";
  for (const std::string& p : r.problems) text += "problem: " + p + "\n";
  for (const std::string& p : r.read_issues) text += "damaged log: " + p + "\n";
  return text;
}

}  // namespace hexapod::logger
