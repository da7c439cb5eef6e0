#pragma once

// The mapping's parameters (teleop/config/xbox360.toml): what each button is bound to, dead
// zones, full scales and ramps, and the gait limits derived from the robot description.

#include <array>
#include <string>
#include <string_view>

#include "teleop/gamepad_layout.h"

namespace hexapod::teleop {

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

}  // namespace hexapod::teleop
