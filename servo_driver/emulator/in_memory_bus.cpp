#include "servo_driver/emulator/in_memory_bus.h"

namespace hexapod::servo::emu {

bool InMemoryBus::Open(std::string* error) {
  if (unplugged_) {
    last_error_ = "emulated port unplugged";
    if (error) *error = last_error_;
    return false;
  }
  open_ = true;
  servos_->ResetLine();
  return true;
}

void InMemoryBus::AdvanceWire(size_t bytes) {
  if (wire_baud_ > 0) *now_us_ += static_cast<int64_t>(bytes * 10 * 1000000LL / wire_baud_);
}

bool InMemoryBus::Exchange(std::span<const uint8_t> request, dxl::Bytes* reply) {
  if (!open_ || unplugged_) {
    open_ = false;
    last_error_ = "emulated port unplugged";
    return false;
  }
  bytes_sent_ += static_cast<int64_t>(request.size());
  AdvanceWire(request.size());
  *reply = servos_->Receive(request, *now_us_);
  bytes_received_ += static_cast<int64_t>(reply->size());
  return true;
}

IoStatus InMemoryBus::Send(std::span<const uint8_t> request) {
  dxl::Bytes reply;
  return Exchange(request, &reply) ? IoStatus::kOk : IoStatus::kPortLost;
}

IoStatus InMemoryBus::Transact(std::span<const uint8_t> request, int64_t timeout_us,
                               const ByteSink& sink) {
  dxl::Bytes reply;
  if (!Exchange(request, &reply)) return IoStatus::kPortLost;
  AdvanceWire(reply.size());
  if (!reply.empty() && sink(reply)) return IoStatus::kOk;
  // Nothing more will come: the wait is the whole timeout.
  if (wire_baud_ > 0) *now_us_ += timeout_us;
  return IoStatus::kTimeout;
}

}  // namespace hexapod::servo::emu
