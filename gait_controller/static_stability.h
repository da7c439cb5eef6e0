#pragma once

// Static stability: how far the centre of mass's ground projection lies inside the support
// polygon (the convex hull of the feet on the ground). Positive inside, negative outside; a
// robot standing still with a positive margin does not tip over.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "gait_controller/gait_core_config.h"
#include "robot_model/kinematics.h"

namespace hexapod::gait {

/// The static stability margin, metres: the distance from `com` to the nearest edge of the
/// convex hull of `support` when `com` lies inside it, minus the distance to the hull when it
/// lies outside (a point or a segment for fewer than three non-collinear points). -infinity
/// when `support` is empty. Points are ground-plane coordinates (x, y), any frame.
double StaticStabilityMargin(const std::vector<Eigen::Vector2d>& support,
                             const Eigen::Vector2d& com);

/// The centre of mass of the robot with joint angles `q`, centre frame, metres: the body at
/// the centre frame's origin, each link's mass at the middle of its segment (coxa: hip to knee
/// axis, femur: knee to ankle axis, tibia: ankle axis to the foot segment), as the simulator
/// models them (sim_ode/sim_model.h).
Eigen::Vector3d CentreOfMass(const RobotKinematics& kin, const LegJointArray& q);

/// The margin of the commanded stance: feet `feet` (centre frame) of the legs marked in
/// `support`, centre of mass of `q`, both projected along the z axis of the neutral frame
/// (body offset `to_neutral` maps centre-frame points into it). Metres.
double CommandedStabilityMargin(const RobotKinematics& kin, const LegJointArray& q,
                                const FootArray& feet, const std::array<bool, kNumLegs>& support,
                                const Eigen::Isometry3d& to_neutral);

}  // namespace hexapod::gait
