#pragma once

// The emulator's stand-in for physics: the load the robot's weight puts on each servo when
// it stands on the feet that are down, from the servos' present positions alone. The body is
// taken level with its centre of mass at the centre frame's origin; the feet near the lowest
// carry the weight, shared by the least squares of vertical forces that balance it (one
// solution of the statically indeterminate stance); friction keeps a standing foot from
// sliding, so its force leans the way that lets the compliant servos only sink it; each joint
// feels J^T f of its foot's force, and every knee and ankle the weight of the femur and the
// tibia beyond it. Link inertia is left out. Pure: positions in, torques out.

#include <array>
#include <cstdint>
#include <vector>

#include "robot_model/description.h"
#include "robot_model/kinematics.h"
#include "servo_driver/calibration.h"
#include "servo_driver/emulator/load_model.h"

namespace hexapod::servo::emu {

class StaticLoad : public LoadModel {
 public:
  static constexpr double kSupportBand = 0.004;  // m: a foot this far above the lowest is up

  StaticLoad(const RobotDescription& robot, const Calibration& calibration);

  /// Joint torques (N m, leg-major, + turns the joint +) the ground's forces put on the
  /// joints at joint angles `q`.
  std::array<double, kNumJoints> JointTorques(const std::array<double, kNumJoints>& q) const;

  /// The same for servos: `ticks` is each calibrated servo's present position (joint order,
  /// Calibration::joints); the result is the torque on each horn in the servo's own sense.
  std::array<double, kNumJoints> ServoTorques(const std::array<double, kNumJoints>& ticks) const;

  /// LoadModel: ServoTorques of the present positions (whole ticks, as the encoder reads).
  std::array<double, kNumJoints> HornTorques(const std::array<double, kNumJoints>& ticks,
                                             int64_t) override {
    return ServoTorques(ticks);
  }

  const Calibration& calibration() const override { return calibration_; }

 private:
  std::vector<LegKinematics> legs_;
  Calibration calibration_;
  double weight_n_;
  double friction_;  // Coulomb coefficient of the foot on the ground
  LinkWeights link_weights_;
};

}  // namespace hexapod::servo::emu
