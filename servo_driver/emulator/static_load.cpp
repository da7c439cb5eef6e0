#include "servo_driver/emulator/static_load.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "servo_driver/control_table.h"

namespace hexapod::servo::emu {
namespace {

constexpr double kGravity = 9.81;

}  // namespace

StaticLoad::StaticLoad(const RobotDescription& robot, const Calibration& calibration)
    : calibration_(calibration),
      weight_n_(robot.TotalMassKg() * kGravity),
      friction_(robot.ground_friction),
      link_weights_(robot) {
  for (int leg = 0; leg < kNumLegs; ++leg) legs_.emplace_back(robot, leg);
}

std::array<double, kNumJoints> StaticLoad::JointTorques(
    const std::array<double, kNumJoints>& q) const {
  std::array<Eigen::Vector3d, kNumLegs> foot;
  std::array<Eigen::Matrix3d, kNumLegs> jacobian;
  double lowest = 1e9;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const JointVector ql(q[JointIndex(leg, 0)], q[JointIndex(leg, 1)], q[JointIndex(leg, 2)]);
    legs_[leg].FootPositionAndJacobian(ql, &foot[leg], &jacobian[leg]);
    lowest = std::min(lowest, foot[leg].z());
  }
  // Each foot's share of the weight fades out over kSupportBand above the lowest foot, so
  // the load moves over as a foot lands or lifts instead of jumping.
  std::vector<int> down;
  std::vector<double> share;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double w = 1.0 - (foot[leg].z() - lowest) / kSupportBand;
    if (w > 0) {
      down.push_back(leg);
      share.push_back(w);
    }
  }
  // Vertical forces f with sum f = W and sum f (x, y) = 0 (the weight over the origin), the
  // smallest in the sense sum f^2 / share; a foot cannot pull.
  const int n = static_cast<int>(down.size());
  Eigen::MatrixXd a(3, n);
  Eigen::VectorXd w(n);
  for (int k = 0; k < n; ++k) {
    a.col(k) << 1.0, foot[down[k]].x(), foot[down[k]].y();
    w(k) = share[k];
  }
  const Eigen::Matrix3d aw = a * w.asDiagonal() * a.transpose();
  const Eigen::Vector3d lambda =
      aw.completeOrthogonalDecomposition().solve(Eigen::Vector3d(weight_n_, 0, 0));
  const Eigen::VectorXd f = w.asDiagonal() * a.transpose() * lambda;
  std::array<double, kNumJoints> tau{};
  link_weights_.AddTo(q, &tau);  // the links' own weight
  for (int k = 0; k < n; ++k) {
    const double fz = std::max(0.0, f(k));
    if (!std::isfinite(fz)) continue;
    // Friction holds the foot where it is: as the servos give (each the same stiffness), the
    // foot may only sink, so the force is along (J J^T)^-1 z, its horizontal part within the
    // friction cone.
    const Eigen::Matrix3d& jac = jacobian[down[k]];
    Eigen::Vector3d dir =
        (jac * jac.transpose()).completeOrthogonalDecomposition().solve(Eigen::Vector3d::UnitZ());
    Eigen::Vector3d force(0, 0, fz);
    if (dir.z() > 1e-9 && dir.allFinite()) {
      force = fz * dir / dir.z();
      const double horizontal = force.head<2>().norm();
      if (horizontal > friction_ * fz) force.head<2>() *= friction_ * fz / horizontal;
    }
    const Eigen::Vector3d t = jac.transpose() * force;
    for (int j = 0; j < kJointsPerLeg; ++j) tau[JointIndex(down[k], j)] += t(j);
  }
  return tau;
}

std::array<double, kNumJoints> StaticLoad::ServoTorques(
    const std::array<double, kNumJoints>& ticks) const {
  std::array<double, kNumJoints> q{};
  for (int j = 0; j < kNumJoints; ++j) {
    q[j] = calibration_.joints[j].TicksToRad(std::llround(ticks[j]));
  }
  return HornTorquesOf(calibration_, JointTorques(q));
}

}  // namespace hexapod::servo::emu
