#include "logger/replay.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <stdexcept>

#include "bus/channels.h"
#include "logger/log_reader.h"
#include "logger/message_fields.h"

namespace hexapod::logger {
namespace {

struct Logged {
  int64_t log_utime;
  std::string channel;
  std::vector<uint8_t> data;
};

template <class T>
struct Indexed {
  size_t index;  // into the event list (log order)
  T msg;
};

template <class T>
std::vector<uint8_t> Encoded(const T& msg) {
  std::vector<uint8_t> bytes(msg.getEncodedSize());
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

template <class T>
bool Decode(const Logged& ev, T* msg) {
  bool ok = false;
  DecodeAs(T::getTypeName(), ev.data.data(), static_cast<int>(ev.data.size()), [&](const auto& m) {
    if constexpr (std::is_same_v<std::decay_t<decltype(m)>, T>) {
      *msg = m;
      ok = true;
    }
  });
  return ok;
}

std::string Text(double v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : "?";
}

// Every field of a joint command as (name[_index], exact text, numeric value).
struct FlatField {
  std::string name;
  std::string text;
  double value = 0;
  int joint = -1;
};

class FlatVisitor {
 public:
  template <class T>
  void Field(const char* name, const T& value) {
    Add(name, value);
  }
  template <class T>
  void Bool(const char* name, const T& value) {
    Add(name, value);
  }
  std::vector<FlatField> fields;

 private:
  template <class T>
  void Add(const std::string& name, const T& v) {
    if constexpr (std::is_same_v<T, std::string>) {
      fields.push_back({name, "\"" + v + "\"", 0, -1});
    } else if constexpr (std::is_arithmetic_v<T>) {
      fields.push_back({name, std::is_floating_point_v<T> ? Text(v) : std::to_string(v),
                        static_cast<double>(v), -1});
    } else {
      for (size_t i = 0; i < std::size(v); ++i) {
        Add(name + "_" + std::to_string(i), v[i]);
        if (name == "position") fields.back().joint = static_cast<int>(i);
      }
    }
  }
};

std::string JointName(int joint) {
  static const char* kNames[3] = {"hip", "knee", "ankle"};
  return "leg " + std::to_string(joint / 3 + 1) + " " + kNames[joint % 3];
}

// The first difference between a logged and a recomputed command (nullopt: none beyond
// the tolerance). With tolerance 0 the caller has already seen the bytes differ.
std::optional<Divergence> Compare(const joint_cmd_t& logged, const joint_cmd_t& recomputed,
                                  double tolerance) {
  FlatVisitor a, b;
  VisitFields(logged, a);
  VisitFields(recomputed, b);
  for (size_t i = 0; i < a.fields.size() && i < b.fields.size(); ++i) {
    const FlatField& x = a.fields[i];
    const FlatField& y = b.fields[i];
    bool same = x.text == y.text;
    if (!same && x.joint >= 0 && tolerance > 0) same = std::abs(x.value - y.value) <= tolerance;
    if (same) continue;
    Divergence d;
    d.tick = logged.tick;
    d.field = x.name;
    d.joint = x.joint;
    d.logged = x.text;
    d.recomputed = y.text;
    d.what = "tick " + std::to_string(logged.tick) + ": " + x.name;
    if (x.joint >= 0) {
      d.what += " (" + JointName(x.joint) + ")";
    }
    d.what += ": logged " + x.text + ", recomputed " + y.text;
    if (x.joint >= 0) d.what += " (difference " + Text(y.value - x.value) + " rad)";
    return d;
  }
  return std::nullopt;
}

}  // namespace

gait::ControllerConfig DefaultReplayConfig(const RobotDescription& robot) {
  return gait::ControllerConfig::FromDescription(robot);
}

double FirstCommandPeriod(const std::string& path) {
  LogReader reader(path);
  while (const Event* ev = reader.Next()) {
    if (ev->channel != channels::kJointCmd) continue;
    Logged e{ev->log_utime, ev->channel, {ev->data, ev->data + ev->size}};
    joint_cmd_t m;
    if (Decode(e, &m) && std::isfinite(m.period_s) && m.period_s > 0) return m.period_s;
  }
  return 0;
}

std::optional<gait_config_t> LoggedGaitConfig(const std::string& path) {
  LogReader reader(path);
  while (const Event* ev = reader.Next()) {
    if (ev->channel != channels::kGaitConfig) continue;
    Logged e{ev->log_utime, ev->channel, {ev->data, ev->data + ev->size}};
    gait_config_t m;
    if (Decode(e, &m)) return m;
  }
  return std::nullopt;
}

RecordedSettings RecordedConfig(const std::string& path, RobotDescription* robot, double rate_hz) {
  RecordedSettings out;
  out.message = LoggedGaitConfig(path);
  if (rate_hz <= 0 && out.message && std::isfinite(out.message->control_rate_hz))
    rate_hz = out.message->control_rate_hz;
  if (rate_hz <= 0) {
    const double period_s = FirstCommandPeriod(path);
    if (period_s > 0) rate_hz = 1.0 / period_s;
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

ReplayResult Replay(const std::string& path, const RobotDescription& robot,
                    const gait::ControllerConfig& config, const ReplayOptions& options) {
  ReplayResult result;
  std::vector<Logged> events;
  std::vector<Indexed<teleop_cmd_t>> teleops;
  std::vector<Indexed<joint_state_t>> states;
  std::vector<Indexed<joint_cmd_t>> cmds;
  std::vector<Indexed<gait_status_t>> statuses;
  {
    LogReader reader(path);
    while (const Event* ev = reader.Next()) {
      events.push_back({ev->log_utime, ev->channel, {ev->data, ev->data + ev->size}});
      const Logged& e = events.back();
      const size_t index = events.size() - 1;
      if (e.channel == channels::kTeleop) {
        teleop_cmd_t m;
        if (Decode(e, &m)) teleops.push_back({index, m});  // else: the shell counted a reject
      } else if (e.channel == channels::kJointState) {
        joint_state_t m;
        if (Decode(e, &m)) states.push_back({index, m});
      } else if (e.channel == channels::kGaitStatus) {
        gait_status_t m;
        if (Decode(e, &m)) statuses.push_back({index, m});
      } else if (e.channel == channels::kJointCmd) {
        joint_cmd_t m;
        if (Decode(e, &m)) {
          cmds.push_back({index, m});
        } else {
          ++result.commands;
          ++result.diverged;
          const std::string after = cmds.empty()
                                        ? "before the first readable one"
                                        : "after tick " + std::to_string(cmds.back().msg.tick);
          result.problems.push_back("a logged joint command " + after + " does not decode");
          if (!result.first) {
            Divergence d;
            d.tick = cmds.empty() ? -1 : cmds.back().msg.tick + 1;
            d.what = "logged joint command " + after + " does not decode (damaged event)";
            result.first = d;
          }
        }
      }
    }
    for (const ReadIssue& issue : reader.issues()) result.read_issues.push_back(issue.what);
  }
  result.commands += static_cast<int64_t>(cmds.size());
  if (cmds.empty()) {
    result.problems.push_back("no decodable HEXAPOD_JOINT_CMD in the log: nothing to replay");
    return result;
  }
  result.first_tick = cmds.front().msg.tick;
  result.last_tick = cmds.back().msg.tick;
  result.period_s = cmds.front().msg.period_s;

  gait::Controller controller(robot, config);
  size_t teleop_next = 0, state_next = 0;
  std::map<size_t, std::vector<uint8_t>> replaced;  // event index -> recomputed bytes
  std::map<int64_t, std::vector<uint8_t>> status_by_tick;
  int64_t previous_tick = 0;

  // Joint states are fed once each; on the wall clock not always in log order (below).
  std::vector<bool> state_fed(states.size(), false);
  auto feed_state = [&](size_t i) {
    if (state_fed[i]) return;
    controller.OnJointState(states[i].msg);
    state_fed[i] = true;
    ++result.states_fed;
  };
  auto feed_states_until = [&](auto done) {
    for (; state_next < states.size() && !done(states[state_next]); ++state_next)
      feed_state(state_next);
  };
  const bool log_has_sim = std::any_of(states.begin(), states.end(), [](const auto& s) {
    return s.msg.source == joint_state_t::SOURCE_SIM;
  });
  const bool log_has_hw = std::any_of(states.begin(), states.end(), [](const auto& s) {
    return s.msg.source == joint_state_t::SOURCE_HARDWARE;
  });

  // Start-up. hexapod-gait publishes a gait status every tick, started or not, and joint
  // commands only once started. The statuses logged before the first command therefore
  // give its first tick and the unpublished ticks before it, in log order: those are
  // replayed (inputs fed as logged before each status). On the wall clock, teleop messages
  // logged before the controller was running are not fed: it never received them (a
  // lockstep controller may have been waiting for the simulator for any time, so there all
  // are fed). Without statuses, a start from the rest pose is inferred.
  const int64_t period_us = static_cast<int64_t>(std::llround(result.period_s * 1e6));
  bool startup_from_status = false;
  {
    std::vector<const Indexed<gait_status_t>*> before;
    for (const auto& st : statuses) {
      if (st.index > cmds.front().index) break;
      if (st.msg.tick >= cmds.front().msg.tick) continue;
      if (!before.empty() && st.msg.tick != before.back()->msg.tick + 1) before.clear();
      before.push_back(&st);
    }
    if (cmds.front().msg.state_tick < 0) {
      // On its own timer the controller ticks one period after it starts, so it was not
      // running (not subscribed) more than two periods before its first tick's output.
      int64_t first_output = events[cmds.front().index].log_utime;
      if (!before.empty()) first_output = events[before.front()->index].log_utime;
      const int64_t running_from = first_output - 2 * period_us;
      while (teleop_next < teleops.size() &&
             events[teleops[teleop_next].index].log_utime < running_from) {
        ++teleop_next;
        ++result.teleop_skipped;
      }
    }
    if (!before.empty() && before.back()->msg.tick + 1 == cmds.front().msg.tick) {
      startup_from_status = true;
      for (const Indexed<gait_status_t>* st : before) {
        while (teleop_next < teleops.size() && teleops[teleop_next].index < st->index) {
          controller.OnTeleop(teleops[teleop_next++].msg);
          ++result.teleop_fed;
        }
        feed_states_until([&](const Indexed<joint_state_t>& s) { return s.index > st->index; });
        controller.Tick(st->msg.tick, st->msg.utime, -1);
        ++result.startup_ticks;
      }
    }
  }

  for (size_t c = 0; c < cmds.size(); ++c) {
    const joint_cmd_t& logged = cmds[c].msg;
    if (c > 0 && logged.tick <= previous_tick) {
      result.problems.push_back("tick " + std::to_string(logged.tick) + " follows tick " +
                                std::to_string(previous_tick) +
                                ": not one controller run (restarted?); replay stops there");
      break;
    }
    // Teleop: everything up to the message the command names.
    if (logged.teleop_seq >= 0) {
      size_t found = teleops.size();
      for (size_t i = teleop_next; i < teleops.size(); ++i) {
        const teleop_cmd_t& t = teleops[i].msg;
        if (t.seq == logged.teleop_seq && t.sender == logged.teleop_sender &&
            t.utime == logged.teleop_utime) {
          found = i;
          break;
        }
      }
      if (found < teleops.size()) {
        for (; teleop_next <= found; ++teleop_next) {
          controller.OnTeleop(teleops[teleop_next].msg);
          ++result.teleop_fed;
        }
      } else {
        bool fed_before = false;
        for (size_t i = 0; i < teleop_next && !fed_before; ++i) {
          const teleop_cmd_t& t = teleops[i].msg;
          fed_before = t.seq == logged.teleop_seq && t.sender == logged.teleop_sender &&
                       t.utime == logged.teleop_utime;
        }
        if (!fed_before) {
          result.problems.push_back("tick " + std::to_string(logged.tick) + ": teleop seq " +
                                    std::to_string(logged.teleop_seq) + " from '" +
                                    logged.teleop_sender +
                                    "' named by the command is not in the log (lost?)");
        }
      }
    }
    // Joint states.
    if (logged.state_tick >= 0) {
      bool found = false;
      // The simulator's state of that tick (a hardware state may carry the same tick number).
      auto is_it = [&](size_t i) {
        return states[i].msg.tick == logged.state_tick &&
               states[i].msg.source == joint_state_t::SOURCE_SIM;
      };
      for (size_t i = state_next; i < states.size() && !found; ++i) found = is_it(i);
      while (found && state_next < states.size()) {
        const bool last = is_it(state_next);
        feed_state(state_next++);
        if (last) break;
      }
      if (!found) {
        result.problems.push_back("tick " + std::to_string(logged.tick) + ": joint state of tick " +
                                  std::to_string(logged.state_tick) +
                                  " named by the command is not in the log (lost?)");
      }
    } else {
      // Wall clock: the states the command says the controller had received (per source, by
      // seq), in log order; a state logged before the command but received by the controller
      // after its tick waits for the next one. Others (a bad source) go in log order. A
      // source's seq grows along the log, so once every source present has shown a state
      // beyond the command's, logged after the command, nothing later was received yet.
      bool sim_past = !log_has_sim, hw_past = !log_has_hw;
      for (size_t i = state_next; i < states.size(); ++i) {
        const joint_state_t& s = states[i].msg;
        const bool after = states[i].index > cmds[c].index;
        bool received = !after;
        if (s.source == joint_state_t::SOURCE_SIM) {
          received = s.seq <= logged.sim_state_seq;
          sim_past = sim_past || (after && !received);
        } else if (s.source == joint_state_t::SOURCE_HARDWARE) {
          received = s.seq <= logged.hw_state_seq;
          hw_past = hw_past || (after && !received);
        }
        if (received) feed_state(i);
        if (after && sim_past && hw_past) break;
      }
      while (state_next < states.size() && state_fed[state_next]) ++state_next;
    }
    // Start-up from rest, without statuses: the unpublished ticks of the start-up window.
    if (c == 0 && !startup_from_status && result.states_fed == 0) {
      for (int64_t t = logged.tick - config.startup_window_ticks; t < logged.tick; ++t) {
        controller.Tick(t, logged.utime, -1);
        ++result.startup_ticks;
      }
    }

    const joint_cmd_t recomputed = controller.Tick(logged.tick, logged.utime, logged.state_tick);
    previous_tick = logged.tick;
    ++result.compared;
    const std::vector<uint8_t> bytes = Encoded(recomputed);
    std::optional<Divergence> divergence;
    if (!controller.started()) {
      divergence = Divergence{logged.tick,
                              "",
                              -1,
                              "published",
                              "not started",
                              "tick " + std::to_string(logged.tick) +
                                  ": the recomputed controller has not started yet (start-up "
                                  "window or joint states differ)"};
    } else if (bytes != events[cmds[c].index].data) {
      divergence = Compare(logged, recomputed, options.tolerance_rad);
      if (!divergence && options.tolerance_rad == 0) {
        divergence = Divergence{
            logged.tick,
            "",
            -1,
            "",
            "",
            "tick " + std::to_string(logged.tick) + ": same field values but different bytes"};
      }
    }
    if (divergence) {
      ++result.diverged;
      if (!result.first) result.first = divergence;
    } else {
      ++result.identical;
    }
    if (!options.write_path.empty()) {
      replaced[cmds[c].index] = bytes;
      status_by_tick[logged.tick] = Encoded(controller.Status());
    }
  }

  if (!options.write_path.empty()) {
    lcm::LogFile out(options.write_path, "w");
    if (!out.good()) throw std::runtime_error("cannot write '" + options.write_path + "'");
    for (size_t i = 0; i < events.size(); ++i) {
      std::vector<uint8_t> data = events[i].data;
      if (auto it = replaced.find(i); it != replaced.end()) {
        data = it->second;
      } else if (events[i].channel == channels::kGaitStatus) {
        gait_status_t status;
        if (Decode(events[i], &status)) {
          if (auto s = status_by_tick.find(status.tick); s != status_by_tick.end())
            data = s->second;
        }
      }
      lcm::LogEvent ev{};
      ev.timestamp = events[i].log_utime;
      ev.channel = events[i].channel;
      ev.datalen = static_cast<int32_t>(data.size());
      ev.data = data.data();
      if (out.writeEvent(&ev) != 0) {
        throw std::runtime_error("error writing '" + options.write_path + "'");
      }
    }
  }
  return result;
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
  text += "\n";
  if (r.first) text += "first divergence: " + r.first->what + "\n";
  for (const std::string& p : r.problems) text += "problem: " + p + "\n";
  for (const std::string& p : r.read_issues) text += "damaged log: " + p + "\n";
  return text;
}

}  // namespace hexapod::logger
