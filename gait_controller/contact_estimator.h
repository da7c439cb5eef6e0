#pragma once

// Foot contact from what the servos report. A foot pressed on the ground by a force f loads
// its leg's joints: the motors hold tau = -J^T f (J the leg's Jacobian at the measured angles,
// the links' own weight left out), so f = -J^-T tau. The estimator takes the upward part of
// f in the centre frame, as a fraction of one foot's share of the robot's weight when all six
// stand (1 standing on six feet, about 1.5 on the four of a pair gait, about 0 in the air),
// and decides each foot's contact with hysteresis: touch-down above `touchdown_share`,
// lift-off below `liftoff_share`. A leg whose joints are not all valid keeps its last
// decision. Pure: one Update per measured joint state.

#include <array>

#include "robot_model/kinematics.h"

namespace hexapod::gait {

struct ContactConfig {
  double touchdown_share = 0.4;  // of one foot's share of the weight on six feet
  double liftoff_share = 0.2;    // below touchdown_share: the hysteresis
  /// Throws std::invalid_argument naming the field.
  void Validate() const;
};

class ContactEstimator {
 public:
  ContactEstimator(const RobotKinematics& kin, const ContactConfig& config);

  /// One measured state: joint angles (rad), joint loads (N m, as the motors exert them:
  /// the servos' Present Load) and which joints were read, leg 1..6, each hip, knee, ankle.
  void Update(const std::array<double, kNumJoints>& position,
              const std::array<double, kNumJoints>& effort,
              const std::array<bool, kNumJoints>& valid);

  bool contact(int leg) const { return contact_[leg]; }
  const std::array<bool, kNumLegs>& contacts() const { return contact_; }
  /// Upward foot force, as a share of the weight on one of six feet.
  double share(int leg) const { return share_[leg]; }
  const std::array<double, kNumLegs>& shares() const { return share_; }

 private:
  RobotKinematics kin_;
  ContactConfig config_;
  double foot_share_n_;  // the robot's weight over six, N
  std::array<bool, kNumLegs> contact_{};
  std::array<double, kNumLegs> share_{};
};

}  // namespace hexapod::gait
