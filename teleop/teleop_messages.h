#pragma once

// Helpers on the teleop messages: neutral commands, the raw gamepad message, and whether two
// messages carry the same content. Pure.

#include <string>

#include "hexapod/gamepad_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"
#include "teleop/gamepad_layout.h"

namespace hexapod::teleop {

/// Zeroes walk vector, yaw rate and body rates; keeps gait parameters and the mode request.
void MakeNeutral(teleop_cmd_t* command);

/// The raw HEXAPOD_GAMEPAD message of a state (utime, seq and sender left empty): every axis
/// and button in SDL order, all neutral when disconnected.
gamepad_t ToGamepadMessage(const GamepadState& pad, const std::string& device_name);
/// True when two raw messages carry the same device state (utime, seq, sender ignored).
bool SameRaw(const gamepad_t& a, const gamepad_t& b);

/// True when two commands ask for the same thing (every field but utime, seq and sender).
bool SameContent(const teleop_cmd_t& a, const teleop_cmd_t& b);

}  // namespace hexapod::teleop
