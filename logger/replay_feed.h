#pragma once

// Replay's feed rules: which logged inputs the controller gets before each logged joint
// command, so that it sees what the recorded controller saw (logger/replay.h says why each
// rule holds). Pure: the controller is the core, the log is in memory.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bus/auth.h"
#include "gait_controller/controller_lcm.h"
#include "logger/replay_input.h"

namespace hexapod::logger {

struct FeedCounts {
  int64_t teleop_fed = 0;
  int64_t states_fed = 0;
  int64_t imu_fed = 0;
  int64_t startup_ticks = 0;
  int64_t teleop_skipped = 0;  // logged before the controller was running: never received
  int64_t teleop_refused = 0;  // failed the signature check the recorded controller made
};

class ReplayFeeder {
 public:
  /// `controller` is fed and ticked through start-up; events and input are the log's. With
  /// `verifier` (a log recorded with signatures required), teleop is checked in feed order as
  /// the recorded controller's shell did, at the logged receive time; refusals are counted
  /// as its rejects.
  ReplayFeeder(const std::vector<LoggedEvent>& events, const ReplayInput& input,
               gait::ControllerLcm* controller, std::optional<bus::Verifier> verifier = {});

  /// The ticks before the first published command (from the logged statuses), with the
  /// inputs logged before each; on the wall clock, teleop logged before the controller ran
  /// is skipped.
  void StartUp();
  /// Feeds the inputs of command c (teleop up to the one it names; the joint states it
  /// names). Returns the inputs it names that are not in the log.
  std::vector<std::string> FeedFor(size_t c);
  /// Without statuses in the log and no joint state before the first command: the controller
  /// started from rest after its start-up window; replays those unpublished ticks.
  void StartFromRestIfNeeded(size_t c, int startup_window_ticks);

  const FeedCounts& counts() const { return counts_; }

 private:
  void FeedState(size_t i);
  void FeedTeleop(size_t i);
  std::string FeedTeleopFor(const joint_cmd_t& logged);
  std::string FeedLockstepStateFor(const joint_cmd_t& logged);
  void FeedWallClockStatesFor(size_t c);
  std::string FeedImuFor(const joint_cmd_t& logged);

  const std::vector<LoggedEvent>& events_;
  const ReplayInput& in_;
  gait::ControllerLcm* controller_;
  std::optional<bus::Verifier> verifier_;
  size_t teleop_next_ = 0;
  size_t state_next_ = 0;
  size_t imu_next_ = 0;
  int64_t imu_named_ = -1;       // the last IMU seq a command named that was fed (or reported)
  std::vector<bool> state_fed_;  // joint states are fed once each
  bool log_has_sim_ = false, log_has_hw_ = false;
  bool startup_from_status_ = false;
  FeedCounts counts_;
};

}  // namespace hexapod::logger
