#pragma once

// The one rule by which a backend (the simulator, the servo driver) follows one controller at
// a time: the first controller heard holds the lock; another one's commands are refused and
// counted until the holder has been silent for `takeover_after_us`, when the newcomer takes
// over (a controller restarted by the launcher). With two controllers running, the backend
// follows exactly one, with no alternation. Pure: the shell passes each command's controller
// id and its monotonic receive time.

#include <cstdint>

namespace hexapod::bus {

class ControllerLock {
 public:
  /// The default silence before another controller may take over, microseconds.
  static constexpr int64_t kDefaultTakeoverAfterUs = 500'000;

  enum class Offer {
    kHolder,    // from the holder (or the first controller heard): follow it
    kTookOver,  // a new controller, after the holder fell silent: follow it from now on
    kOther,     // another controller while the holder is alive: refuse
    kNoId,      // controller id 0: refuse (not a controller's command)
  };

  explicit ControllerLock(int64_t takeover_after_us = kDefaultTakeoverAfterUs)
      : takeover_after_us_(takeover_after_us) {}

  Offer Accept(int64_t controller_id, int64_t now_us) {
    if (controller_id == 0) return Offer::kNoId;
    if (holder_ == 0 || controller_id == holder_) {
      holder_ = controller_id;
      last_heard_us_ = now_us;
      return Offer::kHolder;
    }
    if (now_us - last_heard_us_ <= takeover_after_us_) return Offer::kOther;
    holder_ = controller_id;
    last_heard_us_ = now_us;
    ++takeovers_;
    return Offer::kTookOver;
  }

  int64_t holder() const { return holder_; }  // 0: none yet
  int64_t takeovers() const { return takeovers_; }

 private:
  int64_t takeover_after_us_;
  int64_t holder_ = 0;
  int64_t last_heard_us_ = 0;
  int64_t takeovers_ = 0;
};

}  // namespace hexapod::bus
