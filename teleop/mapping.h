#pragma once

// The gamepad mapping of the paper's Fig. 3 / Section V.B, as a pure function: gamepad state
// (axes and buttons in SDL GameController order) + the previous mapped state + dt -> the
// fields of a teleop_cmd_t. No SDL, no LCM, no clock: the shell passes time in as dt.
//
// Conventions: SDL reports sticks in [-1, 1] with +x right and +y DOWN, triggers in [0, 1].
// The command is in the robot's centre frame (+x forward, +y left, +z up; rates right-handed).

#include <array>

#include "hexapod/teleop_cmd_t.hpp"
#include "teleop/dead_zone.h"
#include "teleop/gamepad_layout.h"
#include "teleop/mapping_config.h"
#include "teleop/teleop_messages.h"

namespace hexapod::teleop {

/// Everything the mapping remembers between calls.
struct MapperState {
  teleop_cmd_t command;  // the mapped command (utime, seq and sender left empty)
  bool connected = false;
  std::array<bool, kNumButtons> previous_buttons{};
  std::array<bool, kNumActions> armed{};     // the button's hold began with a press
  std::array<double, kNumActions> held_s{};  // seconds since that press
  std::array<int, kNumActions> repeats{};    // steps already taken during this hold
  bool estop_latched = false;
  bool reset_armed = false;  // stand_sit pressed while e-stopped: held long enough, resets
  bool gait_chosen = false;  // false: gait_name stays "" (keep the controller's)
  int gait_index = 0;
  GaitLimits limits;
};

/// The state before any input: neutral command, stride and foot height at their start values,
/// no mode request.
MapperState InitialMapperState(const GaitLimits& limits);

/// One mapping step. `dt_s` is the time since the previous call (<= 0 or non-finite: 0).
/// A disconnected pad gives the neutral command at once (walk, turn and body rates zero,
/// mode request kept, so an e-stop stays latched); on reconnection buttons already held
/// do not count as presses (except e-stop, which acts while held).
MapperState MapGamepad(const MappingConfig& config, const MapperState& previous,
                       const GamepadState& pad, double dt_s);

/// Moves every body rate of `current` towards `target` by at most full_scale * dt / ramp
/// (per axis; full scales from the config). Used by the gamepad and keyboard mappings.
void RampBodyRates(const MappingConfig& config, const teleop_cmd_t& target, double dt_s,
                   teleop_cmd_t* current);

}  // namespace hexapod::teleop
