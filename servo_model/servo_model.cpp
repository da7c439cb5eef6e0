#include "servo_model/servo_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hexapod::servo_model {
namespace {

// Below this load (fraction of stall) the gear floats in its backlash instead of resting on
// a flank: the emulator's unloaded servos, a swing leg near its balance.
constexpr double kFloatingLoad = 0.01;

double Sign(double x) { return x < 0 ? -1.0 : 1.0; }

// The motor side back within the backlash of the output (the caller may have moved it).
void KeepMotorInGap(const Params& p, double load_nm, State* s) {
  const double half = 0.5 * p.backlash_rad;
  if (std::abs(load_nm) > kFloatingLoad * p.stall_torque_nm) {
    s->motor_rad = s->output_rad + Sign(load_nm) * half;  // pushed onto the loaded flank
  } else {
    s->motor_rad = std::clamp(s->motor_rad, s->output_rad - half, s->output_rad + half);
  }
}

// One controller sample of `t_s`.
void Sample(const Params& p, int64_t goal, double load_nm, double t_s, State* s) {
  const double tpr = p.TicksPerRad();
  const int64_t error = goal - std::llround(s->output_rad * tpr);
  if (!s->started) {
    s->last_error = error;
    s->last_goal = goal;
    s->last_goal_step = 0;
    s->started = true;
  }
  const int64_t goal_step = goal - s->last_goal;
  const double kpp = p.p_gain / 128.0, kpi = p.i_gain / 65536.0, kpd = p.d_gain / 16.0;
  const double kff1 = p.ff1_gain / 4.0, kff2 = p.ff2_gain / 4.0;
  s->integral += static_cast<double>(error);
  if (kpi > 0) s->integral = std::clamp(s->integral, -p.pwm_limit / kpi, p.pwm_limit / kpi);
  const double pwm = kpp * static_cast<double>(error) + kpi * s->integral +
                     kpd * static_cast<double>(error - s->last_error) +
                     kff1 * static_cast<double>(goal_step) +
                     kff2 * static_cast<double>(goal_step - s->last_goal_step);
  s->pwm = std::clamp(pwm, -static_cast<double>(p.pwm_limit), static_cast<double>(p.pwm_limit));
  s->last_error = error;
  s->last_goal = goal;
  s->last_goal_step = goal_step;

  const double duty = s->pwm / kPwmFullScale;
  const double half = 0.5 * p.backlash_rad;
  const double before = s->output_rad;
  if (std::abs(load_nm) > kFloatingLoad * p.stall_torque_nm) {
    // Engaged: the motor holds the load, its speed on the torque-speed line.
    s->torque_nm = std::clamp(-load_nm, -p.stall_torque_nm, p.stall_torque_nm);
    s->motor_rad += p.no_load_speed_rad_s * (duty - s->torque_nm / p.stall_torque_nm) * t_s;
    s->output_rad = s->motor_rad + Sign(s->torque_nm) * half;
  } else {
    // Unloaded: the motor runs free; a flank pushes the output along.
    s->torque_nm = 0;
    s->motor_rad += p.no_load_speed_rad_s * duty * t_s;
    s->output_rad = std::clamp(s->output_rad, s->motor_rad - half, s->motor_rad + half);
  }
  s->velocity_rad_s = (s->output_rad - before) / t_s;
}

}  // namespace

Params Params::FromDescription(const RobotDescription& robot, int joint_in_leg) {
  const ServoDescription& d = robot.servo;
  Params p;
  p.stall_torque_nm = d.stall_torque_nm;
  p.no_load_speed_rad_s = d.no_load_speed_rad_s;
  p.ticks_per_revolution = d.ticks_per_revolution;
  p.p_gain = d.position_p_gain;
  p.i_gain = d.position_i_gain;
  p.d_gain = d.position_d_gain;
  p.ff1_gain = d.feedforward_1st_gain;
  p.ff2_gain = d.feedforward_2nd_gain;
  p.pwm_limit = d.pwm_limit;
  p.control_rate_hz = d.control_rate_hz;
  p.backlash_rad = d.backlash_rad;
  p.min_rad = robot.joint_min_rad.at(joint_in_leg);
  p.max_rad = robot.joint_max_rad.at(joint_in_leg);
  return p;
}

double Params::TicksPerRad() const { return ticks_per_revolution / (2.0 * std::numbers::pi); }
double Params::ResolutionRad() const { return 1.0 / TicksPerRad(); }

double QuantiseToTicks(double angle_rad, double resolution_rad) {
  return std::round(angle_rad / resolution_rad) * resolution_rad;
}

double Goal(double commanded_rad, const Params& p, bool* clamped) {
  const double limited = std::clamp(commanded_rad, p.min_rad, p.max_rad);
  if (clamped) *clamped = limited != commanded_rad;
  const double r = p.ResolutionRad();
  double goal = QuantiseToTicks(limited, r);
  // A limit need not sit on a tick: step inwards onto the nearest tick inside.
  if (goal > p.max_rad) goal -= r;
  if (goal < p.min_rad) goal += r;
  return goal;
}

State AtRest(double angle_rad) {
  State s;
  s.output_rad = s.motor_rad = angle_rad;
  return s;
}

void Step(const Params& p, double goal_rad, double load_nm, double dt_s, State* s) {
  if (!std::isfinite(goal_rad) || !std::isfinite(dt_s)) return;
  if (!std::isfinite(load_nm)) load_nm = 0;
  const int64_t period_ns = std::max<int64_t>(1, std::llround(1e9 / p.control_rate_hz));
  s->pending_ns += std::max<int64_t>(0, std::llround(dt_s * 1e9));
  KeepMotorInGap(p, load_nm, s);
  const int64_t goal = std::llround(goal_rad * p.TicksPerRad());
  double duty_sum = 0;
  int samples = 0;
  for (; s->pending_ns >= period_ns; s->pending_ns -= period_ns, ++samples) {
    Sample(p, goal, load_nm, static_cast<double>(period_ns) * 1e-9, s);
    duty_sum += s->pwm / kPwmFullScale;
  }
  if (samples > 0) s->mean_duty = duty_sum / samples;
}

double NoLoadSpeed(const Params& p, double duty) { return p.no_load_speed_rad_s * duty; }
double Softness(const Params& p) { return p.no_load_speed_rad_s / p.stall_torque_nm; }

int PresentLoad(const Params& p, double torque_nm) {
  return static_cast<int>(
      std::clamp<long>(std::lround(1000.0 * torque_nm / p.stall_torque_nm), -1000, 1000));
}

double LoadToNm(const Params& p, int present_load) {
  return present_load * 0.001 * p.stall_torque_nm;
}

}  // namespace hexapod::servo_model
