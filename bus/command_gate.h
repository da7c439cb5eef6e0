#pragma once

// What a backend (the simulator, the servo driver) does with each joint command before its
// core sees it: with a key, verify the signature (bus/auth.h); then follow one controller at
// a time (bus/controller_lock.h). Every refusal is counted by reason, with the decode
// failures the shell reports, so that the backend's status names them all. Pure: the shell
// passes the wall time (for the signature's window) and the monotonic time (for the lock).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bus/auth.h"
#include "bus/controller_lock.h"
#include "hexapod/joint_cmd_t.hpp"

namespace hexapod::bus {

class CommandGate {
 public:
  /// `key`: verify with it (signatures required); none: take unsigned commands.
  CommandGate(std::optional<AuthKey> key, int64_t takeover_after_us, std::string channel);

  /// True when `cmd` may go on to the core. A refusal is counted under one of
  /// "auth_<verdict>" (bus/auth.h), "other_controller" or "no_controller_id".
  bool Admit(const joint_cmd_t& cmd, int64_t wall_us, int64_t monotonic_us);
  /// Counts a refusal the shell made (a message that did not decode: "undecodable_<why>").
  void CountReject(const std::string& reason) { ++rejects_[reason]; }

  const std::map<std::string, int64_t>& rejects() const { return rejects_; }
  int64_t reject_total() const;
  int64_t admitted() const { return admitted_; }
  int64_t holder() const { return lock_.holder(); }  // the controller followed, 0 none yet
  int64_t takeovers() const { return lock_.takeovers(); }
  bool signatures_required() const { return verifier_.has_value(); }

 private:
  std::optional<Verifier> verifier_;
  ControllerLock lock_;
  std::string channel_;
  std::map<std::string, int64_t> rejects_;
  int64_t admitted_ = 0;
};

/// Fills a status message's controller_id, controller_takeovers and reject lists (by
/// reason) from the gate and from `core_rejects`, the core's own refusals (zeros left out).
template <class Status>
void ReportGate(const CommandGate& gate, const std::map<std::string, int64_t>& core_rejects,
                Status* status) {
  status->controller_id = gate.holder();
  status->controller_takeovers = gate.takeovers();
  std::map<std::string, int64_t> all = gate.rejects();
  for (const auto& [reason, count] : core_rejects) {
    if (count != 0) all[reason] += count;
  }
  status->reject_reason.clear();
  status->reject_count.clear();
  for (const auto& [reason, count] : all) {
    status->reject_reason.push_back(reason);
    status->reject_count.push_back(count);
  }
  status->num_rejects = static_cast<int32_t>(all.size());
}

}  // namespace hexapod::bus
