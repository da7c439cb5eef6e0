// Adaptive footing (GaitCoreConfig::footing): a walking swing puts its feet down where their
// loads say the ground is, and the body follows the ground's height.
//   - Early touch: a foot whose contact estimate comes back in Eq. 4's descending half (after
//     it went at lift-off) stops where it touched and moves with the stance from then on.
//   - Search: a foot still in the air at its nominal landing height goes on down, a limited
//     depth, until its contact comes.
//   - Body height: the body rises and lowers with the mean height of the feet on the ground
//     in the neutral frame, so that it keeps its height above the ground under it.
// The anchors of the feet that touched are where they touched: the stance reference is the
// measured ground, not the ground the gait assumed.

#include <algorithm>
#include <cmath>

#include "gait_controller/gait_core.h"
#include "gait_controller/touchdown.h"

namespace hexapod::gait {

using internal::SwingKind;

namespace {
// The search leads the measured foot by at most this much (m): the load it takes to say
// "contact" (ContactConfig::touchdown_share) at the XL430's position gain needs about 1 mm.
constexpr double kSearchLeadM = 0.003;
constexpr int kSearchExtraTicks = 10;
// A searching foot held that far below where it is measured, and measured going down less
// than kBlockedMotionM a tick for kBlockedTicks ticks, is stopped by the ground.
constexpr double kBlockedMotionM = 0.0005;
constexpr int kBlockedTicks = 2;
// A foot that touches within this of the plane through the others stands on that plane.
constexpr double kLandingDeadBandM = 0.002;
}  // namespace

bool GaitCore::FeelsGround() const {
  return model_.config.footing == Footing::kAdaptive && s_.have_measured && s_.swing.active &&
         s_.swing.kind == SwingKind::kWalk;
}

bool GaitCore::OnGround(int leg) const {
  if (s_.failed[leg] || s_.returning[leg]) return false;
  if (s_.swing.active && s_.swing.legs[leg]) return s_.swing.landed[leg];
  return !s_.lifted[leg];
}

void GaitCore::DetectLanding() {
  if (!FeelsGround()) return;
  const int k = s_.swing.k;  // the sub-step the measurement answers
  const bool descending = 2 * k >= s_.swing.k_max;
  for (int i = 0; i < kNumLegs; ++i) {
    if (!s_.swing.legs[i] || s_.swing.landed[i]) continue;
    if (!s_.contact[i]) s_.swing.left_ground[i] = true;
    // A foot whose load never went (it drags) counts only once it is sent down.
    const bool down = s_.contact[i] && (s_.swing.left_ground[i] ? descending : k >= s_.swing.k_max);
    if (!down) continue;
    if (k < s_.swing.k_max) ++s_.early_touchdown_count;
    Land(i);
  }
}

bool GaitCore::SearchForGround() {
  const double step = model_.config.search_speed_m_s * model_.dt;
  // The foot follows the search more slowly than the step (it leads the measured foot by at
  // most kSearchLeadM), and it may still be arriving at its nominal height.
  const int max_ticks =
      2 * static_cast<int>(std::ceil(model_.config.search_depth_m / step)) + kSearchExtraTicks;
  bool searching = false;
  for (int i = 0; i < kNumLegs; ++i) {
    if (!s_.swing.legs[i] || s_.swing.landed[i]) continue;
    const double measured = model_.kin.leg(i).FootPosition(s_.measured[i]).z();
    // Contact from the position error: sent further down than it goes, the foot is stopped.
    const bool blocked = measured - s_.anchor[i].z() >= kSearchLeadM - 1e-6 &&
                         s_.swing.measured_before[i] - measured < kBlockedMotionM;
    s_.swing.blocked_ticks[i] = blocked ? s_.swing.blocked_ticks[i] + 1 : 0;
    s_.swing.measured_before[i] = measured;
    const bool at_limit =
        s_.swing.searched[i] >= model_.config.search_depth_m || s_.touchdown_waited >= max_ticks;
    if (s_.swing.blocked_ticks[i] >= kBlockedTicks || at_limit) {
      if (at_limit && s_.swing.blocked_ticks[i] < kBlockedTicks) ++s_.search_limit_count;
      if (!at_limit) ++s_.blocked_touchdown_count;
      Land(i);  // stands where it is
      continue;
    }
    // Down by one step, but never more than kSearchLeadM below where the foot is measured: a
    // foot stopped by the ground presses on it with the force of that lead, and no more.
    const double left = model_.config.search_depth_m - s_.swing.searched[i];
    const double z = std::max(s_.anchor[i].z() - std::min(step, left),
                              std::min(s_.anchor[i].z(), measured - kSearchLeadM));
    s_.swing.searched[i] += s_.anchor[i].z() - z;
    s_.anchor[i].z() = z;
    searching = true;
  }
  return searching;
}

void GaitCore::Land(int leg) {
  const double z = LandingHeight(leg);
  if (std::isfinite(z)) s_.anchor[leg].z() = z;  // else where it was sent
  s_.height[leg] = 0;
  s_.swing.landed[leg] = true;
}

double GaitCore::LandingHeight(int leg) const {
  // Where the foot is measured, above the plane through the measured feet on the ground, put
  // above the plane through their anchors: the legs' sag under load and the body's tilt are in
  // both measured sides and cancel, so that they do not add up swing after swing.
  std::array<bool, kNumLegs> ground;
  for (int i = 0; i < kNumLegs; ++i) ground[i] = i != leg && OnGround(i);
  const double clearance = MeasuredClearance(model_.kin, s_.measured, ground)[leg];
  const std::optional<Eigen::Vector3d> plane = PlaneThrough(s_.anchor, ground);
  if (!std::isfinite(clearance) || !plane)
    return model_.kin.leg(leg).FootPosition(s_.measured[leg]).z();
  // Within the dead band, on the plane: the pressing foot lifts the body a little, and that
  // small bias (0.2 to 0.7 mm measured on flat ground) would add up landing after landing.
  const double step = std::abs(clearance) < kLandingDeadBandM ? 0.0 : clearance;
  return PlaneHeightAt(*plane, s_.anchor[leg]) + step;
}

double GaitCore::GroundHeightGoal() const {
  const Eigen::Isometry3d to_neutral = ToNeutral();
  double sum = 0;
  int n = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    if (!OnGround(i)) continue;
    sum += (to_neutral * s_.anchor[i]).z() - model_.home_feet[i].z();
    ++n;
  }
  // The neutral frame moves with ground_height, so a foot's height in it does not: the mean
  // is the ground height itself.
  return n >= 3 ? sum / n : s_.ground_height;
}

Eigen::Vector2d GaitCore::GroundPlaneAttitude() const {
  const Eigen::Isometry3d to_neutral = ToNeutral();
  FootArray feet;
  std::array<bool, kNumLegs> ground;
  for (int i = 0; i < kNumLegs; ++i) {
    feet[i] = to_neutral * s_.anchor[i];
    ground[i] = OnGround(i);
  }
  const std::optional<Eigen::Vector3d> plane = PlaneThrough(feet, ground);  // z = a + b x + c y
  if (!plane) return Eigen::Vector2d::Zero();
  const double b = (*plane)[1], c = (*plane)[2];
  // The body's z axis along the plane's normal (-b, -c, 1): RotY(pitch) RotX(roll) z.
  return {std::asin(c / std::sqrt(1 + b * b + c * c)), std::atan(-b)};
}

}  // namespace hexapod::gait
