#include "gait_controller/input_guard.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gait_controller/gait_table.h"

namespace hexapod::gait {
namespace {

template <size_t N>
bool AllFinite(const std::array<double, N>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

template <size_t N>
double MaxAbs(const std::array<double, N>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace

std::optional<std::string> TeleopProblem(const TeleopInput& m, const ControllerConfig& config) {
  if (m.sender.empty()) return "teleop_no_sender";
  if (m.seq < 0) return "teleop_bad_seq";
  const std::array<double, 11> values = {m.walk_m[0],
                                         m.walk_m[1],
                                         m.yaw_rate_rad_s,
                                         m.body_velocity_m_s[0],
                                         m.body_velocity_m_s[1],
                                         m.body_velocity_m_s[2],
                                         m.body_rate_rad_s[0],
                                         m.body_rate_rad_s[1],
                                         m.body_rate_rad_s[2],
                                         m.stride_m,
                                         m.foot_height_m};
  if (!AllFinite(values)) return "teleop_non_finite";
  if (std::hypot(m.walk_m[0], m.walk_m[1]) > config.sane_walk_m ||
      MaxAbs(m.body_velocity_m_s) > config.sane_speed_m_s ||
      std::abs(m.yaw_rate_rad_s) > config.sane_rate_rad_s ||
      MaxAbs(m.body_rate_rad_s) > config.sane_rate_rad_s || m.stride_m > config.sane_length_m ||
      m.foot_height_m > config.sane_length_m || m.k_max > 10000)
    return "teleop_out_of_range";
  if (!m.gait_name.empty() && GaitByName(m.gait_name) == nullptr) return "teleop_unknown_gait";
  if (m.mode_request < static_cast<int8_t>(ModeRequest::kNone) ||
      m.mode_request > static_cast<int8_t>(ModeRequest::kReset))
    return "teleop_bad_mode";
  return std::nullopt;
}

std::optional<std::string> JointMeasurementProblem(const JointMeasurement& m) {
  if (m.source != static_cast<int8_t>(JointSource::kSim) &&
      m.source != static_cast<int8_t>(JointSource::kHardware))
    return "joint_state_bad_source";
  // The values of the joints marked valid: a joint not read this cycle carries NaN by the
  // servo driver's convention, and makes the state incomplete, not malformed.
  for (int i = 0; i < kNumJoints; ++i) {
    if (!m.valid[i]) continue;
    if (!std::isfinite(m.position[i]) || !std::isfinite(m.velocity[i]) ||
        !std::isfinite(m.effort[i]))
      return "joint_state_non_finite";
  }
  for (int i = 0; i < kNumJoints; ++i) {
    if (m.valid[i] && std::abs(m.position[i]) > 2 * std::numbers::pi)
      return "joint_state_out_of_range";
  }
  return std::nullopt;
}

std::optional<std::string> ImuProblem(const ImuMeasurement& m) {
  if (!AllFinite(m.accel_m_s2) || !AllFinite(m.gyro_rad_s) || !AllFinite(m.orientation) ||
      !AllFinite(m.magnetic) || !std::isfinite(m.compass_heading_rad))
    return "imu_non_finite";
  const double qn =
      std::sqrt(m.orientation[0] * m.orientation[0] + m.orientation[1] * m.orientation[1] +
                m.orientation[2] * m.orientation[2] + m.orientation[3] * m.orientation[3]);
  if (std::abs(qn - 1.0) > 0.1) return "imu_out_of_range";
  return std::nullopt;
}

}  // namespace hexapod::gait
