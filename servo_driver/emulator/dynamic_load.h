#pragma once

// The emulator's stand-in for physics with feet that stay where they land: the load on each
// servo from the robot's weight and from the ground holding the standing feet, which the
// servos' positions alone do not give (static_load.h shares the weight and lets every leg go
// its own way; on the robot, and in the simulator, friction holds each standing foot and the
// legs push against each other whenever their servos lag differently).
//
// The model. The body is a rigid, massless frame whose pose in the world is found from the
// feet; the ground is the plane z = 0. A foot that touches it is pinned: the point where its
// sphere touches the ground stays, the sphere rolls on it (no slip: as the tibia tilts by
// dphi about a horizontal axis its centre moves by radius x dphi), and a stiff spring at the
// foot, `normal_stiffness` vertically and `tangential_stiffness` along the ground, pulls the
// foot centre (FK of the present joint angles) to where the pin wants it. The body takes the
// pose where the springs balance the robot's weight at the centre frame's origin (least
// squares of the springs' energy plus the weight's potential, one Gauss-Newton step per call
// from the last pose, which changes little): the weight ends on the feet in the proportion
// the stance gives, and what is left of each spring is the internal force that keeps that
// foot from sliding. A foot whose spring would pull it down lifts off (the ground cannot
// pull); one that would need more than the friction cone slides (the pin moves along); a
// lifted foot that comes down to the ground is pinned there. Each joint feels J^T f of its
// foot's force and, as in the static model, every knee and ankle the weight of the femur and
// the tibia beyond it, the body taken level. Link inertia is left out, and so is the body's
// mass: given its 2 kg, the body rings on the springs with the servos' dither (a tick's D kick
// every few samples) and the twin's divergence doubles; the simulator's 10 ms implicit steps
// damp the same body.
//
// With fewer than three feet pinned the pose is not fixed by them: the body is then levelled
// and set down on its lowest foot, and the feet within kSettleBand of it are pinned (the
// start, and a robot that fell).
//
// Stateful (where the feet stand, the body's pose) but pure: angles in, torques out, no
// clock. The springs are stiff next to the servos' own stiffness, so the emulator must run
// the servos in steps of max_step_us() with the load recomputed between them.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "robot_model/description.h"
#include "robot_model/kinematics.h"
#include "servo_driver/calibration.h"
#include "servo_driver/emulator/load_model.h"

namespace hexapod::servo::emu {

class DynamicLoad : public LoadModel {
 public:
  struct Params {
    double normal_stiffness_n_m = 1.0e4;      // N/m, the ground under a foot
    double tangential_stiffness_n_m = 1.0e4;  // N/m, friction holding a foot
    int64_t step_us = 250;                    // the servos' run between two loads: one XL430 sample
  };
  static constexpr double kSettleBand = 0.001;  // m: feet this close to the lowest are down

  DynamicLoad(const RobotDescription& robot, const Calibration& calibration);
  DynamicLoad(const RobotDescription& robot, const Calibration& calibration, const Params& params);

  /// Joint torques (N m, leg-major, + turns the joint +) at joint angles `q`; moves the body
  /// and the feet on from the last call.
  std::array<double, kNumJoints> JointTorques(const std::array<double, kNumJoints>& q);

  /// LoadModel: JointTorques of the horns' angles, as torques on the horns.
  std::array<double, kNumJoints> HornTorques(const std::array<double, kNumJoints>& ticks,
                                             int64_t now_us) override;
  int64_t max_step_us() const override { return params_.step_us; }
  const Calibration& calibration() const override { return calibration_; }

  // What the last call found, for tests and dumps.
  bool pinned(int leg) const { return feet_[leg].pinned; }
  /// Ground on foot, world frame, N.
  const Eigen::Vector3d& foot_force(int leg) const { return feet_[leg].force; }
  /// Where the pin holds the foot's centre, world frame (meaningful while pinned).
  const Eigen::Vector3d& foot_anchor(int leg) const { return feet_[leg].anchor; }
  /// World from the centre frame.
  const Eigen::Isometry3d& body() const { return body_; }

 private:
  struct Foot {
    bool pinned = false;
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero();  // the centre's place on the ground
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
  };
  void Settle(const std::array<Eigen::Vector3d, kNumLegs>& foot);
  /// One Gauss-Newton step of the body's pose; false when the pinned feet do not fix it.
  bool FitBody(const std::array<Eigen::Vector3d, kNumLegs>& foot);

  std::vector<LegKinematics> legs_;
  Calibration calibration_;
  Params params_;
  double weight_n_, friction_, radius_;
  LinkWeights link_weights_;

  bool started_ = false;
  Eigen::Isometry3d body_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d body_turn_ = Eigen::Vector3d::Zero();  // the last fit's turn (rad, world)
  std::array<Foot, kNumLegs> feet_{};
  std::array<double, kNumLegs> last_psi_{}, last_phi_{};  // hip heading, tibia tilt
};

}  // namespace hexapod::servo::emu
