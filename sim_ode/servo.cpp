#include "sim_ode/servo.h"

#include <algorithm>
#include <cmath>

namespace hexapod::sim {

ServoParams ServoParams::FromDescription(const RobotDescription& robot, int joint_in_leg) {
  ServoParams p;
  p.stall_torque_nm = robot.servo.stall_torque_nm;
  p.max_speed_rad_s = robot.servo.no_load_speed_rad_s;
  p.resolution_rad = robot.servo.ResolutionRad();
  p.gain_per_s = robot.servo.position_gain_per_s;
  p.min_rad = robot.joint_min_rad.at(joint_in_leg);
  p.max_rad = robot.joint_max_rad.at(joint_in_leg);
  return p;
}

double QuantiseToTicks(double angle_rad, double resolution_rad) {
  return std::round(angle_rad / resolution_rad) * resolution_rad;
}

double ServoGoal(double commanded_rad, const ServoParams& servo, bool* clamped) {
  const double limited = std::clamp(commanded_rad, servo.min_rad, servo.max_rad);
  if (clamped) *clamped = limited != commanded_rad;
  double goal = QuantiseToTicks(limited, servo.resolution_rad);
  // A limit need not sit on a tick: step inwards onto the nearest tick inside.
  if (goal > servo.max_rad) goal -= servo.resolution_rad;
  if (goal < servo.min_rad) goal += servo.resolution_rad;
  return goal;
}

double ServoVelocity(double goal_rad, double angle_rad, const ServoParams& servo, double step_s) {
  // The loop's error decays as exp(-gain t): over a step of step_s that is the rate below,
  // which tends to gain * error as the step shrinks.
  const double gain =
      step_s > 0 ? -std::expm1(-servo.gain_per_s * step_s) / step_s : servo.gain_per_s;
  return std::clamp(gain * (goal_rad - angle_rad), -servo.max_speed_rad_s, servo.max_speed_rad_s);
}

}  // namespace hexapod::sim
