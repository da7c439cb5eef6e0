#pragma once

// Replay's comparison of a logged joint command with the recomputed one: the first field
// that differs, named and explained. Pure.

#include <optional>
#include <string>

#include "hexapod/joint_cmd_t.hpp"

namespace hexapod::logger {

struct Divergence {
  int64_t tick = -1;
  std::string field;   // e.g. "position_leg3_knee" or "teleop_seq" ("" when the event is unusable)
  int joint = -1;      // 0..17 when the field is a joint position
  std::string logged;  // value as text
  std::string recomputed;
  std::string what;  // one line, human-readable
};

/// The first field that differs (nullopt: none beyond `tolerance_rad`, which applies to joint
/// positions only; 0 = exact). With tolerance 0 the caller has already seen the bytes differ.
std::optional<Divergence> Compare(const joint_cmd_t& logged, const joint_cmd_t& recomputed,
                                  double tolerance_rad);

/// The shortest text that reads back to `v`.
std::string Text(double v);

}  // namespace hexapod::logger
