#include "gait_controller/touchdown.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "gait_controller/gait_core.h"

namespace hexapod::gait {
void GaitCore::SetMeasured(const LegJointArray* q) {
  s_.have_measured = q != nullptr;
  if (q) s_.measured = *q;
}

std::optional<Eigen::Vector3d> PlaneThrough(const FootArray& points,
                                            const std::array<bool, kNumLegs>& use) {
  int n = 0;
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (int i = 0; i < kNumLegs; ++i) {
    if (!use[i]) continue;
    const Eigen::Vector3d row(1, points[i].x(), points[i].y());
    ata += row * row.transpose();
    atb += row * points[i].z();
    ++n;
  }
  if (n < 3 || !(std::abs(ata.determinant()) > 1e-12)) return std::nullopt;
  return Eigen::Vector3d(ata.ldlt().solve(atb));
}

std::array<double, kNumLegs> MeasuredClearance(const RobotKinematics& kin,
                                               const LegJointArray& measured,
                                               const std::array<bool, kNumLegs>& stance) {
  FootArray feet;
  for (int i = 0; i < kNumLegs; ++i) feet[i] = kin.leg(i).FootPosition(measured[i]);
  std::array<double, kNumLegs> out;
  out.fill(std::numeric_limits<double>::quiet_NaN());
  const std::optional<Eigen::Vector3d> plane = PlaneThrough(feet, stance);  // z = a + b x + c y
  if (!plane) return out;
  for (int i = 0; i < kNumLegs; ++i) out[i] = feet[i].z() - PlaneHeightAt(*plane, feet[i]);
  return out;
}

bool GaitCore::AwaitTouchdown() {
  if (model_.config.touchdown_timeout_ticks == 0 || !s_.have_measured) return false;
  std::array<bool, kNumLegs> stance;
  for (int i = 0; i < kNumLegs; ++i) stance[i] = !s_.swing.legs[i] && !s_.failed[i];
  const std::array<double, kNumLegs> clearance = MeasuredClearance(model_.kin, s_.measured, stance);
  bool landed = true;
  for (int i = 0; i < kNumLegs; ++i) {
    if (!s_.swing.legs[i]) continue;
    // Without a plane (fewer than three feet planted): against the commanded touch-down point.
    const double above = std::isfinite(clearance[i])
                             ? clearance[i]
                             : model_.kin.leg(i).FootPosition(s_.measured[i]).z() - Foot(i).z();
    if (!(above <= model_.config.touchdown_tolerance_m)) landed = false;
  }
  if (landed) return false;
  if (s_.touchdown_waited >= model_.config.touchdown_timeout_ticks) {
    ++s_.touchdown_timeout_count;
    return false;
  }
  return true;
}

}  // namespace hexapod::gait
