#pragma once

// The servo model: what a position-controlled DYNAMIXEL-like actuator does with a goal
// angle. Pure functions; the ODE model applies the result as a hinge velocity motor.

#include "robot_model/description.h"

namespace hexapod::sim {

/// Constant parameters of one servo, from the robot description.
struct ServoParams {
  double stall_torque_nm = 0;       // largest torque the motor exerts (ODE dParamFMax)
  double max_speed_rad_s = 0;       // no-load speed: largest joint rate it commands
  double resolution_rad = 0;        // one encoder tick (2 pi / ticks per revolution)
  double gain_per_s = 0;            // position loop: commanded rate = gain * (goal - angle)
  double min_rad = 0, max_rad = 0;  // joint limits (goals are clamped to them)

  static ServoParams FromDescription(const RobotDescription& robot, int joint_in_leg);
};

/// Rounds `angle_rad` to the nearest whole number of ticks of `resolution_rad` (> 0).
double QuantiseToTicks(double angle_rad, double resolution_rad);

/// The goal the servo actually holds for a commanded angle: clamped to [min, max], then
/// quantised to a tick that still lies inside the limits. Sets *clamped when the command was
/// outside the limits. Precondition: `commanded_rad` is finite (callers reject NaN first).
double ServoGoal(double commanded_rad, const ServoParams& servo, bool* clamped);

/// The joint rate the servo's position loop asks for over the next physics step of
/// `step_s`, limited to +- max_speed, rad/s: the rate that takes the angle exactly where the
/// continuous loop (error decaying as exp(-gain t)) would be at the step's end,
/// (1 - exp(-gain step)) / step * (goal - angle); gain * (goal - angle) for step_s = 0. So
/// the servo's response does not depend on the physics rate (sim_ode/README.md).
double ServoVelocity(double goal_rad, double angle_rad, const ServoParams& servo,
                     double step_s = 0);

}  // namespace hexapod::sim
