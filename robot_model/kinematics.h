#pragma once

// Leg kinematics of TigerBug from the D-H chain of the paper's Table I.
//
// Frames. The centre frame C sits at the middle of the body's centre plane: +x points at
// leg 1, +y to the left (towards leg 2), +z up. Leg n (1..6) is mounted at
// Theta_L = (n-1) * 60 degrees about +z. All positions are metres in C, angles radians.
//
// Table I, standard D-H (each row is RotZ(theta) TransZ(d) TransX(a) RotX(alpha)):
//
//   row        theta                   d     a    alpha
//   C  -> L    Theta_L                 0     L1   0
//   L  -> H    0                      -L2    0    0
//   H  -> K    Theta1                  0     L3   90 deg
//   K  -> A    Theta2                  0     L4   0
//   A  -> F1   Theta3 - 90 deg         0     L5   0
//   F1 -> F2   -90 deg                 0     L6   0
//   F2 -> F3   180 deg - Theta2 - Theta3  0  0    -90 deg
//   F3 -> F    -(Theta1 + Theta_L)     0     0    0      <- corrected, see below
//
// Joint zero and sign exactly as in Table I: Theta1 (hip) turns the leg about the vertical,
// + counter-clockwise seen from above; Theta2 (knee) = 0 holds the femur horizontal, + raises
// it; Theta3 (ankle) = 0 holds the tibia at right angles to the femur (pointing down when the
// femur is level), + swings the foot outwards.
//
// The last row. Rows 4-7 turn about one horizontal axis by
// Theta2 + (Theta3 - 90) + (-90) + (180 - Theta2 - Theta3) = 0, and row 7's -90 deg twist
// undoes row 3's +90, so after row 7 the frame is C turned by RotZ(Theta_L + Theta1). The
// paper prints the last row as Theta1 - Theta_L, which leaves RotZ(2 Theta1): the foot frame
// is parallel to the centre frame only when Theta1 = 0. The row that brings it back for
// every angle is theta = -(Theta1 + Theta_L); this library uses it (kinematics_test checks
// both statements).
//
// Closed form (used for speed; the D-H product is kept for checking):
//   psi   = Theta_L + Theta1,  r = [cos psi, sin psi, 0],  s23 = sin(Theta2 + Theta3), ...
//   rho   = L3 + L4 cos Theta2 + L5 s23 - L6 c23        (horizontal reach from the hip axis)
//   h     = L4 sin Theta2 - L5 c23 - L6 s23              (height below/above the hip frame)
//   foot  = RotZ(Theta_L) [L1, 0, -L2] + rho r + h z

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "robot_model/description.h"

namespace hexapod {

using JointVector = Eigen::Vector3d;  // [Theta1 hip, Theta2 knee, Theta3 ankle], radians

/// One standard D-H row.
struct DhRow {
  double theta, d, a, alpha;
};

/// RotZ(theta) TransZ(d) TransX(a) RotX(alpha).
Eigen::Isometry3d DhTransform(const DhRow& row);

/// Kinematics of one leg. Constant after construction; cheap to copy.
class LegKinematics {
 public:
  /// `leg` is 0-based (0 = the paper's leg 1).
  LegKinematics(const RobotDescription& robot, int leg);

  int leg() const { return leg_; }
  /// Theta_L = leg * 60 degrees, radians.
  double mount_angle() const { return mount_angle_; }
  /// Hip frame origin in the centre frame (rows 1-2 of Table I).
  const Eigen::Vector3d& hip_position() const { return hip_; }

  /// The eight rows of Table I for joint angles q. `as_printed` uses the paper's last row
  /// (Theta1 - Theta_L) instead of the corrected one.
  std::array<DhRow, 8> TableRows(const JointVector& q, bool as_printed = false) const;
  /// Product of TableRows: the foot frame F in the centre frame.
  Eigen::Isometry3d FootFrame(const JointVector& q, bool as_printed = false) const;

  /// Foot centre in the centre frame (closed form, equal to FootFrame().translation()).
  Eigen::Vector3d FootPosition(const JointVector& q) const;
  /// d FootPosition / d q, analytic 3x3.
  Eigen::Matrix3d Jacobian(const JointVector& q) const;
  /// Both at once (shares the trigonometry).
  void FootPositionAndJacobian(const JointVector& q, Eigen::Vector3d* foot,
                               Eigen::Matrix3d* jacobian) const;

  struct IkResult {
    JointVector q = JointVector::Zero();
    bool reachable = false;  // within the leg's reach and the joint limits
  };
  /// Closed-form inverse kinematics for a foot position in the centre frame, choosing the
  /// knee-up branch (femur above the tibia, as TigerBug stands). When the point is out of
  /// reach the result is the nearest stretched/folded pose, clamped to the limits, with
  /// reachable = false. Never returns non-finite angles for finite input.
  IkResult InverseKinematics(const Eigen::Vector3d& foot) const;

  /// Clamps q to the joint limits; returns a bit mask of the clamped joints (bit j = joint j).
  int ClampToLimits(JointVector* q) const;
  bool WithinLimits(const JointVector& q) const;

  const JointVector& joint_min() const { return min_; }
  const JointVector& joint_max() const { return max_; }

 private:
  int leg_;
  double mount_angle_;
  double l1_, l2_, l3_, l4_, l5_, l6_;
  Eigen::Vector3d hip_;
  JointVector min_, max_;
};

/// The six legs of a robot.
class RobotKinematics {
 public:
  explicit RobotKinematics(const RobotDescription& robot);
  const LegKinematics& leg(int i) const { return legs_[i]; }
  const RobotDescription& robot() const { return robot_; }

 private:
  RobotDescription robot_;
  std::array<LegKinematics, kNumLegs> legs_;
};

}  // namespace hexapod
