#pragma once

// Body levelling from the IMU: a PI controller on the body's roll and pitch. The IMU's
// attitude is the ground's tilt plus the body offset the controller commands, so the
// correction that makes the measured attitude equal the operator's commanded roll and pitch
// is minus the ground's tilt; the integral finds it, the proportional term speeds it up.
// Teleop body commands add on top: with levelling the operator's roll and pitch are relative
// to level, not to the ground. The correction and its integral stay inside the body's
// rotation limits less the operator's offset (no wind-up). Without a fresh IMU sample (none
// yet, rejected as non-finite or out of range, or older than the timeout) the correction is
// held where it is and the held ticks are counted. Pure: one Step per control tick.

#include <array>
#include <cstdint>
#include <optional>

namespace hexapod::gait {

enum class LevelMode {
  kOff,    // the paper's body: parallel to the feet on the ground (GaitCore::GroundPlaneAttitude)
  kLevel,  // roll and pitch from the IMU held level (plus the operator's offset)
};

struct LevellingConfig {
  LevelMode mode = LevelMode::kOff;
  double kp = 0.3;            // correction per radian of error
  double ki_per_s = 3.0;      // integral gain, 1/s
  int imu_timeout_ticks = 5;  // an IMU sample older than this many ticks is stale (>= 1)
  /// Throws std::invalid_argument naming the field.
  void Validate() const;
};

/// Roll and pitch, radians.
using RollPitch = std::array<double, 2>;

class BodyLeveller {
 public:
  /// `dt_s` the control period; `limit_rad` the body's |roll| and |pitch| limits.
  BodyLeveller(const LevellingConfig& config, double dt_s, RollPitch limit_rad);

  /// One tick: `attitude` the IMU's roll and pitch when a fresh sample is in (nullopt: hold),
  /// `operator_offset` the roll and pitch the operator commands. Returns the correction to
  /// add to the body offset (zero when off).
  RollPitch Step(const std::optional<RollPitch>& attitude, const RollPitch& operator_offset);
  /// Back to no correction (start-up, sitting down, e-stop resume).
  void Reset();

  const RollPitch& correction() const { return correction_; }
  int64_t held_ticks() const { return held_ticks_; }  // ticks held for want of an IMU sample
  const LevellingConfig& config() const { return config_; }

 private:
  LevellingConfig config_;
  double dt_s_;
  RollPitch limit_rad_;
  RollPitch integral_{};
  RollPitch correction_{};
  int64_t held_ticks_ = 0;
};

}  // namespace hexapod::gait
