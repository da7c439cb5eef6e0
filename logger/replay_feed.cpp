#include "logger/replay_feed.h"

#include <algorithm>
#include <cmath>

#include "bus/int_arith.h"

namespace hexapod::logger {

ReplayFeeder::ReplayFeeder(const std::vector<LoggedEvent>& events, const ReplayInput& input,
                           gait::ControllerLcm* controller, std::optional<bus::Verifier> verifier)
    : events_(events),
      in_(input),
      controller_(controller),
      verifier_(std::move(verifier)),
      state_fed_(input.states.size()) {
  for (const auto& s : in_.states) {
    log_has_sim_ |= s.msg.source == joint_state_t::SOURCE_SIM;
    log_has_hw_ |= s.msg.source == joint_state_t::SOURCE_HARDWARE;
  }
}

void ReplayFeeder::FeedState(size_t i) {
  if (state_fed_[i]) return;
  controller_->OnJointState(in_.states[i].msg);
  state_fed_[i] = true;
  ++counts_.states_fed;
}

void ReplayFeeder::FeedTeleop(size_t i) {
  const Indexed<teleop_cmd_t>& t = in_.teleops[i];
  if (verifier_) {
    const LoggedEvent& ev = events_[t.index];
    const bus::AuthVerdict v = verifier_->Verify(t.msg, ev.channel, t.msg.sender, ev.log_utime);
    if (v != bus::AuthVerdict::kOk) {
      controller_->CountReject(std::string("teleop_auth_") + bus::AuthVerdictName(v));
      ++counts_.teleop_refused;
      return;
    }
  }
  controller_->OnTeleop(t.msg);
  ++counts_.teleop_fed;
}

void ReplayFeeder::StartUp() {
  // hexapod-gait publishes a gait status every tick, started or not, and joint commands only
  // once started. The statuses logged before the first command therefore give its first tick
  // and the unpublished ticks before it, in log order: those are replayed (inputs fed as
  // logged before each). On the wall clock, teleop messages logged before the controller was
  // running are not fed: it never received them (a lockstep controller may have been waiting
  // for the simulator for any time, so there all are fed). Without statuses, a start from the
  // rest pose is inferred (StartFromRestIfNeeded).
  const Indexed<joint_cmd_t>& first = in_.cmds.front();
  std::vector<const Indexed<StatusStamp>*> before;
  for (const auto& st : in_.statuses) {
    if (st.index > first.index) break;
    if (st.msg.tick >= first.msg.tick) continue;
    if (!before.empty() && st.msg.tick != before.back()->msg.tick + 1) before.clear();
    before.push_back(&st);
  }
  if (first.msg.state_tick < 0) {
    // On its own timer the controller ticks one period after it starts, so it was not
    // running (not subscribed) more than two periods before its first tick's output.
    const int64_t period_us = std::llround(first.msg.period_s * 1e6);
    int64_t first_output = events_[first.index].log_utime;
    if (!before.empty()) first_output = events_[before.front()->index].log_utime;
    const int64_t running_from = first_output - 2 * period_us;
    while (teleop_next_ < in_.teleops.size() &&
           events_[in_.teleops[teleop_next_].index].log_utime < running_from) {
      ++teleop_next_;
      ++counts_.teleop_skipped;
    }
  }
  if (before.empty() || before.back()->msg.tick + 1 != first.msg.tick) return;
  startup_from_status_ = true;
  for (const Indexed<StatusStamp>* st : before) {
    while (teleop_next_ < in_.teleops.size() && in_.teleops[teleop_next_].index < st->index) {
      FeedTeleop(teleop_next_++);
    }
    for (; state_next_ < in_.states.size() && in_.states[state_next_].index <= st->index;
         ++state_next_)
      FeedState(state_next_);
    controller_->Tick(st->msg.tick, st->msg.utime, -1);
    ++counts_.startup_ticks;
  }
}

std::string ReplayFeeder::FeedTeleopFor(const joint_cmd_t& logged) {
  // Everything up to the message the command names.
  if (logged.teleop_seq < 0) return "";
  auto named = [&](const teleop_cmd_t& t) {
    return t.seq == logged.teleop_seq && t.sender == logged.teleop_sender &&
           t.utime == logged.teleop_utime;
  };
  for (size_t i = teleop_next_; i < in_.teleops.size(); ++i) {
    if (!named(in_.teleops[i].msg)) continue;
    for (; teleop_next_ <= i; ++teleop_next_) {
      FeedTeleop(teleop_next_);
    }
    return "";
  }
  for (size_t i = 0; i < teleop_next_; ++i) {
    if (named(in_.teleops[i].msg)) return "";  // fed for an earlier command
  }
  return "tick " + std::to_string(logged.tick) + ": teleop seq " +
         std::to_string(logged.teleop_seq) + " from '" + logged.teleop_sender +
         "' named by the command is not in the log (lost?)";
}

std::string ReplayFeeder::FeedLockstepStateFor(const joint_cmd_t& logged) {
  // Everything up to the simulator's state of that tick (a hardware state may carry the same
  // tick number).
  auto is_it = [&](size_t i) {
    return in_.states[i].msg.tick == logged.state_tick &&
           in_.states[i].msg.source == joint_state_t::SOURCE_SIM;
  };
  bool found = false;
  for (size_t i = state_next_; i < in_.states.size() && !found; ++i) found = is_it(i);
  if (!found) {
    return "tick " + std::to_string(logged.tick) + ": joint state of tick " +
           std::to_string(logged.state_tick) + " named by the command is not in the log (lost?)";
  }
  while (state_next_ < in_.states.size()) {
    const bool last = is_it(state_next_);
    FeedState(state_next_++);
    if (last) break;
  }
  return "";
}

void ReplayFeeder::FeedWallClockStatesFor(size_t c) {
  // The states the command says the controller had received (per source, by seq), in log
  // order; a state logged before the command but received by the controller after its tick
  // waits for the next one. Others (a bad source) go in log order. A source's seq grows
  // along the log, so once every source present has shown a state beyond the command's,
  // logged after the command, nothing later was received yet.
  const joint_cmd_t& logged = in_.cmds[c].msg;
  bool sim_past = !log_has_sim_, hw_past = !log_has_hw_;
  for (size_t i = state_next_; i < in_.states.size(); ++i) {
    const joint_state_t& s = in_.states[i].msg;
    const bool after = in_.states[i].index > in_.cmds[c].index;
    bool received = !after;
    if (s.source == joint_state_t::SOURCE_SIM) {
      received = s.seq <= logged.sim_state_seq;
      sim_past = sim_past || (after && !received);
    } else if (s.source == joint_state_t::SOURCE_HARDWARE) {
      received = s.seq <= logged.hw_state_seq;
      hw_past = hw_past || (after && !received);
    }
    if (received) FeedState(i);
    if (after && sim_past && hw_past) break;
  }
  while (state_next_ < in_.states.size() && state_fed_[state_next_]) ++state_next_;
}

std::string ReplayFeeder::FeedImuFor(const joint_cmd_t& logged) {
  // The IMU samples up to the one the command names (one source: its seq grows along the log).
  bool named = false;
  while (imu_next_ < in_.imus.size() && in_.imus[imu_next_].msg.seq <= logged.imu_seq) {
    named = in_.imus[imu_next_].msg.seq == logged.imu_seq;
    controller_->OnImu(in_.imus[imu_next_++].msg);
    ++counts_.imu_fed;
  }
  if (logged.imu_seq < 0 || imu_named_ == logged.imu_seq) return "";
  imu_named_ = logged.imu_seq;  // reported once
  if (named) return "";
  return "tick " + std::to_string(logged.tick) + ": IMU sample seq " +
         std::to_string(logged.imu_seq) + " named by the command is not in the log (lost?)";
}

std::vector<std::string> ReplayFeeder::FeedFor(size_t c) {
  std::vector<std::string> missing;
  const joint_cmd_t& logged = in_.cmds[c].msg;
  if (std::string m = FeedTeleopFor(logged); !m.empty()) missing.push_back(m);
  if (logged.state_tick >= 0) {
    if (std::string m = FeedLockstepStateFor(logged); !m.empty()) missing.push_back(m);
  } else {
    FeedWallClockStatesFor(c);
  }
  if (std::string m = FeedImuFor(logged); !m.empty()) missing.push_back(m);
  return missing;
}

void ReplayFeeder::StartFromRestIfNeeded(size_t c, int startup_window_ticks) {
  if (c != 0 || startup_from_status_ || counts_.states_fed > 0) return;
  const joint_cmd_t& logged = in_.cmds[c].msg;
  for (int64_t t = bus::SaturatingSub(logged.tick, startup_window_ticks); t < logged.tick; ++t) {
    controller_->Tick(t, logged.utime, -1);
    ++counts_.startup_ticks;
  }
}

}  // namespace hexapod::logger
