#include "servo_driver/emulator/dynamic_load.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "servo_driver/control_table.h"

namespace hexapod::servo::emu {
namespace {

constexpr double kGravity = 9.81;

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(),  //
      v.z(), 0, -v.x(),   //
      -v.y(), v.x(), 0;
  return s;
}

}  // namespace

DynamicLoad::DynamicLoad(const RobotDescription& robot, const Calibration& calibration)
    : DynamicLoad(robot, calibration, Params{}) {}

DynamicLoad::DynamicLoad(const RobotDescription& robot, const Calibration& calibration,
                         const Params& params)
    : calibration_(calibration),
      params_(params),
      weight_n_(robot.TotalMassKg() * kGravity),
      friction_(robot.ground_friction),
      radius_(robot.foot_radius_m),
      link_weights_(robot) {
  for (int leg = 0; leg < kNumLegs; ++leg) legs_.emplace_back(robot, leg);
}

void DynamicLoad::Settle(const std::array<Eigen::Vector3d, kNumLegs>& foot) {
  // Level, the heading kept; down on the lowest foot.
  const Eigen::Vector3d x = body_.linear().col(0);
  const Eigen::Matrix3d level =
      Eigen::AngleAxisd(std::atan2(x.y(), x.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  double lowest = 1e9;
  for (const auto& f : foot) lowest = std::min(lowest, (level * f).z());
  Eigen::Vector3d position = body_.translation();
  position.z() = radius_ - lowest;
  body_.linear() = level;
  body_.translation() = position;
  body_turn_ = Eigen::Vector3d::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Eigen::Vector3d w = body_ * foot[leg];
    feet_[leg].pinned = w.z() - radius_ < kSettleBand;
    feet_[leg].anchor = Eigen::Vector3d(w.x(), w.y(), radius_);
    feet_[leg].force.setZero();
  }
}

bool DynamicLoad::FitBody(const std::array<Eigen::Vector3d, kNumLegs>& foot) {
  const Eigen::Vector3d k(params_.tangential_stiffness_n_m, params_.tangential_stiffness_n_m,
                          params_.normal_stiffness_n_m);
  const Eigen::Matrix3d r = body_.linear();
  Matrix6d h = Matrix6d::Zero();
  Vector6d g = Vector6d::Zero();
  int pinned = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!feet_[leg].pinned) continue;
    ++pinned;
    const Eigen::Vector3d rb = r * foot[leg];
    const Eigen::Vector3d e = feet_[leg].anchor - (rb + body_.translation());
    // d(world foot)/d(turn, shift) = [-[R b]x, I].
    Eigen::Matrix<double, 3, 6> a;
    a.leftCols<3>() = -Skew(rb);
    a.rightCols<3>().setIdentity();
    h += a.transpose() * k.asDiagonal() * a;
    g += a.transpose() * (k.asDiagonal() * e);
  }
  if (pinned < 3) return false;
  g(5) -= weight_n_;  // the weight's potential W z: the body sinks until the springs carry it
  // Feet in a line leave the turn about it free: not a stance.
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(h);
  if (eig.eigenvalues()(0) < 1e-6 * eig.eigenvalues()(5)) return false;
  const Vector6d d = eig.eigenvectors() * (eig.eigenvalues().cwiseInverse().asDiagonal() *
                                           (eig.eigenvectors().transpose() * g));
  const Eigen::Vector3d turn = d.head<3>();
  if (!d.allFinite()) return false;
  Eigen::Quaterniond q(r);
  if (turn.norm() > 0)
    q = Eigen::Quaterniond(Eigen::AngleAxisd(turn.norm(), turn.normalized())) * q;
  body_.linear() = q.normalized().toRotationMatrix();
  body_.translation() += d.tail<3>();
  body_turn_ = turn;
  return true;
}

std::array<double, kNumJoints> DynamicLoad::JointTorques(const std::array<double, kNumJoints>& q) {
  std::array<Eigen::Vector3d, kNumLegs> foot;
  std::array<Eigen::Matrix3d, kNumLegs> jacobian;
  std::array<double, kNumLegs> psi{}, phi{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const JointVector ql(q[JointIndex(leg, 0)], q[JointIndex(leg, 1)], q[JointIndex(leg, 2)]);
    legs_[leg].FootPositionAndJacobian(ql, &foot[leg], &jacobian[leg]);
    psi[leg] = legs_[leg].mount_angle() + ql[0];
    phi[leg] = ql[1] + ql[2];
  }
  if (!started_) {
    Settle(foot);
    FitBody(foot);  // down onto the springs
    started_ = true;
  } else {
    // The pinned feet roll: the sphere turns with the tibia (about the vertical with the hip,
    // about -t with the knee and the ankle) and with the body; its centre moves by radius x
    // the turn about the horizontal.
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!feet_[leg].pinned) continue;
      const Eigen::Vector3d t(-std::sin(psi[leg]), std::cos(psi[leg]), 0);
      const Eigen::Vector3d turn =
          body_turn_ + body_.linear() * (Eigen::Vector3d::UnitZ() * (psi[leg] - last_psi_[leg]) -
                                         t * (phi[leg] - last_phi_[leg]));
      feet_[leg].anchor.x() += radius_ * turn.y();
      feet_[leg].anchor.y() -= radius_ * turn.x();
    }
    if (!FitBody(foot)) {
      Settle(foot);
      FitBody(foot);
    }
  }
  last_psi_ = psi;
  last_phi_ = phi;

  const Eigen::Vector3d k(params_.tangential_stiffness_n_m, params_.tangential_stiffness_n_m,
                          params_.normal_stiffness_n_m);
  std::array<double, kNumJoints> tau{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Foot& f = feet_[leg];
    const Eigen::Vector3d w = body_ * foot[leg];
    if (!f.pinned && w.z() < radius_) {  // touched down
      f.pinned = true;
      f.anchor = Eigen::Vector3d(w.x(), w.y(), radius_);
    }
    f.force.setZero();
    if (!f.pinned) continue;
    Eigen::Vector3d e = f.anchor - w;
    Eigen::Vector3d force = k.cwiseProduct(e);
    if (force.z() < 0) {  // the ground cannot pull: lifted off
      f.pinned = false;
      continue;
    }
    const double along = force.head<2>().norm();
    if (along > friction_ * force.z()) {  // beyond the friction cone: the foot slides
      const double keep = friction_ * force.z() / along;
      force.head<2>() *= keep;
      e.head<2>() *= keep;
      f.anchor.head<2>() = w.head<2>() + e.head<2>();
    }
    f.force = force;
    const Eigen::Vector3d t = jacobian[leg].transpose() * (body_.linear().transpose() * force);
    for (int j = 0; j < kJointsPerLeg; ++j) tau[JointIndex(leg, j)] += t(j);
  }
  link_weights_.AddTo(q, &tau);  // the links' own weight, as in StaticLoad
  return tau;
}

std::array<double, kNumJoints> DynamicLoad::HornTorques(const std::array<double, kNumJoints>& ticks,
                                                        int64_t) {
  std::array<double, kNumJoints> q{};
  for (int j = 0; j < kNumJoints; ++j) {
    const JointCalibration& c = calibration_.joints[j];
    q[j] = (ticks[j] - c.zero_offset_ticks) / (c.direction * c.ticks_per_rad);
  }
  return HornTorquesOf(calibration_, JointTorques(q));
}

}  // namespace hexapod::servo::emu
