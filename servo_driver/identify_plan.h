#pragma once

// The experiment of hexapod-servo --identify: which joints, and the goal each one follows
// (steps, a reversal, ramps, a large step), as offsets from where the joint stands. Pure.
//
// The offsets are >= 0 and reach at most `span`; the shell multiplies them by the direction
// that has room inside the joint's limits (ChooseDirection), so the joint moves between its
// present position and `span` away on one side only.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "servo_driver/calibration.h"

namespace hexapod::servo::identify {

struct PlanSettings {
  double small_step_rad = 0.03;    // P gain (linear loop): steps of this, up and down
  double large_step_rad = 0.40;    // no-load speed: a step the loop saturates on
  double ramp_speed_rad_s = 0.15;  // backlash: slow ramps with reversals
  double ramp_span_rad = 0.06;
  double hold_s = 0.35;  // settling after each step
};

/// Knots of a piecewise linear goal offset (two knots at one time: a step).
struct Knot {
  double t_s = 0;
  double offset_rad = 0;
};

struct Plan {
  std::vector<Knot> knots;  // times non-decreasing, from 0
  double duration_s = 0;    // the last knot's time
  double span_rad = 0;      // the largest offset
  double fit_from_s = 0;    // the first move is not fitted: it puts the gear on a known flank
};

/// The plan of `s`. Its settings must be finite and > 0 (CheckSettings).
Plan MakePlan(const PlanSettings& s);
/// Empty when `s` is usable, else what is wrong.
std::string CheckSettings(const PlanSettings& s);

/// The goal offset at `t_s` (0 before the start, the last offset after the end).
double GoalOffsetAt(const Plan& plan, double t_s);

/// +1 when [start, start + span] lies within [min, max], else -1 when [start - span, start]
/// does, else 0 (no room: the joint is not identified).
int ChooseDirection(double start_rad, double span_rad, double min_rad, double max_rad);

/// Joints named by "1,2,5" (servo ids), "leg1.hip,leg2_knee" (names; '_' or '.') or a mix.
/// Returns joint indices (0..17) in the order given, or nullopt and `*error` for an empty
/// list, an unknown id or name, or a duplicate.
std::optional<std::vector<int>> ParseJoints(std::string_view text, const Calibration& cal,
                                            std::string* error);

}  // namespace hexapod::servo::identify
