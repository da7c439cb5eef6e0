#pragma once

// The one rule for following the simulator's clock (docs/time.md): the lockstep controller
// ticks on it and a sim-clock teleop plays its script on it. The simulator publishes one
// HEXAPOD_JOINT_STATE (source SIM) per control period, tick n + 1 after tick n, each stamped
// with its sim time. A follower advances on the next state only. A state that is not the
// next one (a repeat, a forgery, a state of another simulator on the bus) is ignored; a
// restarted simulator is followed once kResyncStates of its states have each been the next
// of the one before. Pure: the shell hands it each state's source, tick and utime.

#include <cstdint>

#include "bus/int_arith.h"
#include "hexapod/joint_state_t.hpp"

namespace hexapod::bus {

class SimClock {
 public:
  enum class Offer {
    kAdvanced,       // the clock moved to this state (also the first state, and a resync)
    kRepeat,         // the state the clock is at, again
    kNotSim,         // not from a simulator (source HARDWARE or unknown)
    kOutOfSequence,  // not the next state: ignored
  };
  /// Two states are consecutive when the tick grows by 1 to kMaxTickGap (a state or a few
  /// lost on the bus) and the time by more than 0 and at most kMaxAdvanceUs.
  static constexpr int64_t kMaxTickGap = 5;
  static constexpr int64_t kMaxAdvanceUs = 1'000'000;
  static constexpr int kResyncStates = 3;

  Offer Accept(int8_t source, int64_t tick, int64_t utime) {
    if (source != joint_state_t::SOURCE_SIM) return Offer::kNotSim;
    if (!started_) {
      started_ = true;
      start_utime_ = utime;
      MoveTo(tick, utime);
      return Offer::kAdvanced;
    }
    if (Follows(tick_, utime_, tick, utime)) {
      MoveTo(tick, utime);
      return Offer::kAdvanced;
    }
    if (tick == tick_ && utime == utime_) return Offer::kRepeat;
    // A run of states that follow each other, but not this clock: a restarted simulator.
    run_ = (run_ > 0 && Follows(run_tick_, run_utime_, tick, utime)) ? run_ + 1 : 1;
    run_tick_ = tick;
    run_utime_ = utime;
    if (run_ < kResyncStates) return Offer::kOutOfSequence;
    start_utime_ = SaturatingSub(utime, utime_ - start_utime_);  // elapsed time goes on
    ++resyncs_;
    MoveTo(tick, utime);
    return Offer::kAdvanced;
  }

  bool started() const { return started_; }
  int64_t tick() const { return tick_; }
  int64_t now_utime() const { return utime_; }
  int64_t resyncs() const { return resyncs_; }
  /// Seconds since the first state, resyncs not counted (script time). Divided (not
  /// multiplied by 1e-6) so that it is the double nearest the exact time: a script step at
  /// "0.25" is in force from the state 250000 us after the first, not after.
  double ElapsedS() const { return started_ ? (utime_ - start_utime_) / 1e6 : 0.0; }
  /// The sim utime of elapsed time t_s on the current timeline.
  int64_t UtimeAt(double t_s) const { return start_utime_ + static_cast<int64_t>(t_s * 1e6); }

 private:
  static bool Follows(int64_t tick0, int64_t utime0, int64_t tick, int64_t utime) {
    return tick > tick0 && Distance(tick0, tick) <= kMaxTickGap && utime > utime0 &&
           Distance(utime0, utime) <= kMaxAdvanceUs;
  }
  void MoveTo(int64_t tick, int64_t utime) {
    tick_ = tick;
    utime_ = utime;
    run_ = 0;
  }

  bool started_ = false;
  int64_t start_utime_ = 0;
  int64_t tick_ = 0;
  int64_t utime_ = 0;
  int run_ = 0;  // consecutive out-of-sequence states that follow each other
  int64_t run_tick_ = 0;
  int64_t run_utime_ = 0;
  int64_t resyncs_ = 0;
};

}  // namespace hexapod::bus
