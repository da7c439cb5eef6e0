#include "gait_controller/gait_core_config.h"

#include <cmath>
#include <stdexcept>

#include "gait_controller/gait_table.h"

namespace hexapod::gait {

bool MotionCommand::IsNeutral() const {
  return walk_m.isZero(0) && yaw_rate == 0 && body_velocity.isZero(0) && body_rate.isZero(0);
}

GaitCoreConfig GaitCoreConfig::FromDescription(const RobotDescription& robot) {
  GaitCoreConfig c;
  c.control_rate_hz = robot.gait.control_rate_hz;
  c.gait.name = robot.gait.name;
  c.gait.stride_m = robot.gait.stride_m;
  c.gait.foot_height_m = robot.gait.foot_height_m;
  c.gait.k_max = robot.gait.k_max;
  c.stand_rise_ticks =
      std::max(1, static_cast<int>(std::lround(robot.gait.stand_duration_s * c.control_rate_hz)));
  c.ik.max_joint_step_rad = robot.servo.no_load_speed_rad_s / c.control_rate_hz;
  // The joint-space ramp runs at a quarter of the servo's speed: it moves an unloaded leg.
  c.ramp_step_rad = 0.25 * c.ik.max_joint_step_rad;
  c.touchdown_timeout_ticks =
      std::max(1, static_cast<int>(std::lround(kDefaultTouchdownTimeoutS * c.control_rate_hz)));
  return c;
}

void GaitCoreConfig::Validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  auto positive = [&](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0))
      fail(std::string(name) + " must be a positive number, got " + std::to_string(v));
  };
  positive(control_rate_hz, "control rate (Hz)");
  positive(ik.sigma_threshold, "ik.sigma_threshold");
  positive(ik.max_damping, "ik.max_damping");
  positive(ik.max_joint_step_rad, "ik.max_joint_step_rad");
  positive(gait.stride_m, "gait stride (m)");
  positive(gait.foot_height_m, "gait foot height (m)");
  positive(max_body_speed_m_s, "max body speed (m/s)");
  positive(max_body_rate_rad_s, "max body rate (rad/s)");
  positive(max_yaw_rate_rad_s, "max yaw rate (rad/s)");
  positive(ramp_step_rad, "ramp step (rad)");
  if (GaitByName(gait.name) == nullptr)
    fail("unknown gait '" + gait.name + "' (pair, tripod or wave)");
  if (gait.k_max < 1 || gait.k_max > 10000)
    fail("k_max must be in 1..10000, got " + std::to_string(gait.k_max));
  if (stand_rise_ticks < 1) fail("stand rise ticks must be >= 1");
  if (touchdown_timeout_ticks < 0 || touchdown_timeout_ticks > 10000)
    fail("touch-down timeout must be in 0..10000 ticks, got " +
         std::to_string(touchdown_timeout_ticks));
  positive(touchdown_tolerance_m, "touch-down tolerance (m)");
  if (!(recentre_step_fraction >= 0 && recentre_step_fraction <= 10))
    fail("recentre step fraction must be in 0..10, got " + std::to_string(recentre_step_fraction));
  for (double v :
       {failed_leg_lift_m, failed_leg_speed_m_s, support_shift_speed_m_s, support_shift_factor})
    if (!(std::isfinite(v) && v >= 0 && v <= 10))
      fail("failed-leg lift, speeds and shift factor must be in 0..10");
  if (!(std::isfinite(failed_body_raise_m) && std::abs(failed_body_raise_m) <= 0.1))
    fail("failed-leg body raise must be in -0.1..0.1 m");
  if (!(std::isfinite(search_depth_m) && search_depth_m >= 0 && search_depth_m <= 0.2))
    fail("search depth must be in 0..0.2 m, got " + std::to_string(search_depth_m));
  if (!(std::isfinite(search_speed_m_s) && search_speed_m_s > 0 && search_speed_m_s <= 2))
    fail("search speed must be in (0, 2] m/s, got " + std::to_string(search_speed_m_s));
}

}  // namespace hexapod::gait
