#pragma once

// The gamepad mapping of the paper's Fig. 3 / Section V.B, as a pure function: gamepad state
// (axes and buttons in SDL GameController order) + the previous mapped state + dt -> the
// fields of a teleop_cmd_t. No SDL, no LCM, no clock: the shell passes time in as dt.
//
// Conventions: SDL reports sticks in [-1, 1] with +x right and +y DOWN, triggers in [0, 1].
// The command is in the robot's centre frame (+x forward, +y left, +z up; rates right-handed).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "hexapod/gamepad_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"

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

/// Radial dead zone with linear rescale. r = |(x, y)| (clamped to 1). r <= threshold gives
/// (0, 0); otherwise the direction of (x, y) with magnitude (r - threshold) / (1 - threshold),
/// so the output is 0 at the threshold, grows linearly with r and is 1 at full deflection.
/// Precondition: 0 <= threshold < 1. Non-finite inputs give (0, 0).
std::array<double, 2> RadialDeadZone(double x, double y, double threshold);

/// One-sided dead zone for a trigger in [0, 1]: 0 up to the threshold, then linear to 1.
double TriggerDeadZone(double v, double threshold);

/// What a button can be bound to.
enum Action : int {
  kActionBodyUp,
  kActionBodyDown,
  kActionBodyYawLeft,
  kActionBodyYawRight,
  kActionStrideUp,
  kActionStrideDown,
  kActionFootHeightUp,
  kActionFootHeightDown,
  kActionGaitNext,
  kActionGaitPrevious,
  kActionStandSit,  // also: hold it while e-stopped to reset (MappingConfig::reset_hold_s)
  kActionEstop,
  kNumActions
};
/// The key of an action in the mapping file's [buttons] table ("body_up", "estop", ...).
std::string_view ActionName(int action);

/// The gaits the controller knows, in the order the gait buttons cycle through them.
inline constexpr std::array<std::string_view, 3> kGaitNames = {"pair", "tripod", "wave"};

/// Constant parameters of the mapping: teleop/config/xbox360.toml. The defaults here are the
/// values of that file (a test checks they agree).
struct MappingConfig {
  // Walking: one stick, radial dead zone; full deflection = a walk vector as long as the stride.
  int walk_stick = 0;            // 0 = left stick (axes leftx, lefty), 1 = right stick
  double walk_dead_zone = 0.25;  // fraction of full deflection

  // Body roll and pitch: the other stick, its own (smaller) radial dead zone.
  int body_stick = 1;
  double body_dead_zone = 0.15;
  double roll_rate_rad_s = 0.25;   // at full deflection; stick right = +roll (right side down)
  double pitch_rate_rad_s = 0.25;  // at full deflection; stick up = +pitch (nose down)
  bool invert_roll = false;
  bool invert_pitch = false;

  // Turning while walking: left trigger turns left (+yaw), right trigger right.
  double trigger_dead_zone = 0.10;
  double turn_rate_rad_s = 0.5;  // at full pull

  // Body height and yaw from the face buttons.
  double body_z_rate_m_s = 0.01;
  double body_yaw_rate_rad_s = 0.15;

  // Every body rate changes at most from zero to its full scale in this time (0 = no ramp),
  // so pressing or releasing a button never asks for a step in body velocity.
  double body_ramp_s = 0.2;

  // Stride and foot height: one step per press, repeated while held. Limits are multiples of
  // the robot description's [gait] stride and foot_height, which are also the start values.
  double stride_step_m = 0.005;
  double stride_min_scale = 0.25;
  double stride_max_scale = 1.5;
  double foot_height_step_m = 0.0025;
  double foot_height_min_scale = 0.25;
  double foot_height_max_scale = 1.6;
  double repeat_delay_s = 0.5;      // hold this long before a held button repeats
  double repeat_interval_s = 0.25;  // then one step per interval

  // E-stop: latched by the estop button; cleared by holding stand_sit this long.
  double reset_hold_s = 1.0;

  // Keyboard mode: one key press moves the walk vector / turn rate by this fraction of full.
  double keyboard_walk_step = 0.25;
  double keyboard_turn_step = 0.25;

  std::array<int, kNumActions> button_for_action = DefaultButtons();  // -1 = unbound

  static std::array<int, kNumActions> DefaultButtons();
};

/// Parses a mapping file (TOML). Every key is optional (defaults above). Throws
/// hexapod::ConfigError (a std::runtime_error) naming the source, the key and the value on an
/// unknown key, a wrong type, an out-of-range number, an unknown button name, or a button
/// bound twice.
MappingConfig ParseMappingConfig(std::string_view toml_text, std::string_view source);
MappingConfig LoadMappingConfig(const std::string& path);
/// $HEXAPOD_TELEOP_MAPPING if set, else the shipped share/hexapod/teleop/xbox360.toml
/// (teleop/config/xbox360.toml; robot_model/data_files.h).
std::string DefaultMappingPath();

/// Start values and limits taken from the robot description (its [gait] table).
struct GaitLimits {
  double stride_m = 0.04;
  double stride_min_m = 0.01, stride_max_m = 0.06;
  double foot_height_m = 0.0175;
  double foot_height_min_m = 0.004375, foot_height_max_m = 0.028;
  int gait_index = 0;  // index of the description's gait in kGaitNames
};
/// Limits = the description's values times the mapping's scales.
GaitLimits MakeGaitLimits(const MappingConfig& config, double stride_m, double foot_height_m,
                          std::string_view gait_name);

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
