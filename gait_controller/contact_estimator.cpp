#include "gait_controller/contact_estimator.h"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hexapod::gait {

void ContactConfig::Validate() const {
  if (!(std::isfinite(touchdown_share) && touchdown_share > 0 && touchdown_share < 10))
    throw std::invalid_argument("contact touchdown_share = " + std::to_string(touchdown_share));
  if (!(std::isfinite(liftoff_share) && liftoff_share >= 0 && liftoff_share < touchdown_share))
    throw std::invalid_argument("contact liftoff_share = " + std::to_string(liftoff_share) +
                                " (must be below touchdown_share)");
}

ContactEstimator::ContactEstimator(const RobotKinematics& kin, const ContactConfig& config)
    : kin_(kin), config_(config) {
  config_.Validate();
  constexpr double kGravity = 9.81;
  foot_share_n_ = kin.robot().TotalMassKg() * kGravity / kNumLegs;
}

void ContactEstimator::Update(const std::array<double, kNumJoints>& position,
                              const std::array<double, kNumJoints>& effort,
                              const std::array<bool, kNumJoints>& valid) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    JointVector q, tau;
    bool ok = true;
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const int i = JointIndex(leg, j);
      ok = ok && valid[i] && std::isfinite(position[i]) && std::isfinite(effort[i]);
      q[j] = position[i];
      tau[j] = effort[i];
    }
    if (!ok) continue;
    const Eigen::FullPivLU<Eigen::Matrix3d> jt(kin_.leg(leg).Jacobian(q).transpose());
    if (!jt.isInvertible()) continue;  // a singular pose says nothing about the force
    const Eigen::Vector3d force = -jt.solve(tau);
    share_[leg] = force.z() / foot_share_n_;
    if (contact_[leg] && share_[leg] < config_.liftoff_share) contact_[leg] = false;
    if (!contact_[leg] && share_[leg] > config_.touchdown_share) contact_[leg] = true;
  }
}

}  // namespace hexapod::gait
