#pragma once

// The signing setting of a process from its flags: the key to sign and verify with, or none.

#include <optional>
#include <stdexcept>

#include "bus/auth.h"
#include "bus/flags.h"

namespace hexapod::bus {

struct BusAuth {
  std::optional<AuthKey> key;  // set when signing and verifying
  bool required() const { return key.has_value(); }
  int64_t key_id() const { return key ? key->id() : 0; }
};

/// --key and --auth resolved: with a key (and --auth not off) commands are signed and
/// verified; --auth required without a key is an error, not a silent "off". Throws
/// std::runtime_error with the reason.
inline BusAuth ResolveAuth(const BusFlags& f) {
  BusAuth a;
  if (f.auth == "off") return a;
  if (f.key_path.empty()) {
    if (f.auth == "required")
      throw std::runtime_error("--auth required needs a key: give --key FILE (hexapod-key new)");
    return a;
  }
  a.key = AuthKey::Load(f.key_path);
  return a;
}

}  // namespace hexapod::bus
