#pragma once

// One publisher per channel that numbers its messages: seq = 0, 1, 2, ... in publication
// order, the numbering every subscriber's loss and staleness checks rely on. The one way a
// process's shell publishes a message type that has a `seq`.

#include <cstdint>
#include <lcm/lcm-cpp.hpp>
#include <string>

namespace hexapod::bus {

template <class T>
class NumberedPublisher {
 public:
  NumberedPublisher(lcm::LCM& lcm, std::string channel) : lcm_(lcm), channel_(std::move(channel)) {}

  /// Sets msg.seq to the next number and publishes it.
  void Publish(T msg) {
    Publish(std::move(msg), [](T*, const std::string&) {});
  }
  /// The same, calling finish(&msg, channel) after numbering and before sending: the place
  /// to sign (bus/auth.h), since a signature covers the sequence number.
  template <class Finish>
  void Publish(T msg, Finish&& finish) {
    msg.seq = next_seq_++;
    finish(&msg, channel_);
    if (lcm_.publish(channel_, &msg) != 0) ++errors_;
  }
  const std::string& channel() const { return channel_; }
  int64_t published() const { return next_seq_; }
  int64_t errors() const { return errors_; }  // publish calls LCM refused

 private:
  lcm::LCM& lcm_;
  std::string channel_;
  int64_t next_seq_ = 0;
  int64_t errors_ = 0;
};

}  // namespace hexapod::bus
