#include "teleop/teleop_messages.h"

#include <algorithm>
#include <cmath>

#include "teleop/device_numbers.h"

namespace hexapod::teleop {

using internal::Clamp;
using internal::Finite;

gamepad_t ToGamepadMessage(const GamepadState& pad, const std::string& device_name) {
  gamepad_t m{};
  m.sender = "";
  m.device_name = pad.connected ? device_name : std::string();
  m.connected = pad.connected;
  m.num_axes = kNumAxes;
  m.axes.assign(kNumAxes, 0.0f);
  m.num_buttons = kNumButtons;
  m.buttons.assign(kNumButtons, false);
  if (!pad.connected) return m;
  for (int a = 0; a < kNumAxes; ++a) {
    const bool trigger = a == kAxisTriggerLeft || a == kAxisTriggerRight;
    const double v = Finite(pad.axes[a]);
    m.axes[a] = static_cast<float>(trigger ? Clamp(v, 0, 1) : Clamp(v, -1, 1));
  }
  for (int b = 0; b < kNumButtons; ++b) m.buttons[b] = pad.buttons[b];
  return m;
}

bool SameRaw(const gamepad_t& a, const gamepad_t& b) {
  return a.connected == b.connected && a.device_name == b.device_name && a.axes == b.axes &&
         a.buttons == b.buttons;
}

bool SameContent(const teleop_cmd_t& a, const teleop_cmd_t& b) {
  for (int i = 0; i < 2; ++i)
    if (a.walk_m[i] != b.walk_m[i]) return false;
  for (int i = 0; i < 3; ++i)
    if (a.body_velocity[i] != b.body_velocity[i] ||
        a.body_angular_rate[i] != b.body_angular_rate[i])
      return false;
  return a.yaw_rate == b.yaw_rate && a.gait_name == b.gait_name && a.stride_m == b.stride_m &&
         a.foot_height_m == b.foot_height_m && a.k_max == b.k_max &&
         a.mode_request == b.mode_request;
}

void MakeNeutral(teleop_cmd_t* c) {
  c->walk_m[0] = c->walk_m[1] = 0;
  c->yaw_rate = 0;
  for (int i = 0; i < 3; ++i) c->body_velocity[i] = c->body_angular_rate[i] = 0;
}
}  // namespace hexapod::teleop
