#include "teleop/teleop_clock.h"

#include <time.h>

#include <cerrno>
#include <cmath>

#include "bus/channels.h"
#include "bus/lcm_shell.h"

namespace hexapod::teleop {

WallClock::WallClock(std::function<bool()> stop)
    : stop_(std::move(stop)), t0_us_(bus::MonotonicMicros()) {}

bool WallClock::Start() {
  t0_us_ = bus::MonotonicMicros();
  return !stop_();
}

double WallClock::Now() const { return (bus::MonotonicMicros() - t0_us_) / 1e6; }

int64_t WallClock::Utime() const { return bus::WallTimeMicros(); }

bool WallClock::WaitUntil(double t_s) {
  // Absolute, so that sleeps do not accumulate error.
  const int64_t target_us = t0_us_ + static_cast<int64_t>(std::ceil(t_s * 1e6));
  const timespec ts{static_cast<time_t>(target_us / 1000000),
                    static_cast<long>(target_us % 1000000) * 1000};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR && !stop_()) {
  }
  return !stop_();
}

SimTimeClock::SimTimeClock(lcm::LCM& lcm, const std::string& joint_state_channel,
                           std::function<bool()> stop, std::function<void(std::string)> log)
    : lcm_(lcm),
      stop_(std::move(stop)),
      log_(std::move(log)),
      states_(lcm, joint_state_channel, [this](const joint_state_t& m) { OnState(m); }) {}

void SimTimeClock::OnState(const joint_state_t& m) {
  switch (clock_.Accept(m.source, m.tick, m.utime)) {
    case bus::SimClock::Offer::kAdvanced:
      ++followed_;
      break;
    case bus::SimClock::Offer::kRepeat:
      break;
    case bus::SimClock::Offer::kNotSim:
      ++not_sim_;
      break;
    case bus::SimClock::Offer::kOutOfSequence:
      ++out_of_sequence_;
      break;
  }
}

bool SimTimeClock::Start() {
  int64_t waited_ms = 0;
  while (!clock_.started() && !stop_()) {
    if (!bus::HandleFor(lcm_, 100) && (waited_ms += 100) == 2000)
      log_("waiting for the simulator's clock...");
  }
  return !stop_();
}

bool SimTimeClock::WaitUntil(double t_s) {
  while (Now() < t_s && !stop_()) bus::HandleFor(lcm_, 100);
  return !stop_();
}

std::string SimTimeClock::IgnoredSummary() const {
  const int64_t bad = states_.undecodable();
  if (not_sim_ + out_of_sequence_ + bad == 0) return "";
  return std::to_string(not_sim_) + " not from the simulator, " + std::to_string(out_of_sequence_) +
         " out of sequence, " + std::to_string(bad) + " malformed";
}

}  // namespace hexapod::teleop
