#pragma once

// The one servo model: a DYNAMIXEL XL430-W250 in Position Control Mode, run by both the
// simulator's joint motors (sim_ode) and the servo emulator (servo_driver/emulator). Pure:
// no clock, no ODE, no files; the caller passes the time step and the external load.
//
// Sources (ROBOTIS e-Manual, https://emanual.robotis.com/docs/en/dxl/x/xl430-w250/):
//  - "Specifications": stall torque 1.4 N m (11.1 V, 1.3 A), no-load speed 57 rev/min,
//    4096 pulse/rev, "Control Algorithm: PID control".
//  - "Control Table", Position PID Gain (80, 82, 84) and Feedforward 1st/2nd Gains (88, 90):
//    KPD = D(TBL)/16, KPI = I(TBL)/65536, KPP = P(TBL)/128, KFF2nd = FF2(TBL)/4,
//    KFF1st = FF1(TBL)/4, "the constant in each equation includes sampling time"; defaults
//    D 4000, I 0, P 640, FF 0. The position controller's block diagram: the PID and the
//    feedforward compute a PWM output from the desired position, Goal PWM / PWM Limit (36,
//    default 885 = 100 % duty, 0.113 % per unit) limit it, the inverter drives the motor;
//    the results go to Present Position (132), Velocity (128), PWM (124) and Load (126).
//  - "Present Load (126)": 0.1 % units, -1000..1000, positive = CCW load, "an inferred value
//    based on the internal output value", not a torque sensor.
// Where the e-Manual is silent:
//  - the controller's rate: ROBOTIS says only that "the control loop is much faster than
//    1 kHz" (github.com/ROBOTIS-GIT/DynamixelSDK issues/534); [servo] control_rate, 4 kHz;
//  - the error units: pulses of the 12-bit encoder, the derivative a difference per sample;
//  - the motor: the straight torque-speed line through (0, stall torque) and (no-load speed,
//    0) at 100 % PWM, scaled by the duty cycle; the rotor's inertia is neglected (the
//    quasi-static motor: speed = no_load * (duty - torque / stall));
//  - the gearbox backlash: not given for the XL430; [servo] backlash (0.25 degree).
//
// Equations, per controller sample T = 1 / control_rate (angles in pulses, e = goal - present):
//   pwm  = KPP e + KPI sum(e) + KPD (e - e_prev) + KFF1st dgoal + KFF2nd d2goal, limited to
//          +- PWM Limit;                                  duty u = pwm / 885
//   motor torque  tau_m = stall * (u - w_m / w0)   (|tau_m| <= stall)
//   engaged gear: tau_m = -tau_ext, so the motor turns at w_m = w0 (u + tau_ext / stall);
//   in the backlash gap (no load): tau_m = 0, w_m = w0 u, the output stays until a flank
//   reaches it. Steady state under a load: u = -tau_ext / stall, i.e. the compliance
//   e = 885 |tau_ext| / (stall KPP) pulses (KPI = 0).
//   Present Load = 1000 tau_m / stall, Present PWM = pwm, Present Velocity = output speed.
// Users: the emulator runs Step with its load model (static_load.h, dynamic_load.h) as the
// whole servo; the simulator runs Step from its hinge angle each physics step and drives the
// hinge with the mean duty through NoLoadSpeed/Softness, ODE solving the load (its hinge has
// no backlash: the play acts only in Step's own plant).

#include <cstdint>

#include "robot_model/description.h"

namespace hexapod::servo_model {

/// Constant parameters of one servo (the robot description's [servo] and a joint's limits).
struct Params {
  double stall_torque_nm = 1.4;
  double no_load_speed_rad_s = 5.969;
  int ticks_per_revolution = 4096;
  int p_gain = 640, i_gain = 0, d_gain = 4000;  // control table units
  int ff1_gain = 0, ff2_gain = 0;
  int pwm_limit = 885;
  double control_rate_hz = 4000;
  double backlash_rad = 0.00436;
  double min_rad = -3.14159, max_rad = 3.14159;  // joint limits (goals are clamped to them)

  static Params FromDescription(const RobotDescription& robot, int joint_in_leg);
  double TicksPerRad() const;
  double ResolutionRad() const;  // one encoder pulse
};

inline constexpr int kPwmFullScale = 885;  // 100 % duty (0.113 % per unit)

/// What the servo keeps between samples.
struct State {
  double output_rad = 0;  // horn (what the encoder reads)
  double motor_rad = 0;   // the gear train's motor side, in output radians (backlash)
  double integral = 0;    // sum of errors, pulses
  int64_t last_error = 0, last_goal = 0, last_goal_step = 0;
  bool started = false;
  int64_t pending_ns = 0;  // time not yet run (less than one sample)
  // Results of the last sample.
  double pwm = 0;             // control table units, +-pwm_limit
  double torque_nm = 0;       // what the motor exerts on the output
  double velocity_rad_s = 0;  // output speed
  double mean_duty = 0;       // the PWM duty (-1..1) averaged over the last Step's samples
};

/// Rounds `angle_rad` to the nearest whole number of ticks of `resolution_rad` (> 0).
double QuantiseToTicks(double angle_rad, double resolution_rad);

/// The goal the servo holds for a commanded angle: clamped to [min, max], then quantised to a
/// tick inside the limits. Sets *clamped when the command was outside. `commanded_rad` finite.
double Goal(double commanded_rad, const Params& p, bool* clamped);

/// A servo at rest at `angle_rad` (motor and output together, loop cleared).
State AtRest(double angle_rad);

/// Runs the position loop for `dt_s` (whole samples; the remainder carries over) towards
/// `goal_rad` with the external torque `load_nm` on the output (N m, + turns the joint +).
/// `state->output_rad` is the output angle: the caller may overwrite it between calls (the
/// simulator puts its hinge angle there); the motor side is then kept within the backlash.
void Step(const Params& p, double goal_rad, double load_nm, double dt_s, State* state);

/// The motor's torque-speed line for a duty cycle as a velocity motor: it turns at
/// `no_load_speed * duty` unloaded and loses `softness` rad/s per N m of torque
/// (no_load_speed / stall_torque). The simulator's hinge motors are this line.
double NoLoadSpeed(const Params& p, double duty);
double Softness(const Params& p);

/// Present Load (126) for a motor torque: 0.1 % of stall, signed, -1000..1000.
int PresentLoad(const Params& p, double torque_nm);
/// Joint N m of a Present Load value (what the driver publishes as effort).
double LoadToNm(const Params& p, int present_load);

}  // namespace hexapod::servo_model
