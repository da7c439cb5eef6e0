#pragma once

// The gamepad as SDL's GameController API sees it: axes and buttons in SDL order, their
// names, and a device state. Sticks in [-1, 1] (+x right, +y DOWN), triggers in [0, 1].

#include <array>
#include <optional>
#include <string_view>

namespace hexapod::teleop {

/// Axes in SDL_GameControllerAxis order (checked against SDL in sdl_gamepad.cpp).
enum Axis : int {
  kAxisLeftX,
  kAxisLeftY,
  kAxisRightX,
  kAxisRightY,
  kAxisTriggerLeft,
  kAxisTriggerRight,
  kNumAxes
};

/// Buttons in SDL_GameControllerButton order (SDL 2.26; checked in sdl_gamepad.cpp).
enum Button : int {
  kButtonA,
  kButtonB,
  kButtonX,
  kButtonY,
  kButtonBack,
  kButtonGuide,
  kButtonStart,
  kButtonLeftStick,
  kButtonRightStick,
  kButtonLeftShoulder,
  kButtonRightShoulder,
  kButtonDpadUp,
  kButtonDpadDown,
  kButtonDpadLeft,
  kButtonDpadRight,
  kButtonMisc1,
  kButtonPaddle1,
  kButtonPaddle2,
  kButtonPaddle3,
  kButtonPaddle4,
  kButtonTouchpad,
  kNumButtons
};

/// SDL's names for axes and buttons ("leftx", "righttrigger", "a", "dpup", "leftshoulder", ...),
/// the same strings as SDL_GameControllerGetStringForAxis/Button and SDL mapping strings.
std::string_view AxisName(int axis);
std::string_view ButtonName(int button);
std::optional<int> AxisFromName(std::string_view name);
std::optional<int> ButtonFromName(std::string_view name);

/// The raw device state. Sticks in [-1, 1], triggers in [0, 1]; values outside are clamped
/// and non-finite values read as neutral by the mapping.
struct GamepadState {
  bool connected = false;
  std::array<double, kNumAxes> axes{};
  std::array<bool, kNumButtons> buttons{};
};

/// SDL's Sint16 stick reading (-32768..32767) to [-1, 1] (raw / 32767, clamped).
double NormalizeStickAxis(int raw);
/// SDL's Sint16 trigger reading (0..32767 from SDL_GameControllerGetAxis) to [0, 1].
double NormalizeTriggerAxis(int raw);

}  // namespace hexapod::teleop
