#pragma once

// The clocks a teleop runner plays by: the wall clock, or the simulator's time as it arrives
// on HEXAPOD_JOINT_STATE (--sim-clock). Shell code: they read clocks and handle LCM.
//
// Time zero is the first message: a runner calls Start() just before publishing it, so that
// script time and the messages' utime agree from the first message on.

#include <cstdint>
#include <functional>
#include <lcm/lcm-cpp.hpp>
#include <string>

#include "bus/inbox.h"
#include "bus/sim_clock.h"
#include "hexapod/joint_state_t.hpp"

namespace hexapod::teleop {

class TeleopClock {
 public:
  virtual ~TeleopClock() = default;
  /// Waits for time zero; false when the run must stop instead.
  virtual bool Start() = 0;
  /// Seconds since time zero.
  virtual double Now() const = 0;
  /// The utime to stamp on a message published now, microseconds.
  virtual int64_t Utime() const = 0;
  /// Waits until Now() >= t_s; false when the run must stop instead.
  virtual bool WaitUntil(double t_s) = 0;
};

/// The monotonic clock for time, the wall clock for utime.
class WallClock : public TeleopClock {
 public:
  explicit WallClock(std::function<bool()> stop);
  bool Start() override;
  double Now() const override;
  int64_t Utime() const override;
  bool WaitUntil(double t_s) override;

 private:
  std::function<bool()> stop_;
  int64_t t0_us_;
};

/// The simulator's time (bus::SimClock): Now() is the time of the latest simulator state
/// since the first one, Utime() its utime.
class SimTimeClock : public TeleopClock {
 public:
  /// Follows the simulator's joint states on `joint_state_channel`.
  SimTimeClock(lcm::LCM& lcm, const std::string& joint_state_channel, std::function<bool()> stop,
               std::function<void(std::string)> log);
  bool Start() override;
  double Now() const override { return clock_.ElapsedS(); }
  int64_t Utime() const override { return clock_.now_utime(); }
  bool WaitUntil(double t_s) override;
  /// What it ignored, for the log at exit: "" when nothing.
  std::string IgnoredSummary() const;
  int64_t followed() const { return followed_; }

 private:
  void OnState(const joint_state_t& m);

  lcm::LCM& lcm_;
  std::function<bool()> stop_;
  std::function<void(std::string)> log_;
  bus::SimClock clock_;
  bus::Inbox<joint_state_t> states_;
  int64_t followed_ = 0, not_sim_ = 0, out_of_sequence_ = 0;
};

}  // namespace hexapod::teleop
