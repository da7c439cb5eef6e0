// The gait core with a failed leg: the leg lifted clear and held, the body shifted towards
// the remaining feet, the five-leg gait in force, and the static stability margin of the
// commanded stance every tick.

#include <algorithm>

#include "gait_controller/gait_core.h"
#include "gait_controller/static_stability.h"

namespace hexapod::gait {

int GaitCore::num_failed() const {
  return static_cast<int>(std::count(s_.failed.begin(), s_.failed.end(), true));
}

void GaitCore::SetFailedLegs(const std::array<bool, kNumLegs>& failed) {
  if (failed == s_.failed) return;
  for (int i = 0; i < kNumLegs; ++i)
    s_.returning[i] = (s_.returning[i] || s_.failed[i]) && !failed[i];
  s_.failed = failed;
  if (!s_.swing.active || s_.swing.kind != internal::SwingKind::kWalk) return;
  // A failed leg leaves the swing at once; a swing left with no leg ends here.
  bool any = false;
  for (int i = 0; i < kNumLegs; ++i) {
    s_.swing.legs[i] = s_.swing.legs[i] && !s_.failed[i];
    any = any || s_.swing.legs[i];
  }
  if (!any) {
    s_.swing.active = false;
    s_.phase = (s_.phase + 1) % s_.table->num_phases();
  }
}

const GaitTable& GaitCore::TableInForce() const {
  for (int i = 0; i < kNumLegs; ++i)
    if (s_.failed[i]) return FiveLegGait(i);
  return *GaitByName(s_.gait.name);
}

Eigen::Vector3d GaitCore::SupportShiftGoal() const {
  if (num_failed() == 0) return Eigen::Vector3d::Zero();
  // The centroid of the remaining home feet, less the centre of mass's own offset with the
  // failed legs held up (their links pull it towards them): the centre of mass, not the
  // body centre, goes over the centroid.
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  LegJointArray q;
  int n = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    const Eigen::Vector3d held =
        model_.home_feet[i] + Eigen::Vector3d(0, 0, model_.config.failed_leg_lift_m);
    q[i] = model_.kin.leg(i).InverseKinematics(s_.failed[i] ? held : model_.home_feet[i]).q;
    if (s_.failed[i]) continue;
    centroid += model_.home_feet[i].head<2>();
    ++n;
  }
  centroid /= std::max(n, 1);
  const Eigen::Vector2d planar =
      model_.config.support_shift_factor * (centroid - CentreOfMass(model_.kin, q).head<2>());
  // Up: the body at least failed_body_raise_m above its home height, whatever the offset.
  const double raise = std::max(0.0, model_.config.failed_body_raise_m - s_.offset[2]);
  return Eigen::Vector3d(planar.x(), planar.y(), raise);
}

bool GaitCore::SupportShiftDone() const { return s_.support_shift == SupportShiftGoal(); }

void GaitCore::HoldFailedLegs() {
  const double max_move = model_.config.failed_leg_speed_m_s * model_.dt;
  for (int i = 0; i < kNumLegs; ++i) {
    if (!s_.failed[i] && !s_.returning[i]) continue;
    // Held in the centre frame: the swing height becomes part of the anchor.
    s_.anchor[i].z() += s_.height[i];
    s_.height[i] = 0;
    // Failed: up and held; back: down to its home foot position on the ground.
    const Eigen::Vector3d goal =
        s_.failed[i] ? Eigen::Vector3d(model_.home_feet[i] +
                                       Eigen::Vector3d(0, 0, model_.config.failed_leg_lift_m))
                     : Eigen::Vector3d(ToNeutral().inverse() * model_.home_feet[i]);
    const Eigen::Vector3d to_goal = goal - s_.anchor[i];
    s_.anchor[i] = to_goal.norm() <= max_move
                       ? goal
                       : Eigen::Vector3d(s_.anchor[i] + to_goal.normalized() * max_move);
    s_.lifted[i] = !(s_.returning[i] && s_.anchor[i] == goal);
    if (s_.returning[i] && s_.anchor[i] == goal) s_.returning[i] = false;
  }
}

Eigen::Isometry3d GaitCore::ToNeutral() const {
  BodyOffset offset = s_.offset;
  offset.head<3>() += s_.support_shift;
  offset[2] += s_.ground_height;
  offset.segment<2>(3) += s_.level;
  return BodyOffsetPose(offset);
}

void GaitCore::UpdateStabilityMargin() {
  std::array<bool, kNumLegs> support;
  for (int i = 0; i < kNumLegs; ++i)
    support[i] = !s_.lifted[i] && !s_.failed[i] && !s_.returning[i];
  FootArray feet;  // where the commanded joints put the feet (a saturated joint may fall short)
  for (int i = 0; i < kNumLegs; ++i) feet[i] = Foot(i);
  s_.stability_margin_m = CommandedStabilityMargin(model_.kin, s_.q, feet, support, ToNeutral());
}

}  // namespace hexapod::gait
