#pragma once

// What the emulator asks of a load model (static_load.h, dynamic_load.h): the torque the
// robot's body, legs and the ground put on each servo's horn, from the servos' positions.
// Pure: positions and the time in, torques out; a model may keep state between calls (where
// the feet stand), never a clock, a file or a global.

#include <array>
#include <cstdint>
#include <numbers>

#include "robot_model/description.h"
#include "servo_driver/calibration.h"
#include "servo_driver/control_table.h"

namespace hexapod::servo::emu {

class LoadModel {
 public:
  virtual ~LoadModel() = default;

  /// The torque on each horn (N m, + turns towards more ticks), joint order
  /// (Calibration::joints), for the servos at `ticks` (each calibrated servo's position,
  /// fractional: the horn, not the encoder's reading) at `now_us` (any monotonic clock, never
  /// backwards).
  virtual std::array<double, kNumJoints> HornTorques(const std::array<double, kNumJoints>& ticks,
                                                     int64_t now_us) = 0;

  /// The longest time the servos may run on one result (us); 0: as long as they like. A
  /// stiff model needs short steps: the emulator then splits its Advance into steps this long.
  virtual int64_t max_step_us() const { return 0; }

  virtual const Calibration& calibration() const = 0;
};

/// Joint torques (N m about each joint, + turns the joint +) as torques on the horns.
inline std::array<double, kNumJoints> HornTorquesOf(const Calibration& calibration,
                                                    std::array<double, kNumJoints> tau) {
  constexpr double kServoTicksPerRad = xl430::kTicksPerRevolution / (2.0 * std::numbers::pi);
  for (int j = 0; j < kNumJoints; ++j) {
    const JointCalibration& c = calibration.joints[j];
    tau[j] *= c.direction * kServoTicksPerRad / c.ticks_per_rad;
  }
  return tau;
}

}  // namespace hexapod::servo::emu
