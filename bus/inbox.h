#pragma once

// One typed inbox per channel: subscribes, decodes every message without trusting it
// (bus/decode.h), counts what does not decode per reason, and hands each good message to a
// handler. The one way a process's shell receives a message type.
//
//   bus::Inbox<joint_cmd_t> commands(lcm, channels::kJointCmd,
//                                    [&](const joint_cmd_t& m) { driver.OnCommand(m); });
//   ...
//   commands.undecodable()  // messages that did not decode, all reasons

#include <array>
#include <cstdint>
#include <functional>
#include <lcm/lcm-cpp.hpp>
#include <string>

#include "bus/decode.h"

namespace hexapod::bus {

/// Messages that did not decode, per DecodeStatus (kOk's entry stays 0).
struct DecodeCounts {
  std::array<int64_t, 4> by_status{};
  int64_t total() const { return by_status[1] + by_status[2] + by_status[3]; }
  int64_t of(DecodeStatus s) const { return by_status[static_cast<int>(s)]; }
};

template <class T>
class Inbox {
 public:
  using Handler = std::function<void(const T&)>;
  /// Called for each message that did not decode, with the reason (optional).
  using RejectHandler = std::function<void(DecodeStatus)>;

  Inbox(lcm::LCM& lcm, const std::string& channel, Handler on_message,
        RejectHandler on_reject = nullptr)
      : lcm_(lcm), on_message_(std::move(on_message)), on_reject_(std::move(on_reject)) {
    // A plain function, not a member: UBSan's vptr check rejects LCM's member dispatch.
    subscription_ = lcm_.subscribeFunction(channel, &Inbox::Dispatch, this);
  }
  ~Inbox() { lcm_.unsubscribe(subscription_); }
  Inbox(const Inbox&) = delete;
  Inbox& operator=(const Inbox&) = delete;

  int64_t received() const { return received_; }  // decoded and handed on
  const DecodeCounts& rejected() const { return rejected_; }
  int64_t undecodable() const { return rejected_.total(); }

 private:
  static void Dispatch(const lcm::ReceiveBuffer* rbuf, const std::string&, Inbox* self) {
    T msg;
    const DecodeStatus status = rbuf == nullptr ? DecodeStatus::kMalformed
                                                : DecodeMessage(rbuf->data, rbuf->data_size, &msg);
    if (status != DecodeStatus::kOk) {
      ++self->rejected_.by_status[static_cast<int>(status)];
      if (self->on_reject_) self->on_reject_(status);
      return;
    }
    ++self->received_;
    self->on_message_(msg);
  }

  lcm::LCM& lcm_;
  Handler on_message_;
  RejectHandler on_reject_;
  lcm::Subscription* subscription_ = nullptr;
  int64_t received_ = 0;
  DecodeCounts rejected_;
};

}  // namespace hexapod::bus
