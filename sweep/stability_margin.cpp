// Support polygon and centre of mass for the static stability margin (sweep/stability_margin.h).
#include "sweep/stability_margin.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexapod::sweep {
namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Andrew's monotone chain: the hull counter-clockwise, without collinear points.
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);
  return hull;
}

double SegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

double StabilityMargin(const std::vector<Eigen::Vector2d>& support, const Eigen::Vector2d& point) {
  if (support.empty()) return -std::numeric_limits<double>::infinity();
  const std::vector<Eigen::Vector2d> hull = ConvexHull(support);
  if (hull.size() == 1) return -(hull[0] - point).norm();
  double nearest = std::numeric_limits<double>::infinity();
  bool inside = hull.size() >= 3;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    nearest = std::min(nearest, SegmentDistance(a, b, point));
    if (Cross(a, b, point) < 0) inside = false;
  }
  return inside ? nearest : -nearest;
}

Eigen::Vector3d CentreOfMass(const RobotDescription& robot, const sim::OdeModel& model) {
  Eigen::Vector3d sum = robot.body_mass_kg * model.BodyPose().position;
  double mass = robot.body_mass_kg;
  const std::array<double, 3> link_mass = {robot.coxa.mass_kg, robot.femur.mass_kg,
                                           robot.tibia.mass_kg};
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int link = 0; link < 3; ++link) {
      sum += link_mass[link] * model.LinkPose(leg, link).position;
      mass += link_mass[link];
    }
  return sum / mass;
}

}  // namespace hexapod::sweep
