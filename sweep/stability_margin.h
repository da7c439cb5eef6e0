#pragma once

// Static stability: how far the ground projection of the robot's centre of mass lies inside
// its support polygon, the convex hull of the feet on the ground. A statically stable robot
// has a positive margin; at zero it is about to tip over an edge.

#include <Eigen/Core>
#include <vector>

#include "robot_model/description.h"
#include "sim_ode/sim_model.h"

namespace hexapod::sweep {

/// Signed distance (m) from `point` to the boundary of the convex hull of `support`: positive
/// inside, negative outside. With fewer than three points off one line the hull is a segment
/// or a point, and the result is minus the distance to it (never positive). No support:
/// -infinity.
double StabilityMargin(const std::vector<Eigen::Vector2d>& support, const Eigen::Vector2d& point);

/// The whole robot's centre of mass in the world: the body and the 18 link bodies of the
/// model (each link body sits at its own centre of mass), weighted by the description's masses.
Eigen::Vector3d CentreOfMass(const RobotDescription& robot, const sim::OdeModel& model);

}  // namespace hexapod::sweep
