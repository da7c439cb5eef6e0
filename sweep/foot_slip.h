#pragma once

// Foot slip: how far a foot slides over the ground while it stands on it. The feet are balls
// fixed to the tibias, and a planted ball rolls as its tibia leans; rolling moves the ball's
// centre without sliding the contact. The slide is therefore the centre's horizontal motion
// less the rolling part: for a rotation dtheta of the ball, dslide = dcentre - r dtheta x z.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "robot_model/description.h"

namespace hexapod::sweep {

class FootSlipTracker {
 public:
  explicit FootSlipTracker(double foot_radius_m) : radius_m_(foot_radius_m) {}

  /// One sample of one foot: whether it is on the ground, its centre (world, m) and the
  /// orientation of the link it is fixed to. A stance is a run of samples on the ground.
  void Sample(int leg, bool on_ground, const Eigen::Vector3d& centre_m,
              const Eigen::Quaterniond& orientation);

  /// The largest net horizontal slide of one foot over one stance so far, m.
  double max_stance_slide_m() const { return max_stance_slide_m_; }
  /// The horizontal slide path summed over all feet and stances, m.
  double total_slide_m() const { return total_slide_m_; }

 private:
  struct Foot {
    bool on_ground = false;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    Eigen::Vector2d stance_slide = Eigen::Vector2d::Zero();  // since the stance began
  };
  double radius_m_;
  std::array<Foot, kNumLegs> feet_{};
  double max_stance_slide_m_ = 0;
  double total_slide_m_ = 0;
};

}  // namespace hexapod::sweep
