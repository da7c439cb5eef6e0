// The gait controller process's shell (gait_shell.h).
#include "gait_controller/gait_shell.h"

#include <algorithm>
#include <cmath>

#include "bus/channels.h"
#include "bus/lcm_shell.h"

namespace hexapod::gait {

GaitShell::GaitShell(lcm::LCM& lcm, ControllerLcm& controller, gait_config_t config, bool lockstep,
                     const bus::RobotChannels& channels, const bus::BusAuth& auth)
    : lcm_(lcm),
      controller_(controller),
      config_(std::move(config)),
      lockstep_(lockstep),
      teleop_channel_(channels(channels::kTeleop)),
      config_channel_(channels(channels::kGaitConfig)),
      cmd_channel_(channels(channels::kJointCmd)),
      status_channel_(channels(channels::kGaitStatus)) {
  config_every_ = std::max<int64_t>(1, std::llround(controller.config().core.control_rate_hz));
  if (auth.key) {
    signer_.emplace(*auth.key, bus::WallTimeMicros());
    verifier_.emplace(*auth.key, bus::kAuthWindowUs);
  }
}

void GaitShell::OnTeleop(const teleop_cmd_t& m) {
  if (verifier_) {
    const bus::AuthVerdict v =
        verifier_->Verify(m, teleop_channel_, m.sender, bus::WallTimeMicros());
    if (v != bus::AuthVerdict::kOk) {
      controller_.CountReject(std::string("teleop_auth_") + bus::AuthVerdictName(v));
      return;
    }
  }
  controller_.OnTeleop(m);
  teleop_utime_ = std::max(teleop_utime_, m.utime);
  teleop_answers_ = true;
  if (pending_) TickPending(pending_->since_us, false);
}

std::function<void(bus::DecodeStatus)> GaitShell::RejectAs(const char* what) {
  return [this, what](bus::DecodeStatus s) {
    controller_.CountReject(std::string(what) + "_" + bus::DecodeStatusName(s));
  };
}

void GaitShell::OnJointState(const joint_state_t& m, int64_t now_us) {
  if (!lockstep_) {
    controller_.OnJointState(m);
    return;
  }
  // Lockstep: each next simulator state triggers exactly one controller tick; a simulator
  // state out of sequence is not the simulator's.
  const bus::SimClock::Offer offer = sim_clock_.Accept(m.source, m.tick, m.utime);
  if (offer == bus::SimClock::Offer::kOutOfSequence) {
    controller_.CountReject("joint_state_out_of_sequence");
    return;
  }
  if (offer == bus::SimClock::Offer::kAdvanced && pending_) TickPending(now_us, true);
  controller_.OnJointState(m);
  if (offer == bus::SimClock::Offer::kAdvanced) {
    pending_ = PendingTick{m.utime, m.tick, now_us};
    TickPending(now_us, false);
  }
}

void GaitShell::Poll(int64_t now_us) {
  if (pending_) TickPending(now_us, false);
}

void GaitShell::TickPending(int64_t now_us, bool force) {
  // A teleop on the sim clock (its utime within 10 s of sim time) that fell behind.
  const int64_t behind = pending_->utime - teleop_utime_;
  const bool waiting = teleop_answers_ && teleop_utime_ != INT64_MIN && behind > kTeleopMaxLagUs &&
                       behind < 10000000;
  if (waiting && !force) {
    if (now_us - pending_->since_us < kTeleopWaitUs) return;
    teleop_answers_ = false;  // it stopped answering: tick without it until it speaks
  }
  const PendingTick t = *pending_;
  pending_.reset();
  Tick(t.utime, t.state_tick);
}

void GaitShell::Tick(int64_t utime, int64_t state_tick) {
  joint_cmd_t cmd = controller_.Tick(tick_++, utime, state_tick);
  if (cmd.tick % config_every_ == 0) {  // before the command, so a log has it first
    config_.utime = cmd.utime;
    config_.tick = cmd.tick;
    lcm_.publish(config_channel_, &config_);
  }
  if (controller_.started()) {
    if (signer_) signer_->Sign(&cmd, cmd_channel_, bus::WallTimeMicros());
    lcm_.publish(cmd_channel_, &cmd);
  }
  const gait_status_t status = controller_.Status();
  lcm_.publish(status_channel_, &status);
}

}  // namespace hexapod::gait
