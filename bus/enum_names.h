#pragma once

// The names of the messages' enumerated values, for every tool that shows one. Pure. A value
// outside the enumeration is named by its number ("mode 9").

#include <string>

#include "hexapod/gait_config_t.hpp"
#include "hexapod/gait_status_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"

namespace hexapod::bus {

/// gait_status_t::mode: "resting", "standing up", "standing", "sitting down", "e-stop".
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

/// teleop_cmd_t::mode_request: "none", "stand", "sit", "e-stop", "release", "reset".
inline std::string ModeRequestName(int request) {
  switch (request) {
    case teleop_cmd_t::MODE_NONE:
      return "none";
    case teleop_cmd_t::MODE_STAND:
      return "stand";
    case teleop_cmd_t::MODE_SIT:
      return "sit";
    case teleop_cmd_t::MODE_ESTOP:
      return "e-stop";
    case teleop_cmd_t::MODE_RELEASE:
      return "release";
    case teleop_cmd_t::MODE_RESET:
      return "reset";
  }
  return "request " + std::to_string(request);
}

/// joint_state_t::source: "sim", "hardware".
inline std::string JointSourceName(int source) {
  if (source == joint_state_t::SOURCE_SIM) return "sim";
  if (source == joint_state_t::SOURCE_HARDWARE) return "hardware";
  return "source " + std::to_string(source);
}

/// gait_config_t::level_mode: "off", "level".
inline std::string LevelModeName(int level_mode) {
  if (level_mode == gait_config_t::LEVEL_OFF) return "off";
  if (level_mode == gait_config_t::LEVEL_IMU) return "level";
  return "level mode " + std::to_string(level_mode);
}

/// gait_config_t::footing: "blind", "adaptive".
inline std::string FootingName(int footing) {
  if (footing == gait_config_t::FOOTING_BLIND) return "blind";
  if (footing == gait_config_t::FOOTING_ADAPTIVE) return "adaptive";
  return "footing " + std::to_string(footing);
}

/// gait_config_t::ik_mode: "closed loop", "open loop".
inline std::string IkModeName(int ik_mode) {
  if (ik_mode == gait_config_t::IK_CLOSED_LOOP) return "closed loop";
  if (ik_mode == gait_config_t::IK_OPEN_LOOP) return "open loop";
  return "ik mode " + std::to_string(ik_mode);
}

}  // namespace hexapod::bus
