#pragma once

// What the controller is doing, in words, from its status: for the progress line and the
// keyboard teleop's status line. Pure.

#include <string>

#include "bus/enum_names.h"
#include "hexapod/gait_status_t.hpp"

namespace hexapod::bus {

/// e.g. "standing, walking (pair gait, phase 2 of 3), waiting for touch-down",
/// "standing, deadman", "e-stop".
inline std::string GaitActivity(const gait_status_t& s) {
  std::string text = GaitModeName(s.mode);
  if (s.walking) {
    text += ", walking (" + s.gait_name + " gait, phase " + std::to_string(s.phase + 1) + " of " +
            std::to_string(s.num_phases) + ")";
  }
  if (s.awaiting_touchdown) text += ", waiting for touch-down";
  if (s.deadman) text += ", deadman";
  if (s.estop && s.mode != gait_status_t::MODE_ESTOP) text += ", e-stop";
  return text;
}

}  // namespace hexapod::bus
