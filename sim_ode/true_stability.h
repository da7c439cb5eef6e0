#pragma once

// The static stability margin of the simulated robot from the ground truth: the feet on the
// ground against the centre of mass of the whole model. Used by the sweeps' metrics and the
// five-leg walking test and benchmark (the controller's own margin is of the commanded feet:
// gait_controller/static_stability.h, whose polygon geometry this uses).

#include <Eigen/Core>

#include "robot_model/description.h"
#include "sim_ode/simulator.h"

namespace hexapod::sim {

/// A foot counts as on the ground touching it or within this clearance: a planted foot of the
/// statically indeterminate stance may unload and hover a few tenths of a millimetre.
inline constexpr double kOnGroundClearanceM = 1e-3;

/// True when the foot of `leg` touches the ground or is within kOnGroundClearanceM of it.
bool FootOnGround(const RobotDescription& robot, const Truth& truth, int leg);

/// The whole robot's centre of mass in the world: the body and the 18 link bodies of the
/// model (each link body sits at its own centre of mass), weighted by the description's masses.
Eigen::Vector3d CentreOfMass(const RobotDescription& robot, const OdeModel& model);

/// The margin (m, negative outside the polygon) of the feet on the ground, `failed_leg`'s left
/// out (limp, it carries nothing; -1: none), against the centre of mass.
double TrueStabilityMargin(const Simulator& sim, int failed_leg = -1);

}  // namespace hexapod::sim
