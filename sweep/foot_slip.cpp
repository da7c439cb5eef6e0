// Foot slide over the ground, rolling excluded (sweep/foot_slip.h).
#include "sweep/foot_slip.h"

#include <algorithm>

namespace hexapod::sweep {

void FootSlipTracker::Sample(int leg, bool on_ground, const Eigen::Vector3d& centre_m,
                             const Eigen::Quaterniond& orientation) {
  Foot& f = feet_.at(leg);
  if (on_ground && f.on_ground) {
    const Eigen::AngleAxisd turn(orientation * f.orientation.conjugate());
    const Eigen::Vector3d dtheta = turn.angle() * turn.axis();
    const Eigen::Vector3d slide =
        (centre_m - f.centre) - radius_m_ * dtheta.cross(Eigen::Vector3d::UnitZ());
    f.stance_slide += slide.head<2>();
    total_slide_m_ += slide.head<2>().norm();
    max_stance_slide_m_ = std::max(max_stance_slide_m_, f.stance_slide.norm());
  } else if (on_ground) {
    f.stance_slide.setZero();  // a new stance
  }
  f.on_ground = on_ground;
  f.centre = centre_m;
  f.orientation = orientation;
}

}  // namespace hexapod::sweep
