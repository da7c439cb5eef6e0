#pragma once

// The gait controller process's shell: hands each message to the controller (teleop verified
// first when commands are signed), ticks it once per period or, in lockstep, once per next
// simulator state, and publishes the command (signed with a key), the status and the
// settings. Owns no clock or socket: gait_main.cpp gives it the LCM handle and the times.
//
// In lockstep a tick waits, at most kTeleopWaitUs of wall time, when a teleop that follows
// the simulator's clock (hexapod-teleop --sim-clock: its utime is sim time) has fallen more
// than kTeleopMaxLagUs of sim time behind the state: a run as fast as the CPU allows then
// does not outrun a teleop starved of CPU, which the deadman (counted in ticks) would take
// for a lost link. A teleop that stops answering is waited for once, then not until it
// speaks again; a wall-clock teleop (a gamepad) is never waited for.

#include <cstdint>
#include <functional>
#include <lcm/lcm-cpp.hpp>
#include <optional>
#include <string>

#include "bus/auth.h"
#include "bus/bus_auth.h"
#include "bus/inbox.h"
#include "bus/robot_channels.h"
#include "bus/sim_clock.h"
#include "gait_controller/controller_lcm.h"
#include "hexapod/gait_config_t.hpp"

namespace hexapod::gait {

class GaitShell {
 public:
  GaitShell(lcm::LCM& lcm, ControllerLcm& controller, gait_config_t config, bool lockstep,
            const bus::RobotChannels& channels, const bus::BusAuth& auth);

  static constexpr int64_t kTeleopWaitUs = 50000;     // wall time
  static constexpr int64_t kTeleopMaxLagUs = 100000;  // sim time: 5 ticks at 50 Hz

  /// A teleop command: verified when signatures are required, then to the controller.
  void OnTeleop(const teleop_cmd_t& m);
  /// A joint state, received at `now_us` (monotonic); in lockstep the next simulator state
  /// also ticks the controller, once a lagging teleop has caught up.
  void OnJointState(const joint_state_t& m, int64_t now_us = 0);
  /// Lockstep: ticks a state whose teleop wait ran out by `now_us` (monotonic).
  void Poll(int64_t now_us);
  /// Lockstep: a state is waiting for its tick.
  bool tick_pending() const { return pending_.has_value(); }
  /// Undecodable messages are counted by the controller, per channel and reason.
  std::function<void(bus::DecodeStatus)> RejectAs(const char* what);
  /// One control tick at `utime`: publishes the settings (once a second), the command, the status.
  void Tick(int64_t utime, int64_t state_tick = -1);

  int64_t ticks() const { return tick_; }

 private:
  lcm::LCM& lcm_;
  ControllerLcm& controller_;
  gait_config_t config_;  // utime and tick set at each publication
  bool lockstep_;
  int64_t config_every_;  // ticks: once a second
  int64_t tick_ = 0;
  bus::SimClock sim_clock_;  // lockstep only
  struct PendingTick {
    int64_t utime, state_tick, since_us;
  };
  std::optional<PendingTick> pending_;  // lockstep: a state waiting for the teleop
  int64_t teleop_utime_ = INT64_MIN;    // latest verified teleop's utime
  bool teleop_answers_ = true;          // false after a wait ran out, until it speaks
  void TickPending(int64_t now_us, bool force);
  // This robot's channel names, spelled once at start-up (bus/robot_channels.h).
  const std::string teleop_channel_, config_channel_, cmd_channel_, status_channel_;
  std::optional<bus::Signer> signer_;
  std::optional<bus::Verifier> verifier_;
};

}  // namespace hexapod::gait
