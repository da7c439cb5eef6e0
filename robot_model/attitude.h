#pragma once

// Attitude angles of a unit quaternion, for every tool that shows or measures a body's
// orientation. Pure.

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

namespace hexapod {

/// Roll, pitch, yaw (rad, Z-Y-X convention) of the unit quaternion [w, x, y, z].
inline std::array<double, 3> RollPitchYaw(const double q[4]) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  const double pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
  const double yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return {roll, pitch, yaw};
}

/// Tilt (rad, 0..pi): the angle between the body's z axis and the world's.
inline double Tilt(const double q[4]) {
  // Body z in the world: third column of R(q); its z component is 1 - 2(x^2 + y^2).
  const double zz = 1 - 2 * (q[1] * q[1] + q[2] * q[2]);
  return std::acos(std::clamp(zz, -1.0, 1.0));
}

/// The same of an Eigen quaternion.
inline std::array<double, 3> RollPitchYaw(const Eigen::Quaterniond& q) {
  const double wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
  return RollPitchYaw(wxyz);
}
inline double Tilt(const Eigen::Quaterniond& q) {
  const double wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
  return Tilt(wxyz);
}

}  // namespace hexapod
