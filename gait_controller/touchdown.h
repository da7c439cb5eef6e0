#pragma once

// Touch-down confirmation: how high above the ground each foot is, as the robot itself
// measures it. The core waits at the end of a swing until its feet are down
// (GaitCore::AwaitTouchdown, touchdown.cpp).

#include <Eigen/Core>
#include <array>
#include <optional>

#include "gait_controller/gait_core_config.h"
#include "robot_model/kinematics.h"

namespace hexapod::gait {

/// The least-squares plane z = a + b x + c y through the points marked in `use`, as (a, b, c);
/// nullopt when they span no plane (fewer than three, or in a line).
std::optional<Eigen::Vector3d> PlaneThrough(const FootArray& points,
                                            const std::array<bool, kNumLegs>& use);
/// That plane's height z at the point's x and y.
inline double PlaneHeightAt(const Eigen::Vector3d& plane, const Eigen::Vector3d& point) {
  return plane[0] + plane[1] * point.x() + plane[2] * point.y();
}

/// Touch-down confirmation's measure: each foot's height (m) above the ground as the robot
/// itself measures it, the least-squares plane z = a + b x + c y through the measured feet
/// (FK of `measured`, centre frame) of the legs marked in `stance`. A tilted or sagging body
/// cancels out, since both sides come from the same encoders. NaN everywhere when fewer than
/// three stance feet span a plane.
std::array<double, kNumLegs> MeasuredClearance(const RobotKinematics& kin,
                                               const LegJointArray& measured,
                                               const std::array<bool, kNumLegs>& stance);
}  // namespace hexapod::gait
