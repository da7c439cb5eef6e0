#include "gait_controller/gait_core.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "gait_controller/static_stability.h"

namespace hexapod::gait {
namespace {

double Finite(double v) { return std::isfinite(v) ? v : 0.0; }

constexpr const char* kAwaitingTouchdown = "waiting for the feet to touch down";

JointVector ToJoints(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

}  // namespace

using internal::Swing;
using internal::SwingKind;

const char* ModeName(Mode mode) {
  switch (mode) {
    case Mode::kResting:
      return "resting";
    case Mode::kStandingUp:
      return "standing up";
    case Mode::kStanding:
      return "standing";
    case Mode::kSittingDown:
      return "sitting down";
  }
  return "?";
}

GaitModel::GaitModel(const RobotDescription& robot, const GaitCoreConfig& c)
    : kin(robot), config(c), dt(1.0 / c.control_rate_hz) {
  config.Validate();
  const JointVector home = ToJoints(robot.home_rad), rest = ToJoints(robot.rest_rad);
  for (int i = 0; i < kNumLegs; ++i) {
    home_feet[i] = kin.leg(i).FootPosition(home);
    rest_feet[i] = kin.leg(i).FootPosition(rest);
    rest_q[i] = rest;
  }
}

GaitCore::GaitCore(const RobotDescription& robot, const GaitCoreConfig& config)
    : model_(robot, config) {
  s_.table = GaitByName(model_.config.gait.name);
  s_.gait = model_.config.gait;
  s_.lift_mag = LiftMagnitudeForHeight(s_.gait.foot_height_m, s_.gait.k_max);
  Reset(model_.rest_q, Mode::kResting);
}

void GaitCore::Reset(const LegJointArray& q, Mode mode) {
  for (int i = 0; i < kNumLegs; ++i) {
    s_.q[i] = q[i];
    if (!s_.q[i].allFinite()) {
      for (int j = 0; j < 3; ++j)
        if (!std::isfinite(s_.q[i][j]))
          s_.q[i][j] = 0.5 * (model_.kin.leg(i).joint_min()[j] + model_.kin.leg(i).joint_max()[j]);
    }
    model_.kin.leg(i).ClampToLimits(&s_.q[i]);
    s_.anchor[i] = model_.kin.leg(i).FootPosition(s_.q[i]);
    s_.height[i] = 0;
    s_.lifted[i] = false;
    s_.increment[i].setZero();
    s_.saturated[i] = 0;
  }
  s_.offset.setZero();
  s_.swing = Swing{};
  s_.awaiting_touchdown = false;
  s_.touchdown_waited = 0;
  s_.sequence.clear();
  s_.action = 0;
  s_.action_tick = 0;
  s_.mode = (mode == Mode::kStanding) ? Mode::kStanding : Mode::kResting;
  s_.activity = s_.mode == Mode::kStanding ? "" : "resting";
  s_.failed.fill(false);
  s_.returning.fill(false);
  s_.support_shift.setZero();
  s_.level.setZero();
  s_.level_goal.setZero();
  s_.ground_height = 0;
  s_.contact.fill(false);
  RefreshTargets();
  UpdateStabilityMargin();
}

int GaitCore::num_lifted() const {
  int n = 0;
  for (bool l : s_.lifted) n += l ? 1 : 0;
  return n;
}

bool GaitCore::SetGait(const GaitParams& p) {
  if (GaitByName(p.name) == nullptr) return false;
  if (!(std::isfinite(p.stride_m) && p.stride_m > 0)) return false;
  if (!(std::isfinite(p.foot_height_m) && p.foot_height_m > 0)) return false;
  if (p.k_max < 1 || p.k_max > 10000) return false;
  s_.gait.stride_m = p.stride_m;  // a bound on |V|: safe to change at any tick
  if (p.name != s_.gait.name || p.foot_height_m != s_.gait.foot_height_m ||
      p.k_max != s_.gait.k_max) {
    s_.pending_gait = p;
    s_.gait_pending = true;
  } else {
    s_.gait_pending = false;
  }
  return true;
}

void GaitCore::ApplyPendingGait() {
  if (!s_.gait_pending || s_.swing.active) return;
  if (s_.pending_gait.name != s_.gait.name) s_.phase = 0;
  s_.gait = s_.pending_gait;
  s_.table = GaitByName(s_.gait.name);
  s_.lift_mag = LiftMagnitudeForHeight(s_.gait.foot_height_m, s_.gait.k_max);
  s_.gait_pending = false;
}

void GaitCore::RefreshTargets() {
  for (int i = 0; i < kNumLegs; ++i)
    s_.target[i] = s_.anchor[i] + Eigen::Vector3d(0, 0, s_.height[i]);
}

void GaitCore::BodyStep(const MotionCommand& c, bool to_neutral) {
  BodyOffset next = s_.offset;
  if (to_neutral) {
    for (int a = 0; a < 6; ++a) {
      const double max_step =
          (a < 3 ? model_.config.max_body_speed_m_s : model_.config.max_body_rate_rad_s) *
          model_.dt;
      next[a] = s_.offset[a] - std::clamp(s_.offset[a], -max_step, max_step);
    }
  } else {
    for (int a = 0; a < 3; ++a) {
      const double v = std::clamp(Finite(c.body_velocity[a]), -model_.config.max_body_speed_m_s,
                                  model_.config.max_body_speed_m_s);
      const double w = std::clamp(Finite(c.body_rate[a]), -model_.config.max_body_rate_rad_s,
                                  model_.config.max_body_rate_rad_s);
      const double lt = model_.kin.robot().body_limit_translation_m[a];
      const double lr = model_.kin.robot().body_limit_rotation_rad[a];
      next[a] = std::clamp(s_.offset[a] + v * model_.dt, -lt, lt);
      next[3 + a] = std::clamp(s_.offset[3 + a] + w * model_.dt, -lr, lr);
    }
  }
  // The support shift (failed_legs.cpp) moves the body on top of the offset, towards its goal.
  const Eigen::Vector3d shift_goal = to_neutral ? Eigen::Vector3d::Zero() : SupportShiftGoal();
  Eigen::Vector3d shift = s_.support_shift;
  const Eigen::Vector3d to_goal = shift_goal - shift;
  const double max_shift = model_.config.support_shift_speed_m_s * model_.dt;
  shift = to_goal.norm() <= max_shift ? shift_goal
                                      : Eigen::Vector3d(shift + to_goal.normalized() * max_shift);
  // Adaptive footing raises and lowers it with the ground under the feet (footing.cpp).
  double ground = s_.ground_height;
  if (model_.config.footing == Footing::kAdaptive && !to_neutral) {
    const double max_rise = model_.config.max_body_speed_m_s * model_.dt;
    ground += std::clamp(GroundHeightGoal() - ground, -max_rise, max_rise);
  }
  // Levelling turns it on top of them, towards its goal.
  const Eigen::Vector2d level_goal = to_neutral ? Eigen::Vector2d::Zero() : s_.level_goal;
  Eigen::Vector2d level = s_.level;
  const double max_turn = model_.config.max_body_rate_rad_s * model_.dt;
  for (int a = 0; a < 2; ++a) level[a] += std::clamp(level_goal[a] - level[a], -max_turn, max_turn);
  if (next == s_.offset && shift == s_.support_shift && level == s_.level &&
      ground == s_.ground_height)
    return;
  BodyOffset from = s_.offset, to = next;
  from.head<3>() += s_.support_shift;
  to.head<3>() += shift;
  from[2] += s_.ground_height;
  to[2] += ground;
  from.segment<2>(3) += s_.level;
  to.segment<2>(3) += level;
  // The body moves by T_b (old body frame -> new); planted feet by its inverse.
  const Eigen::Isometry3d tb = BodyOffsetPose(from).inverse() * BodyOffsetPose(to);
  const Eigen::Isometry3d tb_inv = tb.inverse();
  Eigen::Vector3d d, delta;
  if (model_.config.ik_mode == IkMode::kOpenLoop) TwistOf(tb, &d, &delta);
  for (int i = 0; i < kNumLegs; ++i) {
    if (s_.failed[i] || s_.returning[i]) continue;  // held in the centre frame
    const Eigen::Vector3d moved = tb_inv * s_.anchor[i];
    if (model_.config.ik_mode == IkMode::kOpenLoop) {
      // The paper's Eq. 3: the first-order c_Delta motion at the foot, FK(theta), reversed;
      // replaces the exact move in this tick's open-loop increment.
      s_.increment[i] += -FootDifferentialMotion(d, delta, Foot(i)) - (moved - s_.anchor[i]);
    }
    s_.anchor[i] = moved;
  }
  s_.offset = next;
  s_.support_shift = shift;
  s_.level = level;
  s_.ground_height = ground;
}

void GaitCore::SetLevelling(const Eigen::Vector2d& roll_pitch) {
  for (int a = 0; a < 2; ++a) s_.level_goal[a] = Finite(roll_pitch[a]);
}

void GaitCore::SwingSubStep(const Eigen::Vector2d& v, double psi) {
  const int k = ++s_.swing.k;
  const int km = s_.swing.k_max;
  if (s_.swing.kind == SwingKind::kWalk) {
    if (k >= 1) {
      const int n = s_.table->num_phases();
      const double fl = SwingFraction(k, km), fp = PushFraction(k, km, n);
      const PlanarStep lift(v.x() * fl, v.y() * fl, psi * fl);
      const PlanarStep push(v.x() * fp, v.y() * fp, psi * fp);
      // Re-centring (GaitCoreConfig::recentre): where Table II's remaining sub-steps of this
      // swing would put the foot, against where the centred gait lands it for this command.
      const bool recentre = model_.config.recentre && (v.squaredNorm() > 0 || psi != 0);
      double rest = 0;  // fraction of the swing's move still to come, this sub-step included
      for (int j = k; j <= km; ++j) rest += SwingFraction(j, km);
      const PlanarStep remaining(v.x() * rest, v.y() * rest, psi * rest);
      const PlanarStep half(0.5 * v.x(), 0.5 * v.y(), 0.5 * psi);
      const Eigen::Isometry3d neutral_to_c = ToNeutral().inverse();
      const double budget = model_.config.recentre_step_fraction * s_.gait.stride_m * fl;
      for (int i = 0; i < kNumLegs; ++i) {
        if (!s_.swing.legs[i] || s_.swing.landed[i]) {  // landed: on the ground, with the stance
          if (!s_.failed[i]) s_.anchor[i] = push.Apply(s_.anchor[i]);
          continue;
        }
        Eigen::Vector3d next = lift.Apply(s_.anchor[i]);
        if (recentre && rest > 0) {
          const Eigen::Vector3d target = half.Apply(neutral_to_c * model_.home_feet[i]);
          Eigen::Vector2d c = (target - remaining.Apply(s_.anchor[i])).head<2>() * (fl / rest);
          if (c.norm() > budget) c *= budget / c.norm();
          next.head<2>() += c;
        }
        s_.anchor[i] = next;
      }
    }
  } else if (k >= 1) {
    const double s = static_cast<double>(k) / km;
    for (int i = 0; i < kNumLegs; ++i) {
      if (!s_.swing.legs[i]) continue;
      if (k == km) {
        s_.anchor[i].head<2>() = s_.swing.goal[i].head<2>();
      } else {
        s_.anchor[i].head<2>() = s_.swing.start[i].head<2>() +
                                 s * (s_.swing.goal[i].head<2>() - s_.swing.start[i].head<2>());
      }
    }
  }
  for (int i = 0; i < kNumLegs; ++i) {
    if (!s_.swing.legs[i] || s_.swing.landed[i]) continue;
    s_.height[i] = FootHeightAfter(k, km, s_.swing.lift_mag);  // Eq. 4 in closed form: 0 at k_max
    s_.lifted[i] = true;  // in the air during this tick (lift-off at k = 0 .. touch-down at k_max)
  }
}

void GaitCore::WalkStep(const MotionCommand& c, bool allow_start) {
  Eigen::Vector2d v(Finite(c.walk_m.x()), Finite(c.walk_m.y()));
  const double norm = v.norm();
  if (norm > s_.gait.stride_m) v *= s_.gait.stride_m / norm;
  const double yaw = std::clamp(Finite(c.yaw_rate), -model_.config.max_yaw_rate_rad_s,
                                model_.config.max_yaw_rate_rad_s);
  if (!s_.swing.active) {
    const bool moving = v.norm() > 1e-9 || std::abs(yaw) > 1e-9;
    const bool returning = std::count(s_.returning.begin(), s_.returning.end(), true) > 0;
    if (!allow_start || !moving || num_failed() > 1 || returning) return;
    const GaitTable& table = TableInForce();
    if (s_.table != &table) {  // a leg failed or came back: the new gait from its first phase
      s_.table = &table;
      s_.phase = 0;
    }
    // The five-leg gait's later phases need the body shifted first (gait_table.h).
    if (num_failed() == 1 && s_.phase != 0 && !SupportShiftDone()) return;
    s_.swing = Swing{};
    s_.swing.active = true;
    s_.swing.kind = SwingKind::kWalk;
    s_.swing.legs = s_.table->phases[s_.phase];
    for (int i = 0; i < kNumLegs; ++i) s_.swing.legs[i] = s_.swing.legs[i] && !s_.failed[i];
    s_.swing.k = -1;
    s_.swing.k_max = s_.gait.k_max;
    s_.swing.lift_mag = s_.lift_mag;
  }
  // psi: the yaw turned per swing, yaw rate times the swing's duration (k_max + 1 ticks).
  const double psi = yaw * (s_.swing.k_max + 1) * model_.dt;
  SwingSubStep(s_.swing.kind == SwingKind::kWalk ? v : Eigen::Vector2d::Zero(), psi);
}

void GaitCore::Step(const MotionCommand& command) {
  s_.joint_ramp = false;
  for (int i = 0; i < kNumLegs; ++i) {
    s_.saturated[i] = 0;
    s_.increment[i].setZero();
  }
  // A swing whose touch-down was the last tick's sub-step ends now, unless its feet are
  // measured still above the ground they were sent to (touch-down confirmation).
  s_.awaiting_touchdown = false;
  DetectLanding();
  if (s_.swing.active && s_.swing.k >= s_.swing.k_max) {
    if (FeelsGround() ? SearchForGround() : AwaitTouchdown()) {
      s_.awaiting_touchdown = true;
      ++s_.touchdown_waited;
      ++s_.touchdown_wait_count;
    } else {
      if (s_.swing.kind == SwingKind::kWalk) s_.phase = (s_.phase + 1) % s_.table->num_phases();
      s_.swing.active = false;
      s_.touchdown_waited = 0;
      for (int i = 0; i < kNumLegs; ++i) {
        if (s_.swing.legs[i]) s_.height[i] = 0;
        s_.lifted[i] = false;
      }
    }
  }
  const FootArray before = s_.target;
  switch (s_.mode) {
    case Mode::kResting:
      s_.activity = "resting";
      break;
    case Mode::kStandingUp:
    case Mode::kSittingDown:
      if (s_.awaiting_touchdown) {
        s_.activity = kAwaitingTouchdown;
      } else if (SequenceStep(command)) {
        s_.mode = s_.mode == Mode::kStandingUp ? Mode::kStanding : Mode::kResting;
        s_.activity = s_.mode == Mode::kStanding ? "" : "resting";
        s_.sequence.clear();
      }
      break;
    case Mode::kStanding:
      s_.activity = s_.awaiting_touchdown ? kAwaitingTouchdown : "";
      ApplyPendingGait();
      BodyStep(command, /*to_neutral=*/false);
      if (!s_.awaiting_touchdown) WalkStep(command, /*allow_start=*/true);
      break;
  }
  if (s_.mode == Mode::kStanding) HoldFailedLegs();
  RefreshTargets();
  if (!s_.joint_ramp) {
    // s_.increment so far holds the open-loop body correction (first-order minus exact); add
    // the exact change of the targets.
    for (int i = 0; i < kNumLegs; ++i) s_.increment[i] += s_.target[i] - before[i];
    TrackTargets();
  }
  UpdateStabilityMargin();
}

void GaitCore::TrackTargets() {
  for (int i = 0; i < kNumLegs; ++i) {
    const LegKinematics& leg = model_.kin.leg(i);
    Eigen::Vector3d foot;
    Eigen::Matrix3d jac;
    leg.FootPositionAndJacobian(s_.q[i], &foot, &jac);
    const Eigen::Vector3d d = model_.config.ik_mode == IkMode::kClosedLoop
                                  ? Eigen::Vector3d(s_.target[i] - foot)
                                  : s_.increment[i];
    const DiffIkResult r = DiffIkStep(leg, s_.q[i], jac, d, model_.config.ik);
    s_.q[i] = r.q;
    s_.saturated[i] = r.saturated;
    for (int j = 0; j < 3; ++j) s_.saturation_count += (r.saturated >> j) & 1;
    s_.damped_count += r.damped ? 1 : 0;
  }
}

}  // namespace hexapod::gait
