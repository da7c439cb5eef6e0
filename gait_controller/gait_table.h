#pragma once

// The gait as data (a phase table) and the paper's per-sub-step rules: Eq. 4 for the foot
// height and Table II for the horizontal moves, generalised to any number of phases.
//
// Eq. 4 (the paper):  Delta_F(k) = lift_mag * (0.5 - k / k_max) / 1000,  k = 0, 1, ..., k_max.
//
// A swing therefore has k_max + 1 sub-steps. The cumulative height after sub-step k is
//   C(k) = sum_{j=0..k} (0.5 - j/k_max) = (k + 1)(k_max - k) / (2 k_max)      (times lift/1000)
// and C(k_max) = 0 exactly: every swing ends at the height it started from, with no creep,
// and this library evaluates C(k) in closed form rather than summing, so that holds in
// floating point too. Sub-step k = 0 is the lift-off (vertical only); the horizontal moves
// of Table II happen on k = 1..k_max, so a lifted foot travels exactly V per swing.
//
// Apex. The discrete apex is max_k C(k) = (k_max + 2) / 8 for even k_max and
// (k_max + 1)^2 / (8 k_max) for odd k_max (times lift/1000). For the paper's Fig. 4 (lift 10,
// k_max 10) that is 1.5 cm; the caption's 1.25 cm is the continuous integral
// lift * k_max / 8 / 1000 of Eq. 4, which the discrete steps overshoot. The configured
// foot height (metres) is the discrete apex, so lift_mag = foot_height * 1000 / apex factor.
//
// Table II generalised: with n phases per cycle, per sub-step (k >= 1) the lifted legs move
// +V / k_max and every pushing leg -V / ((n - 1) k_max); for the pair gait (n = 3) that is
// the paper's -V / (2 k_max). Over a cycle every leg moves +V once and -V in total while
// pushing, so the stance returns to where it was; the body advances V / (n - 1) per phase.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "robot_model/description.h"

namespace hexapod::gait {

/// A gait: which legs swing in each phase. Legs are 0-based (0 = the paper's leg 1).
struct GaitTable {
  std::string name;
  std::vector<std::array<bool, kNumLegs>> phases;  // phases[p][leg] = leg swings in phase p

  int num_phases() const { return static_cast<int>(phases.size()); }
  /// A leg that swings in no phase: it neither swings nor pushes (a failed leg, held clear).
  bool Absent(int leg) const;
  /// True when every leg swings in at most one phase, at most one leg is absent, every phase
  /// lifts a leg and there are at least two phases (so that some legs always push).
  bool IsValid() const;
};

/// The built-in gaits: "pair" = {1,4},{2,5},{3,6} (the paper's); "tripod" = {1,3,5},{2,4,6};
/// "wave" = {1},{2},{3},{4},{5},{6}. Leg numbers as in the paper (1-based).
const GaitTable& PairGait();
const GaitTable& TripodGait();
const GaitTable& WaveGait();
/// The built-in gait of that name, or nullptr. (The five-leg gaits are not requested by
/// name: the controller chooses them when a leg fails.)
const GaitTable* GaitByName(std::string_view name);

/// The five-leg gait without leg `failed_leg` (0-based), named "five-N" (N = failed_leg + 1):
/// four phases, lifting first the two legs two places either side of the failed one (the
/// stance left is the triangle of the other three, which holds the centre of mass with the
/// largest margin), then one at a time: with m the failed leg, {m+2, m+4}, {m+5}, {m+3},
/// {m+1} (mod 6). Of the 24 orders of these phases this one keeps the largest commanded
/// margin walking forward at the paper's stride with any leg failed (five_legs_test). With n = 4
/// phases the body advances V / 3 per swing, two thirds of the pair gait's V / 2. The phases that
/// lift a leg beside the failed one leave a stance whose edge passes through the body centre: they
/// need the body shifted towards the remaining feet (GaitCore does that).
const GaitTable& FiveLegGait(int failed_leg);

/// Eq. 4: the change in foot height at sub-step k (0..k_max), metres.
double FootLiftDelta(int k, int k_max, double lift_mag);
/// C(k) = sum_{j=0..k} (0.5 - j/k_max) in closed form (dimensionless); C(-1) = 0, C(k_max) = 0.
double FootLiftCumulative(int k, int k_max);
/// Foot height above the ground after sub-step k, metres: lift_mag / 1000 * C(k).
double FootHeightAfter(int k, int k_max, double lift_mag);
/// max_k C(k): the discrete apex per unit lift (times 1/1000 for metres).
double DiscreteApexFactor(int k_max);
/// The paper's lift magnitude that makes the discrete apex equal foot_height_m.
double LiftMagnitudeForHeight(double foot_height_m, int k_max);
/// Continuous integral of Eq. 4 over the rising half, metres (the paper's Fig. 4 caption).
double ContinuousApex(int k_max, double lift_mag);

/// Table II: the fraction of the per-swing motion a leg makes in sub-step k of a phase.
/// Lifted legs: 1/k_max for k >= 1 (0 at lift-off); pushing legs: -1/((n-1) k_max) for k >= 1.
double SwingFraction(int k, int k_max);
double PushFraction(int k, int k_max, int num_phases);

}  // namespace hexapod::gait
