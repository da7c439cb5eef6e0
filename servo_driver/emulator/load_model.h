#pragma once

// What the emulator asks of a load model (static_load.h, dynamic_load.h): the torque the
// robot's body, legs and the ground put on each servo's horn, from the servos' positions.
// Pure: positions and the time in, torques out; a model may keep state between calls (where
// the feet stand), never a clock, a file or a global.

#include <array>
#include <cmath>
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

/// The legs' own weight on their knees and ankles, the body taken level, each link at the
/// middle of its capsule (joint to joint): the hip axis is vertical; a link's height in the
/// leg's plane is h = L4 s2 / 2 (femur) and L4 s2 - L5 c23 / 2 (tibia), and gravity's torque is
/// -m g dh/dq. Adds to `tau` (N m, + turns the joint +) at joint angles `q`.
struct LinkWeights {
  explicit LinkWeights(const RobotDescription& robot)
      : femur_kg(robot.femur.mass_kg),
        tibia_kg(robot.tibia.mass_kg),
        l4(robot.L(4)),
        l5(robot.L(5)) {}
  void AddTo(const std::array<double, kNumJoints>& q, std::array<double, kNumJoints>* tau) const {
    constexpr double kGravity = 9.81;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const double q2 = q[JointIndex(leg, 1)], q23 = q2 + q[JointIndex(leg, 2)];
      const double c2 = std::cos(q2), s23 = std::sin(q23);
      (*tau)[JointIndex(leg, 1)] -=
          kGravity * (femur_kg * l4 * c2 / 2 + tibia_kg * (l4 * c2 + l5 * s23 / 2));
      (*tau)[JointIndex(leg, 2)] -= kGravity * tibia_kg * l5 * s23 / 2;
    }
  }
  double femur_kg, tibia_kg, l4, l5;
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
