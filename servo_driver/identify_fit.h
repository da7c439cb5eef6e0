#pragma once

// The fitter of hexapod-servo --identify: finds the servo model's parameters that make
// servo_model::Step, fed the recorded goals, reproduce the recorded positions (least
// squares). Pure: a record in, parameters and the residual out; no clock, no I/O.
//
// What an unloaded servo's position response reveals (servo_model.h's equations):
//  - no_load_speed: the speed while the loop saturates (|pwm| at the PWM Limit), the large
//    step. Below saturation the loop is linear and shows only the product no_load_speed x P;
//  - position_p_gain: that product over the no-load speed, the small steps;
//  - backlash: the dead time at each reversal, the motor crossing the gap alone;
//  - hardly the D gain apart from P: the model's motor has no inertia, so the loop is first
//    order and D mostly stretches its time constant as a lower P would (rate ~ KPP / (1 +
//    g KPD T)); along that valley D -50 % / +50 % raise the rms by 0.07 / 0.03 encoder tick
//    on a 0.4 tick floor, so the fit keeps the control table's D; not the stall torque
//    (needs a load), nor the I gain and the
//    feedforward (taken from the table), nor the controller's rate (the description's).

#include <cstdint>
#include <vector>

#include "servo_model/servo_model.h"

namespace hexapod::servo::identify {

/// A value at a time on the bus clock: a goal written or a present position read, in ticks.
struct TimedTicks {
  int64_t t_us = 0;
  int64_t ticks = 0;
};

/// One joint's experiment as it happened.
struct Record {
  std::vector<TimedTicks> goals;      // in time order; before the first, the servo holds
  std::vector<TimedTicks> positions;  // in time order
  int64_t fit_from_us = 0;            // positions before this are simulated, not scored
};

struct FitResult {
  servo_model::Params params;  // `start` with no_load_speed, p_gain and backlash fitted
  double rms_rad = 0;          // residual: root mean square of (simulated - read)
  int samples = 0;             // positions scored
  int evaluations = 0;         // simulations run
  bool ok = false;             // false: too few samples to fit (params = start)
};

/// The simulated position at each recorded position's time (servo shaft radians) for
/// `params`, starting at rest at the first position read.
std::vector<double> Simulate(const Record& record, const servo_model::Params& params);
/// Root mean square of simulated minus read positions from `fit_from_us` on (rad); also the
/// number of positions scored.
double RmsError(const Record& record, const servo_model::Params& params, int* samples = nullptr);

/// Fits no_load_speed, p_gain and backlash; everything else stays as in `start` (the
/// control table's gains, the description's rate and stall torque). Needs >= 20 positions
/// after fit_from_us.
FitResult Fit(const Record& record, const servo_model::Params& start);

}  // namespace hexapod::servo::identify
