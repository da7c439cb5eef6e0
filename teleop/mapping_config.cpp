// Reading the mapping file (teleop/config/xbox360.toml) into a MappingConfig.

#include "teleop/mapping_config.h"

#include <array>

#include "robot_model/data_files.h"
#include "robot_model/toml_reader.h"

namespace hexapod::teleop {
namespace {

constexpr std::array<std::string_view, 2> kSticks = {"left", "right"};  // stick 0 and 1

// A button name as SDL spells it, or "" / "none" for unbound.
void ButtonKey(TomlReader& r, const std::string& key, int* out) {
  if (!r.Has(key)) return;
  const std::string name = r.String(key);
  if (name.empty() || name == "none") {
    *out = -1;
    return;
  }
  auto b = ButtonFromName(name);
  if (!b) {
    std::string names;
    for (int i = 0; i < kNumButtons; ++i) names += (i ? ", " : "") + std::string(ButtonName(i));
    r.Fail(key, "unknown button '" + name + "' (SDL names: " + names + ")");
  }
  *out = *b;
}

constexpr std::array<std::string_view, kNumActions> kActionNames = {
    "body_up",   "body_down",     "body_yaw_left",  "body_yaw_right",
    "stride_up", "stride_down",   "foot_height_up", "foot_height_down",
    "gait_next", "gait_previous", "stand_sit",      "estop"};

}  // namespace

std::string_view ActionName(int action) {
  return (action >= 0 && action < kNumActions) ? kActionNames[action] : std::string_view("?");
}

std::array<int, kNumActions> MappingConfig::DefaultButtons() {
  std::array<int, kNumActions> b{};
  b[kActionBodyUp] = kButtonY;
  b[kActionBodyDown] = kButtonA;
  b[kActionBodyYawLeft] = kButtonX;
  b[kActionBodyYawRight] = kButtonB;
  b[kActionStrideUp] = kButtonRightShoulder;
  b[kActionStrideDown] = kButtonLeftShoulder;
  b[kActionFootHeightUp] = kButtonDpadUp;
  b[kActionFootHeightDown] = kButtonDpadDown;
  b[kActionGaitNext] = kButtonDpadRight;
  b[kActionGaitPrevious] = kButtonDpadLeft;
  b[kActionStandSit] = kButtonStart;
  b[kActionEstop] = kButtonBack;
  return b;
}

GaitLimits MakeGaitLimits(const MappingConfig& c, double stride_m, double foot_height_m,
                          std::string_view gait_name) {
  GaitLimits g;
  g.stride_m = stride_m;
  g.stride_min_m = stride_m * c.stride_min_scale;
  g.stride_max_m = stride_m * c.stride_max_scale;
  g.foot_height_m = foot_height_m;
  g.foot_height_min_m = foot_height_m * c.foot_height_min_scale;
  g.foot_height_max_m = foot_height_m * c.foot_height_max_scale;
  g.gait_index = 0;
  for (size_t i = 0; i < kGaitNames.size(); ++i)
    if (kGaitNames[i] == gait_name) g.gait_index = static_cast<int>(i);
  return g;
}

MappingConfig ParseMappingConfig(std::string_view toml_text, std::string_view source) {
  const TomlDocument doc = TomlDocument::Parse(toml_text, source);
  TomlReader r = doc.Root();
  MappingConfig c;
  c.walk_stick = static_cast<int>(r.ChoiceOr("walk.stick", kSticks, c.walk_stick));
  c.walk_dead_zone = r.InRangeOr("walk.dead_zone", 0, 0.95, c.walk_dead_zone);
  c.body_stick = static_cast<int>(r.ChoiceOr("body.stick", kSticks, c.body_stick));
  c.body_dead_zone = r.InRangeOr("body.dead_zone", 0, 0.95, c.body_dead_zone);
  c.roll_rate_rad_s = r.InRangeOr("body.roll_rate", 0, 10, c.roll_rate_rad_s);
  c.pitch_rate_rad_s = r.InRangeOr("body.pitch_rate", 0, 10, c.pitch_rate_rad_s);
  c.invert_roll = r.BoolOr("body.invert_roll", c.invert_roll);
  c.invert_pitch = r.BoolOr("body.invert_pitch", c.invert_pitch);
  c.body_z_rate_m_s = r.InRangeOr("body.z_rate", 0, 1, c.body_z_rate_m_s);
  c.body_yaw_rate_rad_s = r.InRangeOr("body.yaw_rate", 0, 10, c.body_yaw_rate_rad_s);
  c.body_ramp_s = r.InRangeOr("body.ramp", 0, 10, c.body_ramp_s);
  c.trigger_dead_zone = r.InRangeOr("turn.dead_zone", 0, 0.95, c.trigger_dead_zone);
  c.turn_rate_rad_s = r.InRangeOr("turn.rate", 0, 10, c.turn_rate_rad_s);
  c.stride_step_m = r.InRangeOr("stride.step", 1e-5, 1, c.stride_step_m);
  c.stride_min_scale = r.InRangeOr("stride.min_scale", 0.01, 1, c.stride_min_scale);
  c.stride_max_scale = r.InRangeOr("stride.max_scale", 1, 10, c.stride_max_scale);
  c.foot_height_step_m = r.InRangeOr("foot_height.step", 1e-5, 1, c.foot_height_step_m);
  c.foot_height_min_scale = r.InRangeOr("foot_height.min_scale", 0.01, 1, c.foot_height_min_scale);
  c.foot_height_max_scale = r.InRangeOr("foot_height.max_scale", 1, 10, c.foot_height_max_scale);
  c.repeat_delay_s = r.InRangeOr("repeat.delay", 0, 10, c.repeat_delay_s);
  c.repeat_interval_s = r.InRangeOr("repeat.interval", 0.01, 10, c.repeat_interval_s);
  c.reset_hold_s = r.InRangeOr("estop.reset_hold", 0, 10, c.reset_hold_s);
  c.keyboard_walk_step = r.InRangeOr("keyboard.walk_step", 0.01, 1, c.keyboard_walk_step);
  c.keyboard_turn_step = r.InRangeOr("keyboard.turn_step", 0.01, 1, c.keyboard_turn_step);
  for (int a = 0; a < kNumActions; ++a)
    ButtonKey(r, "buttons." + std::string(ActionName(a)), &c.button_for_action[a]);
  // Every table and key must be known: a typo is an error, not a silently ignored setting.
  r.RejectUnknownKeys();

  if (c.walk_stick == c.body_stick) r.Fail("body.stick", "must differ from walk.stick");
  for (int a = 0; a < kNumActions; ++a)
    for (int b = a + 1; b < kNumActions; ++b)
      if (c.button_for_action[a] >= 0 && c.button_for_action[a] == c.button_for_action[b])
        r.Fail("buttons." + std::string(ActionName(b)),
               "button '" + std::string(ButtonName(c.button_for_action[b])) +
                   "' is already bound to " + std::string(ActionName(a)));
  if (c.button_for_action[kActionEstop] < 0) r.Fail("buttons.estop", "the e-stop must be bound");
  return c;
}

MappingConfig LoadMappingConfig(const std::string& path) {
  return ParseMappingConfig(ReadConfigFile(path, "mapping file"), path);
}

std::string DefaultMappingPath() {
  return DataFile("teleop/xbox360.toml", "HEXAPOD_TELEOP_MAPPING");
}

}  // namespace hexapod::teleop
