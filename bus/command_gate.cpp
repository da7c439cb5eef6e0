#include "bus/command_gate.h"

#include "bus/bus_auth.h"

namespace hexapod::bus {

CommandGate::CommandGate(std::optional<AuthKey> key, int64_t takeover_after_us, std::string channel)
    : lock_(takeover_after_us), channel_(std::move(channel)) {
  if (key) verifier_.emplace(std::move(*key), kAuthWindowUs);
}

bool CommandGate::Admit(const joint_cmd_t& cmd, int64_t wall_us, int64_t monotonic_us) {
  // The signature first: a forged command must not take the lock.
  if (verifier_) {
    const AuthVerdict v =
        verifier_->Verify(cmd, channel_, std::to_string(cmd.controller_id), wall_us);
    if (v != AuthVerdict::kOk) {
      ++rejects_[std::string("auth_") + AuthVerdictName(v)];
      return false;
    }
  }
  switch (lock_.Accept(cmd.controller_id, monotonic_us)) {
    case ControllerLock::Offer::kHolder:
    case ControllerLock::Offer::kTookOver:
      ++admitted_;
      return true;
    case ControllerLock::Offer::kOther:
      ++rejects_["other_controller"];
      return false;
    case ControllerLock::Offer::kNoId:
      ++rejects_["no_controller_id"];
      return false;
  }
  return false;
}

int64_t CommandGate::reject_total() const {
  int64_t n = 0;
  for (const auto& [reason, count] : rejects_) n += count;
  return n;
}

}  // namespace hexapod::bus
