#include "gait_controller/controller_config.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hexapod::gait {

ControllerConfig ControllerConfig::FromDescription(const RobotDescription& robot) {
  ControllerConfig c;
  c.core = GaitCoreConfig::FromDescription(robot);
  c.SetTimeouts(0.5, 0.5);
  return c;
}

namespace {
int TicksOf(double seconds, double rate_hz) {
  return static_cast<int>(std::lround(seconds * rate_hz));
}
}  // namespace

void ControllerConfig::SetDeadman(double seconds) {
  deadman_ticks = std::max(1, TicksOf(seconds, core.control_rate_hz));
}

void ControllerConfig::SetStartupWindow(double seconds) {
  startup_window_ticks = std::max(0, TicksOf(seconds, core.control_rate_hz));
}

void ControllerConfig::SetTouchdownTimeout(double seconds) {
  core.touchdown_timeout_ticks = std::max(0, TicksOf(seconds, core.control_rate_hz));
}

void ControllerConfig::SetLevelImuTimeout(double seconds) {
  levelling.imu_timeout_ticks = std::max(1, TicksOf(seconds, core.control_rate_hz));
}

void ControllerConfig::SetTimeouts(double deadman_s, double startup_window_s) {
  SetDeadman(deadman_s);
  SetStartupWindow(startup_window_s);
}

void ControllerConfig::Validate() const {
  core.Validate();
  levelling.Validate();
  contact.Validate();
  if (deadman_ticks < 1) throw std::invalid_argument("deadman timeout must be at least one tick");
  if (startup_window_ticks < 0) throw std::invalid_argument("start-up window must be >= 0 ticks");
  if (controller_id == 0) throw std::invalid_argument("controller id 0 is no controller's");
  for (double v : {standing_tolerance_rad, resume_tolerance_rad, sane_walk_m, sane_speed_m_s,
                   sane_rate_rad_s, sane_length_m})
    if (!(std::isfinite(v) && v >= 0))
      throw std::invalid_argument("controller tolerances and ranges must be >= 0");
}

}  // namespace hexapod::gait
