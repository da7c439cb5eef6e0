#include "teleop/keyboard.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "bus/enum_names.h"

namespace hexapod::teleop {
namespace {

int Levels(double step) { return std::max(1, static_cast<int>(std::lround(1.0 / step))); }

// Recomputes the target command from the levels; body rates are targets (ramped later).
teleop_cmd_t Target(const MappingConfig& c, const KeyboardState& s) {
  teleop_cmd_t t = s.command;
  if (s.estop_latched) {
    MakeNeutral(&t);
    return t;
  }
  const double step = c.keyboard_walk_step * t.stride_m;
  double vx = s.walk_level[0] * step, vy = s.walk_level[1] * step;
  const double norm = std::hypot(vx, vy);
  if (norm > t.stride_m) {  // |V| never exceeds the stride
    vx *= t.stride_m / norm;
    vy *= t.stride_m / norm;
  }
  t.walk_m[0] = vx + 0.0;  // + 0.0: no -0.0 on the wire
  t.walk_m[1] = vy + 0.0;
  t.yaw_rate = s.turn_level * c.keyboard_turn_step * c.turn_rate_rad_s + 0.0;
  t.body_velocity[0] = t.body_velocity[1] = 0;
  t.body_velocity[2] = s.body_level[0] * c.body_z_rate_m_s + 0.0;
  t.body_angular_rate[0] = s.body_level[1] * c.roll_rate_rad_s + 0.0;
  t.body_angular_rate[1] = s.body_level[2] * c.pitch_rate_rad_s + 0.0;
  t.body_angular_rate[2] = s.body_level[3] * c.body_yaw_rate_rad_s + 0.0;
  return t;
}

bool Bump(int* level, int delta, int limit) {
  const int next = std::clamp(*level + delta, -limit, limit);
  if (next == *level) return false;
  *level = next;
  return true;
}

}  // namespace

KeyboardState InitialKeyboardState(const GaitLimits& limits) {
  KeyboardState s;
  s.command = InitialMapperState(limits).command;
  s.limits = limits;
  s.gait_index = limits.gait_index;
  return s;
}

KeyResult ApplyKey(const MappingConfig& c, unsigned char key, KeyboardState* s) {
  teleop_cmd_t& cmd = s->command;
  const int walk_n = Levels(c.keyboard_walk_step);
  const int turn_n = Levels(c.keyboard_turn_step);
  bool changed = false;
  bool motion =
      std::string_view("wsadqerfljikuo").find(static_cast<char>(key)) != std::string_view::npos;
  if (motion && s->estop_latched) return KeyResult::kIgnored;  // levels untouched: neutral after R
  switch (key) {
    case 'w':
      changed = Bump(&s->walk_level[0], +1, walk_n);
      break;
    case 's':
      changed = Bump(&s->walk_level[0], -1, walk_n);
      break;
    case 'a':
      changed = Bump(&s->walk_level[1], +1, walk_n);
      break;
    case 'd':
      changed = Bump(&s->walk_level[1], -1, walk_n);
      break;
    case 'q':
      changed = Bump(&s->turn_level, +1, turn_n);
      break;
    case 'e':
      changed = Bump(&s->turn_level, -1, turn_n);
      break;
    case 'r':
      changed = Bump(&s->body_level[0], +1, 1);
      break;
    case 'f':
      changed = Bump(&s->body_level[0], -1, 1);
      break;
    case 'l':
      changed = Bump(&s->body_level[1], +1, 1);
      break;
    case 'j':
      changed = Bump(&s->body_level[1], -1, 1);
      break;
    case 'i':
      changed = Bump(&s->body_level[2], +1, 1);
      break;
    case 'k':
      changed = Bump(&s->body_level[2], -1, 1);
      break;
    case 'u':
      changed = Bump(&s->body_level[3], +1, 1);
      break;
    case 'o':
      changed = Bump(&s->body_level[3], -1, 1);
      break;
    case ' ':
      // Stop is always allowed (also while e-stopped, where it changes nothing).
      s->walk_level = {0, 0};
      s->turn_level = 0;
      s->body_level = {0, 0, 0, 0};
      changed = true;
      motion = false;
      break;
    default:
      break;
  }
  if (motion && !changed) return KeyResult::kIgnored;  // already at its limit
  if (!motion) {
    switch (key) {
      case ' ':
        break;
      case ']':
        cmd.stride_m = std::min(s->limits.stride_max_m, cmd.stride_m + c.stride_step_m);
        break;
      case '[':
        cmd.stride_m = std::max(s->limits.stride_min_m, cmd.stride_m - c.stride_step_m);
        break;
      case '}':
        cmd.foot_height_m =
            std::min(s->limits.foot_height_max_m, cmd.foot_height_m + c.foot_height_step_m);
        break;
      case '{':
        cmd.foot_height_m =
            std::max(s->limits.foot_height_min_m, cmd.foot_height_m - c.foot_height_step_m);
        break;
      case '1':
      case '2':
      case '3':
        s->gait_index = key - '1';
        s->gait_chosen = true;
        cmd.gait_name = std::string(kGaitNames[s->gait_index]);
        break;
      case 't':
      case 'g':
        if (s->estop_latched) return KeyResult::kIgnored;
        cmd.mode_request = key == 't' ? teleop_cmd_t::MODE_STAND : teleop_cmd_t::MODE_SIT;
        break;
      case 'x':
        s->estop_latched = true;
        cmd.mode_request = teleop_cmd_t::MODE_ESTOP;
        s->walk_level = {0, 0};  // after a reset the robot starts from neutral
        s->turn_level = 0;
        s->body_level = {0, 0, 0, 0};
        MakeNeutral(&cmd);  // at once, no ramp
        break;
      case 'R':
        if (!s->estop_latched) return KeyResult::kIgnored;
        s->estop_latched = false;
        cmd.mode_request = teleop_cmd_t::MODE_RESET;
        break;
      case 'P':
        cmd.mode_request = teleop_cmd_t::MODE_RELEASE;
        break;
      case '?':
        return KeyResult::kHelp;
      case 'Q':
      case 3:
      case 4:
        s->quit = true;
        return KeyResult::kQuit;
      default:
        return KeyResult::kUnknown;
    }
  }
  // Walk and turn follow the levels at once; body rates ramp (AdvanceKeyboard), except that
  // the stop key and the e-stop zero them at once.
  const teleop_cmd_t target = Target(c, *s);
  cmd.walk_m[0] = target.walk_m[0];
  cmd.walk_m[1] = target.walk_m[1];
  cmd.yaw_rate = target.yaw_rate;
  if (key == ' ' || s->estop_latched) {
    for (int i = 0; i < 3; ++i) {
      cmd.body_velocity[i] = target.body_velocity[i];
      cmd.body_angular_rate[i] = target.body_angular_rate[i];
    }
  }
  return KeyResult::kChanged;
}

void AdvanceKeyboard(const MappingConfig& c, double dt_s, KeyboardState* s) {
  RampBodyRates(c, Target(c, *s), dt_s, &s->command);
}

std::string KeyboardHelp() {
  return "keys (sticky: each press moves a level; space stops):\n"
         "  w / s   walk forward / backward      a / d   walk left / right\n"
         "  q / e   turn left / right            space   stop walking, turning, body motion\n"
         "  r / f   body up / down               u / o   body yaw left / right\n"
         "  i / k   body pitch nose down / up    j / l   body roll left / right side down\n"
         "  ] / [   stride up / down             } / {   foot height up / down\n"
         "  1 2 3   gait pair / tripod / wave    t / g   stand / sit\n"
         "  x       E-STOP (latched)             R       reset the e-stop (capital R)\n"
         "  P       release the driver lock      ?       this help\n"
         "  Q, Ctrl-C, Ctrl-D  quit (sends a neutral command that releases the lock)\n";
}

std::string DescribeCommand(const teleop_cmd_t& c) {
  const std::string mode = bus::ModeRequestName(c.mode_request);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "walk %+.3f %+.3f m  turn %+.2f  body z %+.3f r %+.2f p %+.2f y %+.2f  "
                "stride %.3f foot %.4f gait %s  mode %s",
                c.walk_m[0], c.walk_m[1], c.yaw_rate, c.body_velocity[2], c.body_angular_rate[0],
                c.body_angular_rate[1], c.body_angular_rate[2], c.stride_m, c.foot_height_m,
                c.gait_name.empty() ? "-" : c.gait_name.c_str(), mode.c_str());
  return buf;
}

}  // namespace hexapod::teleop
