#include "teleop/mapping.h"

#include <algorithm>
#include <cmath>

#include "teleop/device_numbers.h"

namespace hexapod::teleop {

using internal::Clamp;
using internal::Finite;

namespace {

// Steps taken so far for a button held `held_s`: one at the press, then one per interval
// after the repeat delay.
int StepsForHold(const MappingConfig& c, double held_s) {
  if (held_s < c.repeat_delay_s || c.repeat_interval_s <= 0) return 1;
  return 2 + static_cast<int>(std::floor((held_s - c.repeat_delay_s) / c.repeat_interval_s));
}

}  // namespace

MapperState InitialMapperState(const GaitLimits& limits) {
  MapperState s;
  s.command = teleop_cmd_t{};
  s.command.gait_name = "";
  s.command.sender = "";
  s.command.mode_request = teleop_cmd_t::MODE_NONE;
  s.command.stride_m = limits.stride_m;
  s.command.foot_height_m = limits.foot_height_m;
  s.command.k_max = 0;
  s.limits = limits;
  s.gait_index = limits.gait_index;
  return s;
}

void RampBodyRates(const MappingConfig& config, const teleop_cmd_t& target, double dt_s,
                   teleop_cmd_t* current) {
  if (!std::isfinite(dt_s) || dt_s < 0) dt_s = 0;
  auto ramp = [&](double full_scale, double goal, double* value) {
    goal = Finite(goal);
    if (!std::isfinite(*value)) *value = 0;
    if (config.body_ramp_s <= 0) {
      *value = goal;
      return;
    }
    const double max_change = std::abs(full_scale) * dt_s / config.body_ramp_s;
    // Within reach: land exactly on the goal (value + (goal - value) may be off by an ulp).
    if (std::abs(goal - *value) <= max_change)
      *value = goal;
    else
      *value += Clamp(goal - *value, -max_change, max_change);
  };
  ramp(config.body_z_rate_m_s, target.body_velocity[0], &current->body_velocity[0]);
  ramp(config.body_z_rate_m_s, target.body_velocity[1], &current->body_velocity[1]);
  ramp(config.body_z_rate_m_s, target.body_velocity[2], &current->body_velocity[2]);
  ramp(config.roll_rate_rad_s, target.body_angular_rate[0], &current->body_angular_rate[0]);
  ramp(config.pitch_rate_rad_s, target.body_angular_rate[1], &current->body_angular_rate[1]);
  ramp(config.body_yaw_rate_rad_s, target.body_angular_rate[2], &current->body_angular_rate[2]);
}

MapperState MapGamepad(const MappingConfig& config, const MapperState& previous,
                       const GamepadState& pad, double dt_s) {
  if (!std::isfinite(dt_s) || dt_s < 0) dt_s = 0;
  MapperState s = previous;
  teleop_cmd_t& cmd = s.command;

  if (!pad.connected) {
    MakeNeutral(&cmd);
    s.connected = false;
    s.previous_buttons.fill(false);
    s.held_s.fill(0);
    s.repeats.fill(0);
    s.armed.fill(false);
    s.reset_armed = false;
    return s;
  }

  auto pressed_now = [&](int action) {
    const int b = config.button_for_action[action];
    return b >= 0 && b < kNumButtons && pad.buttons[b];
  };
  std::array<bool, kNumButtons> before = previous.previous_buttons;
  if (!previous.connected) before = pad.buttons;  // a button held across a re-plug is no press
  auto pressed_edge = [&](int action) {
    const int b = config.button_for_action[action];
    return b >= 0 && b < kNumButtons && pad.buttons[b] && !before[b];
  };
  s.connected = true;
  s.previous_buttons = pad.buttons;

  // Hold timers. A hold counts only if it began with a press seen while connected ("armed"),
  // so a button held across a re-plug does nothing until released and pressed again.
  for (int a = 0; a < kNumActions; ++a) {
    if (!pressed_now(a)) {
      s.held_s[a] = 0;
      s.repeats[a] = 0;
      s.armed[a] = false;
    } else if (pressed_edge(a)) {
      s.held_s[a] = 0;
      s.repeats[a] = 0;
      s.armed[a] = true;
    } else if (s.armed[a]) {
      s.held_s[a] += dt_s;
    }
  }
  // Repeating actions: the steps due for the hold so far, minus those already taken.
  auto steps_due = [&](int action) {
    if (!s.armed[action]) return 0;
    const int due = std::max(0, StepsForHold(config, s.held_s[action]) - s.repeats[action]);
    s.repeats[action] += due;
    return due;
  };

  // E-stop acts while held (a level, so it also works on a button held across a re-plug).
  if (pressed_now(kActionEstop)) {
    s.estop_latched = true;
    s.reset_armed = false;
    cmd.mode_request = teleop_cmd_t::MODE_ESTOP;
  } else if (s.estop_latched) {
    // Reset: hold stand_sit for reset_hold_s, from a press made while e-stopped.
    if (pressed_edge(kActionStandSit)) s.reset_armed = true;
    if (!s.armed[kActionStandSit]) s.reset_armed = false;
    if (s.reset_armed && s.held_s[kActionStandSit] >= config.reset_hold_s) {
      s.estop_latched = false;
      s.reset_armed = false;
      s.armed[kActionStandSit] = false;  // this press is used up by the reset
      cmd.mode_request = teleop_cmd_t::MODE_RESET;
    }
  } else if (pressed_edge(kActionStandSit)) {
    cmd.mode_request = (cmd.mode_request == teleop_cmd_t::MODE_STAND) ? teleop_cmd_t::MODE_SIT
                                                                      : teleop_cmd_t::MODE_STAND;
  }

  // Gait parameters (allowed while e-stopped: they move nothing).
  const int stride_steps = steps_due(kActionStrideUp) - steps_due(kActionStrideDown);
  cmd.stride_m = Clamp(cmd.stride_m + stride_steps * config.stride_step_m, s.limits.stride_min_m,
                       s.limits.stride_max_m);
  const int foot_steps = steps_due(kActionFootHeightUp) - steps_due(kActionFootHeightDown);
  cmd.foot_height_m = Clamp(cmd.foot_height_m + foot_steps * config.foot_height_step_m,
                            s.limits.foot_height_min_m, s.limits.foot_height_max_m);
  const int n = static_cast<int>(kGaitNames.size());
  if (pressed_edge(kActionGaitNext) || pressed_edge(kActionGaitPrevious)) {
    const int step =
        (pressed_edge(kActionGaitNext) ? 1 : 0) - (pressed_edge(kActionGaitPrevious) ? 1 : 0);
    s.gait_index = ((s.gait_index + step) % n + n) % n;
    s.gait_chosen = true;  // from now on the gait name is sent (both pressed: the current one)
  }
  cmd.gait_name = s.gait_chosen ? std::string(kGaitNames[s.gait_index]) : std::string();

  if (s.estop_latched) {
    MakeNeutral(&cmd);
    return s;
  }

  // Walking: stick up = forward (+x), stick left = left (+y); SDL's +y is down.
  const int wx = config.walk_stick == 0 ? kAxisLeftX : kAxisRightX;
  const auto walk = RadialDeadZone(pad.axes[wx], pad.axes[wx + 1], config.walk_dead_zone);
  cmd.walk_m[0] = -walk[1] * cmd.stride_m;
  cmd.walk_m[1] = -walk[0] * cmd.stride_m;
  if (cmd.walk_m[0] == 0) cmd.walk_m[0] = 0;  // no -0.0 on the wire
  if (cmd.walk_m[1] == 0) cmd.walk_m[1] = 0;

  const double left = TriggerDeadZone(pad.axes[kAxisTriggerLeft], config.trigger_dead_zone);
  const double right = TriggerDeadZone(pad.axes[kAxisTriggerRight], config.trigger_dead_zone);
  cmd.yaw_rate = config.turn_rate_rad_s * (left - right);

  // Body: roll/pitch from the other stick, height and yaw from the face buttons, all ramped.
  const int bx = config.body_stick == 0 ? kAxisLeftX : kAxisRightX;
  const auto body = RadialDeadZone(pad.axes[bx], pad.axes[bx + 1], config.body_dead_zone);
  teleop_cmd_t target = cmd;
  target.body_velocity[0] = target.body_velocity[1] = 0;
  target.body_velocity[2] = config.body_z_rate_m_s * ((pressed_now(kActionBodyUp) ? 1 : 0) -
                                                      (pressed_now(kActionBodyDown) ? 1 : 0));
  target.body_angular_rate[0] = (config.invert_roll ? -1 : 1) * config.roll_rate_rad_s * body[0];
  target.body_angular_rate[1] = (config.invert_pitch ? 1 : -1) * config.pitch_rate_rad_s * body[1];
  target.body_angular_rate[2] =
      config.body_yaw_rate_rad_s *
      ((pressed_now(kActionBodyYawLeft) ? 1 : 0) - (pressed_now(kActionBodyYawRight) ? 1 : 0));
  for (double& v : target.body_angular_rate)
    if (v == 0) v = 0;
  RampBodyRates(config, target, dt_s, &cmd);
  return s;
}

}  // namespace hexapod::teleop
