#pragma once

// The robot description as URDF, for RViz, Gazebo, MuJoCo and the ROS tools (hexapod-kin urdf).
//
// Links: base_link (the body, its frame the centre frame C) and per leg n = 1..6 legN_coxa,
// legN_femur, legN_tibia and legN_foot. Joints: legN_hip, legN_knee, legN_ankle (revolute,
// the description's limits, the servo's stall torque and no-load speed) and legN_foot_mount
// (fixed). The joint value is the paper's Theta1..3 itself, zero and sign as in Table I.
//
// The joint origins are the fixed parts of Table I's rows (robot_model/kinematics.h):
//   legN_hip          rows 1-2: RotZ(Theta_L) TransX(L1) TransZ(-L2), then RotZ(Theta1)
//   legN_knee         row 3's TransX(L3) RotX(90 deg), then RotZ(Theta2)
//   legN_ankle        TransX(L4) and row 5's -90 deg, then RotZ(Theta3)
//   legN_foot_mount   TransX(L5), row 6: RotZ(-90 deg) TransX(L6)
// so legN_foot is the D-H frame F2, at the foot centre. Rows 7 and 8 have no translation: they
// only turn F2 back parallel to the centre frame, by angles that depend on the joints, which a
// fixed joint cannot do and the foot's sphere does not need. FK of the URDF therefore gives
// `hexapod-kin fk`'s foot position exactly (urdf_test checks it to 1e-9 m).
//
// Masses and inertias are the simulator's (sim_ode/sim_model.cpp): the body a cylinder with
// the description's principal inertia, each link a capsule of its mass between two joint axes.
// Collision and visual shapes: the body cylinder, each capsule as a cylinder and two spheres,
// the foot segment (L6) and the foot sphere.

#include <string>

#include "robot_model/description.h"

namespace hexapod {

/// The URDF document (XML, UTF-8) of a robot description. Numbers print in the shortest form
/// that reads back to the same double.
std::string RobotUrdf(const RobotDescription& robot);

/// Principal moments of inertia of a solid capsule of total mass `mass_kg`, radius `radius_m`
/// and cylinder length `length_m` (ODE's dMassSetCapsuleTotal): {about its axis, across it}.
struct CapsuleInertia {
  double axial, transverse;
};
CapsuleInertia CapsuleInertiaOf(double mass_kg, double radius_m, double length_m);

}  // namespace hexapod
