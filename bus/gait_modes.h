#pragma once

// The names of gait_status_t's modes, for every tool that shows one. Pure.

#include <string>

#include "hexapod/gait_status_t.hpp"

namespace hexapod::bus {

/// "resting", "standing up", "standing", "sitting down", "e-stop"; "mode N" for another value.
inline std::string GaitModeName(int mode) {
  switch (mode) {
    case gait_status_t::MODE_RESTING:
      return "resting";
    case gait_status_t::MODE_STANDING_UP:
      return "standing up";
    case gait_status_t::MODE_STANDING:
      return "standing";
    case gait_status_t::MODE_SITTING_DOWN:
      return "sitting down";
    case gait_status_t::MODE_ESTOP:
      return "e-stop";
  }
  return "mode " + std::to_string(mode);
}

}  // namespace hexapod::bus
