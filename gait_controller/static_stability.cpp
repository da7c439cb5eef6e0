#include "gait_controller/static_stability.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace hexapod::gait {
namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain: the hull counter-clockwise, collinear points dropped.
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

double SegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

double StaticStabilityMargin(const std::vector<Eigen::Vector2d>& support,
                             const Eigen::Vector2d& com) {
  if (support.empty()) return -std::numeric_limits<double>::infinity();
  const std::vector<Eigen::Vector2d> hull = ConvexHull(support);
  const size_t n = hull.size();
  double nearest = std::numeric_limits<double>::infinity();
  bool inside = n >= 3;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % n];
    nearest = std::min(nearest, SegmentDistance(a, b, com));
    if (n >= 3 && Cross(a, b, com) <= 0) inside = false;
  }
  if (n == 1) nearest = (hull[0] - com).norm();
  return inside ? nearest : -nearest;
}

Eigen::Vector3d CentreOfMass(const RobotKinematics& kin, const LegJointArray& q) {
  const RobotDescription& r = kin.robot();
  const double l3 = r.link_m[2], l4 = r.link_m[3], l5 = r.link_m[4];
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // kg m; the body's own is zero
  double mass = r.body_mass_kg;
  for (int i = 0; i < kNumLegs; ++i) {
    const LegKinematics& leg = kin.leg(i);
    const double psi = leg.mount_angle() + q[i][0];
    const Eigen::Vector3d out(std::cos(psi), std::sin(psi), 0), up = Eigen::Vector3d::UnitZ();
    const double s2 = std::sin(q[i][1]), c2 = std::cos(q[i][1]);
    const double s23 = std::sin(q[i][1] + q[i][2]), c23 = std::cos(q[i][1] + q[i][2]);
    const Eigen::Vector3d hip = leg.hip_position();
    const Eigen::Vector3d knee = hip + l3 * out;
    const Eigen::Vector3d ankle = knee + l4 * (c2 * out + s2 * up);
    const Eigen::Vector3d bend = ankle + l5 * (s23 * out - c23 * up);
    moment += r.coxa.mass_kg * 0.5 * (hip + knee) + r.femur.mass_kg * 0.5 * (knee + ankle) +
              r.tibia.mass_kg * 0.5 * (ankle + bend);
    mass += r.coxa.mass_kg + r.femur.mass_kg + r.tibia.mass_kg;
  }
  return moment / mass;
}

double CommandedStabilityMargin(const RobotKinematics& kin, const LegJointArray& q,
                                const FootArray& feet, const std::array<bool, kNumLegs>& support,
                                const Eigen::Isometry3d& to_neutral) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < kNumLegs; ++i)
    if (support[i]) points.push_back((to_neutral * feet[i]).head<2>());
  return StaticStabilityMargin(points, (to_neutral * CentreOfMass(kin, q)).head<2>());
}

}  // namespace hexapod::gait
