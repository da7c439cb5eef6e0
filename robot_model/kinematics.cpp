#include "robot_model/kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hexapod {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kHalfPi = std::numbers::pi / 2;

double WrapToPi(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a;
}

std::array<LegKinematics, kNumLegs> MakeLegs(const RobotDescription& robot) {
  return {LegKinematics(robot, 0), LegKinematics(robot, 1), LegKinematics(robot, 2),
          LegKinematics(robot, 3), LegKinematics(robot, 4), LegKinematics(robot, 5)};
}

}  // namespace

Eigen::Isometry3d DhTransform(const DhRow& row) {
  const double ct = std::cos(row.theta), st = std::sin(row.theta);
  const double ca = std::cos(row.alpha), sa = std::sin(row.alpha);
  Eigen::Matrix4d m;
  m << ct, -st * ca, st * sa, row.a * ct,  //
      st, ct * ca, -ct * sa, row.a * st,   //
      0, sa, ca, row.d,                    //
      0, 0, 0, 1;
  return Eigen::Isometry3d(m);
}

LegKinematics::LegKinematics(const RobotDescription& robot, int leg)
    : leg_(leg),
      mount_angle_(leg * kPi / 3.0),
      l1_(robot.L(1)),
      l2_(robot.L(2)),
      l3_(robot.L(3)),
      l4_(robot.L(4)),
      l5_(robot.L(5)),
      l6_(robot.L(6)) {
  hip_ = Eigen::Vector3d(l1_ * std::cos(mount_angle_), l1_ * std::sin(mount_angle_), -l2_);
  for (int j = 0; j < 3; ++j) {
    min_[j] = robot.joint_min_rad[j];
    max_[j] = robot.joint_max_rad[j];
  }
}

std::array<DhRow, 8> LegKinematics::TableRows(const JointVector& q, bool as_printed) const {
  const double t1 = q[0], t2 = q[1], t3 = q[2];
  const double last = as_printed ? t1 - mount_angle_ : -(t1 + mount_angle_);
  return {{{mount_angle_, 0, l1_, 0},
           {0, -l2_, 0, 0},
           {t1, 0, l3_, kHalfPi},
           {t2, 0, l4_, 0},
           {t3 - kHalfPi, 0, l5_, 0},
           {-kHalfPi, 0, l6_, 0},
           {kPi - t2 - t3, 0, 0, -kHalfPi},
           {last, 0, 0, 0}}};
}

Eigen::Isometry3d LegKinematics::FootFrame(const JointVector& q, bool as_printed) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (const DhRow& row : TableRows(q, as_printed)) t = t * DhTransform(row);
  return t;
}

Eigen::Vector3d LegKinematics::FootPosition(const JointVector& q) const {
  const double psi = mount_angle_ + q[0];
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double c23 = std::cos(q[1] + q[2]), s23 = std::sin(q[1] + q[2]);
  const double rho = l3_ + l4_ * c2 + l5_ * s23 - l6_ * c23;
  const double h = l4_ * s2 - l5_ * c23 - l6_ * s23;
  return hip_ + Eigen::Vector3d(rho * std::cos(psi), rho * std::sin(psi), h);
}

void LegKinematics::FootPositionAndJacobian(const JointVector& q, Eigen::Vector3d* foot,
                                            Eigen::Matrix3d* jacobian) const {
  const double psi = mount_angle_ + q[0];
  const double cp = std::cos(psi), sp = std::sin(psi);
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double c23 = std::cos(q[1] + q[2]), s23 = std::sin(q[1] + q[2]);
  const double rho = l3_ + l4_ * c2 + l5_ * s23 - l6_ * c23;
  const double h = l4_ * s2 - l5_ * c23 - l6_ * s23;
  // d(rho, h)/d(Theta2, Theta3): the planar two-link part.
  const double drho3 = l5_ * c23 + l6_ * s23;
  const double dh3 = l5_ * s23 - l6_ * c23;
  const double drho2 = -l4_ * s2 + drho3;
  const double dh2 = l4_ * c2 + dh3;
  if (foot) *foot = hip_ + Eigen::Vector3d(rho * cp, rho * sp, h);
  if (jacobian) {
    *jacobian << -rho * sp, drho2 * cp, drho3 * cp,  //
        rho * cp, drho2 * sp, drho3 * sp,            //
        0, dh2, dh3;
  }
}

Eigen::Matrix3d LegKinematics::Jacobian(const JointVector& q) const {
  Eigen::Matrix3d j;
  FootPositionAndJacobian(q, nullptr, &j);
  return j;
}

LegKinematics::IkResult LegKinematics::InverseKinematics(const Eigen::Vector3d& foot) const {
  IkResult out;
  if (!foot.allFinite()) {
    out.q = (min_ + max_) / 2;
    return out;
  }
  const Eigen::Vector3d rel = foot - hip_;
  const double rho = std::hypot(rel.x(), rel.y());
  bool reachable = true;
  // Over the hip axis the hip angle is undefined: keep it at zero.
  double t1 = rho > 1e-9 ? WrapToPi(std::atan2(rel.y(), rel.x()) - mount_angle_) : 0.0;

  // Planar two-link problem from the knee axis: femur L4, and the rigid tibia+foot of
  // length le whose direction lags (Theta2 + Theta3 - 90 deg) by beta.
  const double x = rho - l3_, z = rel.z();
  const double le = std::hypot(l5_, l6_);
  const double beta = std::atan2(l6_, l5_);
  double d = std::hypot(x, z);
  double cg = (d * d - l4_ * l4_ - le * le) / (2 * l4_ * le);
  if (cg > 1 || cg < -1 || d < 1e-12) {
    reachable = false;
    cg = std::clamp(cg, -1.0, 1.0);
  }
  const double gamma = -std::acos(cg);  // knee-up branch: tibia folds below the femur
  const double t2 = std::atan2(z, x) - std::atan2(le * std::sin(gamma), l4_ + le * std::cos(gamma));
  const double t3 = gamma + kHalfPi + beta;
  out.q = JointVector(t1, WrapToPi(t2), WrapToPi(t3));
  if (ClampToLimits(&out.q) != 0) reachable = false;
  out.reachable = reachable;
  return out;
}

int LegKinematics::ClampToLimits(JointVector* q) const {
  int mask = 0;
  for (int j = 0; j < 3; ++j) {
    double v = (*q)[j];
    if (!std::isfinite(v)) {
      v = std::clamp(0.0, min_[j], max_[j]);
      mask |= 1 << j;
    } else if (v < min_[j]) {
      v = min_[j];
      mask |= 1 << j;
    } else if (v > max_[j]) {
      v = max_[j];
      mask |= 1 << j;
    }
    (*q)[j] = v;
  }
  return mask;
}

bool LegKinematics::WithinLimits(const JointVector& q) const {
  for (int j = 0; j < 3; ++j)
    if (!(q[j] >= min_[j] && q[j] <= max_[j])) return false;
  return true;
}

RobotKinematics::RobotKinematics(const RobotDescription& robot)
    : robot_(robot), legs_(MakeLegs(robot)) {}

}  // namespace hexapod
