#include "gait_controller/body_levelling.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hexapod::gait {

void LevellingConfig::Validate() const {
  auto check = [](bool ok, const char* field, double value) {
    if (!ok) throw std::invalid_argument(std::string(field) + " = " + std::to_string(value));
  };
  check(std::isfinite(kp) && kp >= 0 && kp <= 10, "level_kp", kp);
  check(std::isfinite(ki_per_s) && ki_per_s >= 0 && ki_per_s <= 100, "level_ki", ki_per_s);
  check(imu_timeout_ticks >= 1 && imu_timeout_ticks <= 10000, "level_imu_timeout_ticks",
        imu_timeout_ticks);
}

BodyLeveller::BodyLeveller(const LevellingConfig& config, double dt_s, RollPitch limit_rad)
    : config_(config), dt_s_(dt_s), limit_rad_(limit_rad) {}

RollPitch BodyLeveller::Step(const std::optional<RollPitch>& attitude,
                             const RollPitch& operator_offset) {
  if (config_.mode == LevelMode::kOff) return correction_;
  if (!attitude) {
    ++held_ticks_;
    return correction_;
  }
  for (int a = 0; a < 2; ++a) {
    // The room the operator's offset leaves inside the limit.
    const double lo = -limit_rad_[a] - operator_offset[a];
    const double hi = limit_rad_[a] - operator_offset[a];
    const double error = operator_offset[a] - (*attitude)[a];
    integral_[a] = std::clamp(integral_[a] + config_.ki_per_s * error * dt_s_, lo, hi);
    correction_[a] = std::clamp(config_.kp * error + integral_[a], lo, hi);
  }
  return correction_;
}

void BodyLeveller::Reset() {
  integral_ = {};
  correction_ = {};
}

}  // namespace hexapod::gait
