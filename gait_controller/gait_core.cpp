#include "gait_controller/gait_core.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hexapod::gait {
namespace {

double Finite(double v) { return std::isfinite(v) ? v : 0.0; }

constexpr const char* kAwaitingTouchdown = "waiting for the feet to touch down";

// Smooth 0 -> 1 with zero velocity at both ends (cubic smoothstep); s(1) == 1 exactly.
double Smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

JointVector ToJoints(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// Pairs of opposite legs, the stand-up and sit-down order (four feet always planted).
constexpr std::array<std::array<bool, kNumLegs>, 3> kPairs = {{
    {true, false, false, true, false, false},
    {false, true, false, false, true, false},
    {false, false, true, false, false, true},
}};

}  // namespace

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

bool MotionCommand::IsNeutral() const {
  return walk_m.isZero(0) && yaw_rate == 0 && body_velocity.isZero(0) && body_rate.isZero(0);
}

GaitCoreConfig GaitCoreConfig::FromDescription(const RobotDescription& robot) {
  GaitCoreConfig c;
  c.control_rate_hz = robot.gait.control_rate_hz;
  c.gait.name = robot.gait.name;
  c.gait.stride_m = robot.gait.stride_m;
  c.gait.foot_height_m = robot.gait.foot_height_m;
  c.gait.k_max = robot.gait.k_max;
  c.stand_rise_ticks =
      std::max(1, static_cast<int>(std::lround(robot.gait.stand_duration_s * c.control_rate_hz)));
  c.ik.max_joint_step_rad = robot.servo.no_load_speed_rad_s / c.control_rate_hz;
  // The joint-space ramp runs at a quarter of the servo's speed: it moves an unloaded leg.
  c.ramp_step_rad = 0.25 * c.ik.max_joint_step_rad;
  c.touchdown_timeout_ticks =
      std::max(1, static_cast<int>(std::lround(kDefaultTouchdownTimeoutS * c.control_rate_hz)));
  return c;
}

void GaitCoreConfig::Validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  auto positive = [&](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0))
      fail(std::string(name) + " must be a positive number, got " + std::to_string(v));
  };
  positive(control_rate_hz, "control rate (Hz)");
  positive(ik.sigma_threshold, "ik.sigma_threshold");
  positive(ik.max_damping, "ik.max_damping");
  positive(ik.max_joint_step_rad, "ik.max_joint_step_rad");
  positive(gait.stride_m, "gait stride (m)");
  positive(gait.foot_height_m, "gait foot height (m)");
  positive(max_body_speed_m_s, "max body speed (m/s)");
  positive(max_body_rate_rad_s, "max body rate (rad/s)");
  positive(max_yaw_rate_rad_s, "max yaw rate (rad/s)");
  positive(ramp_step_rad, "ramp step (rad)");
  if (GaitByName(gait.name) == nullptr)
    fail("unknown gait '" + gait.name + "' (pair, tripod or wave)");
  if (gait.k_max < 1 || gait.k_max > 10000)
    fail("k_max must be in 1..10000, got " + std::to_string(gait.k_max));
  if (stand_rise_ticks < 1) fail("stand rise ticks must be >= 1");
  if (touchdown_timeout_ticks < 0 || touchdown_timeout_ticks > 10000)
    fail("touch-down timeout must be in 0..10000 ticks, got " +
         std::to_string(touchdown_timeout_ticks));
  positive(touchdown_tolerance_m, "touch-down tolerance (m)");
  if (!(recentre_step_fraction >= 0 && recentre_step_fraction <= 10))
    fail("recentre step fraction must be in 0..10, got " + std::to_string(recentre_step_fraction));
}

GaitCore::GaitCore(const RobotDescription& robot, const GaitCoreConfig& config)
    : kin_(robot), config_(config), dt_(1.0 / config.control_rate_hz) {
  config_.Validate();
  table_ = GaitByName(config_.gait.name);
  gait_ = config_.gait;
  lift_mag_ = LiftMagnitudeForHeight(gait_.foot_height_m, gait_.k_max);
  const JointVector home = ToJoints(robot.home_rad), rest = ToJoints(robot.rest_rad);
  for (int i = 0; i < kNumLegs; ++i) {
    home_feet_[i] = kin_.leg(i).FootPosition(home);
    rest_feet_[i] = kin_.leg(i).FootPosition(rest);
    rest_q_[i] = rest;
  }
  Reset(rest_q_, Mode::kResting);
}

void GaitCore::Reset(const JointArray& q, Mode mode) {
  for (int i = 0; i < kNumLegs; ++i) {
    q_[i] = q[i];
    if (!q_[i].allFinite()) {
      for (int j = 0; j < 3; ++j)
        if (!std::isfinite(q_[i][j]))
          q_[i][j] = 0.5 * (kin_.leg(i).joint_min()[j] + kin_.leg(i).joint_max()[j]);
    }
    kin_.leg(i).ClampToLimits(&q_[i]);
    anchor_[i] = kin_.leg(i).FootPosition(q_[i]);
    height_[i] = 0;
    lifted_[i] = false;
    increment_[i].setZero();
    saturated_[i] = 0;
  }
  offset_.setZero();
  swing_ = Swing{};
  awaiting_touchdown_ = false;
  touchdown_waited_ = 0;
  sequence_.clear();
  action_ = 0;
  action_tick_ = 0;
  mode_ = (mode == Mode::kStanding) ? Mode::kStanding : Mode::kResting;
  activity_ = mode_ == Mode::kStanding ? "" : "resting";
  RefreshTargets();
}

int GaitCore::num_lifted() const {
  int n = 0;
  for (bool l : lifted_) n += l ? 1 : 0;
  return n;
}

bool GaitCore::SetGait(const GaitParams& p) {
  if (GaitByName(p.name) == nullptr) return false;
  if (!(std::isfinite(p.stride_m) && p.stride_m > 0)) return false;
  if (!(std::isfinite(p.foot_height_m) && p.foot_height_m > 0)) return false;
  if (p.k_max < 1 || p.k_max > 10000) return false;
  gait_.stride_m = p.stride_m;  // a bound on |V|: safe to change at any tick
  if (p.name != gait_.name || p.foot_height_m != gait_.foot_height_m || p.k_max != gait_.k_max) {
    pending_gait_ = p;
    gait_pending_ = true;
  } else {
    gait_pending_ = false;
  }
  return true;
}

void GaitCore::ApplyPendingGait() {
  if (!gait_pending_ || swing_.active) return;
  if (pending_gait_.name != gait_.name) phase_ = 0;
  gait_ = pending_gait_;
  table_ = GaitByName(gait_.name);
  lift_mag_ = LiftMagnitudeForHeight(gait_.foot_height_m, gait_.k_max);
  gait_pending_ = false;
}

void GaitCore::StartSequence(Mode mode, std::vector<Action> actions) {
  mode_ = mode;
  sequence_ = std::move(actions);
  action_ = 0;
  action_tick_ = 0;
}

void GaitCore::RequestStand() {
  if (mode_ != Mode::kResting) return;
  const double z_home = home_feet_[0].z();
  StartSequence(Mode::kStandingUp, {{ActionKind::kJointRamp},
                                    {ActionKind::kBodyHeight, {}, true, z_home},
                                    {ActionKind::kReplace, kPairs[0], true},
                                    {ActionKind::kReplace, kPairs[1], true},
                                    {ActionKind::kReplace, kPairs[2], true}});
}

void GaitCore::RequestSit() {
  if (mode_ != Mode::kStanding) return;
  const double z_rest = rest_feet_[0].z();
  StartSequence(Mode::kSittingDown, {{ActionKind::kFinishSwing},
                                     {ActionKind::kBodyNeutral},
                                     {ActionKind::kReplace, kPairs[0], false},
                                     {ActionKind::kReplace, kPairs[1], false},
                                     {ActionKind::kReplace, kPairs[2], false},
                                     {ActionKind::kBodyHeight, {}, false, z_rest}});
}

void GaitCore::RefreshTargets() {
  for (int i = 0; i < kNumLegs; ++i) target_[i] = anchor_[i] + Eigen::Vector3d(0, 0, height_[i]);
}

void GaitCore::BodyStep(const MotionCommand& c, bool to_neutral) {
  BodyOffset next = offset_;
  if (to_neutral) {
    for (int a = 0; a < 6; ++a) {
      const double max_step =
          (a < 3 ? config_.max_body_speed_m_s : config_.max_body_rate_rad_s) * dt_;
      next[a] = offset_[a] - std::clamp(offset_[a], -max_step, max_step);
    }
  } else {
    for (int a = 0; a < 3; ++a) {
      const double v = std::clamp(Finite(c.body_velocity[a]), -config_.max_body_speed_m_s,
                                  config_.max_body_speed_m_s);
      const double w = std::clamp(Finite(c.body_rate[a]), -config_.max_body_rate_rad_s,
                                  config_.max_body_rate_rad_s);
      const double lt = kin_.robot().body_limit_translation_m[a];
      const double lr = kin_.robot().body_limit_rotation_rad[a];
      next[a] = std::clamp(offset_[a] + v * dt_, -lt, lt);
      next[3 + a] = std::clamp(offset_[3 + a] + w * dt_, -lr, lr);
    }
  }
  if (next == offset_) return;
  // The body moves by T_b (old body frame -> new); planted feet by its inverse.
  const Eigen::Isometry3d tb = BodyOffsetPose(offset_).inverse() * BodyOffsetPose(next);
  const Eigen::Isometry3d tb_inv = tb.inverse();
  Eigen::Vector3d d, delta;
  if (config_.ik_mode == IkMode::kOpenLoop) TwistOf(tb, &d, &delta);
  for (int i = 0; i < kNumLegs; ++i) {
    const Eigen::Vector3d moved = tb_inv * anchor_[i];
    if (config_.ik_mode == IkMode::kOpenLoop) {
      // The paper's Eq. 3: the first-order c_Delta motion at the foot, FK(theta), reversed;
      // replaces the exact move in this tick's open-loop increment.
      increment_[i] += -FootDifferentialMotion(d, delta, Foot(i)) - (moved - anchor_[i]);
    }
    anchor_[i] = moved;
  }
  offset_ = next;
}

void GaitCore::SwingSubStep(const Eigen::Vector2d& v, double psi) {
  const int k = ++swing_.k;
  const int km = swing_.k_max;
  if (swing_.kind == SwingKind::kWalk) {
    if (k >= 1) {
      const int n = table_->num_phases();
      const double fl = SwingFraction(k, km), fp = PushFraction(k, km, n);
      const PlanarStep lift(v.x() * fl, v.y() * fl, psi * fl);
      const PlanarStep push(v.x() * fp, v.y() * fp, psi * fp);
      // Re-centring (GaitCoreConfig::recentre): where Table II's remaining sub-steps of this
      // swing would put the foot, against where the centred gait lands it for this command.
      const bool recentre = config_.recentre && (v.squaredNorm() > 0 || psi != 0);
      double rest = 0;  // fraction of the swing's move still to come, this sub-step included
      for (int j = k; j <= km; ++j) rest += SwingFraction(j, km);
      const PlanarStep remaining(v.x() * rest, v.y() * rest, psi * rest);
      const PlanarStep half(0.5 * v.x(), 0.5 * v.y(), 0.5 * psi);
      const Eigen::Isometry3d neutral_to_c = BodyOffsetPose(offset_).inverse();
      const double budget = config_.recentre_step_fraction * gait_.stride_m * fl;
      for (int i = 0; i < kNumLegs; ++i) {
        if (!swing_.legs[i]) {
          anchor_[i] = push.Apply(anchor_[i]);
          continue;
        }
        Eigen::Vector3d next = lift.Apply(anchor_[i]);
        if (recentre && rest > 0) {
          const Eigen::Vector3d target = half.Apply(neutral_to_c * home_feet_[i]);
          Eigen::Vector2d c = (target - remaining.Apply(anchor_[i])).head<2>() * (fl / rest);
          if (c.norm() > budget) c *= budget / c.norm();
          next.head<2>() += c;
        }
        anchor_[i] = next;
      }
    }
  } else if (k >= 1) {
    const double s = static_cast<double>(k) / km;
    for (int i = 0; i < kNumLegs; ++i) {
      if (!swing_.legs[i]) continue;
      if (k == km) {
        anchor_[i].head<2>() = swing_.goal[i].head<2>();
      } else {
        anchor_[i].head<2>() =
            swing_.start[i].head<2>() + s * (swing_.goal[i].head<2>() - swing_.start[i].head<2>());
      }
    }
  }
  for (int i = 0; i < kNumLegs; ++i) {
    if (!swing_.legs[i]) continue;
    height_[i] = FootHeightAfter(k, km, swing_.lift_mag);  // Eq. 4 in closed form: 0 at k_max
    lifted_[i] = true;  // in the air during this tick (lift-off at k = 0 .. touch-down at k_max)
  }
}

void GaitCore::WalkStep(const MotionCommand& c, bool allow_start) {
  Eigen::Vector2d v(Finite(c.walk_m.x()), Finite(c.walk_m.y()));
  const double norm = v.norm();
  if (norm > gait_.stride_m) v *= gait_.stride_m / norm;
  const double yaw =
      std::clamp(Finite(c.yaw_rate), -config_.max_yaw_rate_rad_s, config_.max_yaw_rate_rad_s);
  if (!swing_.active) {
    const bool moving = v.norm() > 1e-9 || std::abs(yaw) > 1e-9;
    if (!allow_start || !moving) return;
    swing_ = Swing{};
    swing_.active = true;
    swing_.kind = SwingKind::kWalk;
    swing_.legs = table_->phases[phase_];
    swing_.k = -1;
    swing_.k_max = gait_.k_max;
    swing_.lift_mag = lift_mag_;
  }
  // psi: the yaw turned per swing, yaw rate times the swing's duration (k_max + 1 ticks).
  const double psi = yaw * (swing_.k_max + 1) * dt_;
  SwingSubStep(swing_.kind == SwingKind::kWalk ? v : Eigen::Vector2d::Zero(), psi);
}

void GaitCore::StartReplace(const std::array<bool, kNumLegs>& legs, bool to_home) {
  swing_ = Swing{};
  swing_.active = true;
  swing_.kind = SwingKind::kReplace;
  swing_.legs = legs;
  swing_.k = -1;
  const FootArray& goal = to_home ? home_feet_ : rest_feet_;
  double longest = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    swing_.start[i] = anchor_[i];
    swing_.goal[i] = Eigen::Vector3d(goal[i].x(), goal[i].y(), anchor_[i].z());
    if (legs[i]) longest = std::max(longest, (swing_.goal[i] - swing_.start[i]).norm());
  }
  // No faster than walking at full stride: the sub-steps of a re-placement swing move a foot
  // at most stride / k_max each (the home and rest stances are 7 cm apart).
  const double max_move = gait_.stride_m / gait_.k_max;
  swing_.k_max = std::max(gait_.k_max, static_cast<int>(std::ceil(longest / max_move - 1e-9)));
  swing_.k_max = std::min(swing_.k_max, 10000);
  swing_.lift_mag = LiftMagnitudeForHeight(gait_.foot_height_m, swing_.k_max);
}

bool GaitCore::SequenceStep(const MotionCommand& c) {
  while (action_ < sequence_.size()) {
    const Action& a = sequence_[action_];
    bool done = false, used_tick = true;
    switch (a.kind) {
      case ActionKind::kJointRamp: {
        activity_ = "moving the joints to the rest pose";
        bool at_rest = true;
        for (int i = 0; i < kNumLegs; ++i)
          at_rest = at_rest && (q_[i] - rest_q_[i]).cwiseAbs().maxCoeff() == 0;
        if (at_rest) {
          used_tick = false;
          done = true;
          break;
        }
        joint_ramp_ = true;
        at_rest = true;
        for (int i = 0; i < kNumLegs; ++i) {
          const JointVector step =
              (rest_q_[i] - q_[i]).cwiseMax(-config_.ramp_step_rad).cwiseMin(config_.ramp_step_rad);
          q_[i] += step;
          if ((q_[i] - rest_q_[i]).cwiseAbs().maxCoeff() < 1e-12) q_[i] = rest_q_[i];
          at_rest = at_rest && q_[i] == rest_q_[i];
          anchor_[i] = kin_.leg(i).FootPosition(q_[i]);
          height_[i] = 0;
        }
        done = at_rest;
        break;
      }
      case ActionKind::kBodyHeight: {
        activity_ = a.z_goal < anchor_[0].z() ? "raising the body" : "lowering the body";
        if (action_tick_ == 0) action_start_ = anchor_;
        ++action_tick_;
        const double s = Smoothstep(static_cast<double>(action_tick_) / config_.stand_rise_ticks);
        for (int i = 0; i < kNumLegs; ++i)
          anchor_[i].z() = action_start_[i].z() + (a.z_goal - action_start_[i].z()) * s;
        done = action_tick_ >= config_.stand_rise_ticks;
        if (done)
          for (int i = 0; i < kNumLegs; ++i) anchor_[i].z() = a.z_goal;
        break;
      }
      case ActionKind::kReplace: {
        activity_ = a.to_home ? "placing the feet at the home stance"
                              : "placing the feet at the rest stance";
        if (action_tick_ == 0) StartReplace(a.legs, a.to_home);
        ++action_tick_;
        SwingSubStep(Eigen::Vector2d::Zero(), 0);
        done = swing_.k >= swing_.k_max;
        break;
      }
      case ActionKind::kFinishSwing: {
        activity_ = "finishing the step";
        if (!swing_.active) {
          used_tick = false;
          done = true;
          break;
        }
        WalkStep(MotionCommand{}, /*allow_start=*/false);
        done = swing_.k >= swing_.k_max;
        break;
      }
      case ActionKind::kBodyNeutral: {
        activity_ = "bringing the body back to neutral";
        if (offset_.isZero(0)) {
          used_tick = false;
          done = true;
          break;
        }
        BodyStep(c, /*to_neutral=*/true);
        done = offset_.isZero(0);
        break;
      }
    }
    if (done) {
      ++action_;
      action_tick_ = 0;
    }
    if (used_tick) break;
  }
  return action_ >= sequence_.size();
}

void GaitCore::SetMeasured(const JointArray* q) {
  have_measured_ = q != nullptr;
  if (q) measured_ = *q;
}

std::array<double, kNumLegs> MeasuredClearance(const RobotKinematics& kin,
                                               const JointArray& measured,
                                               const std::array<bool, kNumLegs>& stance) {
  FootArray feet;
  int n = 0;
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (int i = 0; i < kNumLegs; ++i) {
    feet[i] = kin.leg(i).FootPosition(measured[i]);
    if (!stance[i]) continue;
    const Eigen::Vector3d row(1, feet[i].x(), feet[i].y());
    ata += row * row.transpose();
    atb += row * feet[i].z();
    ++n;
  }
  std::array<double, kNumLegs> out;
  out.fill(std::numeric_limits<double>::quiet_NaN());
  if (n < 3 || !(std::abs(ata.determinant()) > 1e-12)) return out;
  const Eigen::Vector3d plane = ata.ldlt().solve(atb);  // z = a + b x + c y
  for (int i = 0; i < kNumLegs; ++i)
    out[i] = feet[i].z() - (plane[0] + plane[1] * feet[i].x() + plane[2] * feet[i].y());
  return out;
}

bool GaitCore::AwaitTouchdown() {
  if (config_.touchdown_timeout_ticks == 0 || !have_measured_) return false;
  std::array<bool, kNumLegs> stance;
  for (int i = 0; i < kNumLegs; ++i) stance[i] = !swing_.legs[i];
  const std::array<double, kNumLegs> clearance = MeasuredClearance(kin_, measured_, stance);
  bool landed = true;
  for (int i = 0; i < kNumLegs; ++i) {
    if (!swing_.legs[i]) continue;
    // Without a plane (fewer than three feet planted): against the commanded touch-down point.
    const double above = std::isfinite(clearance[i])
                             ? clearance[i]
                             : kin_.leg(i).FootPosition(measured_[i]).z() - Foot(i).z();
    if (!(above <= config_.touchdown_tolerance_m)) landed = false;
  }
  if (landed) return false;
  if (touchdown_waited_ >= config_.touchdown_timeout_ticks) {
    ++touchdown_timeout_count_;
    return false;
  }
  return true;
}

void GaitCore::Step(const MotionCommand& command) {
  joint_ramp_ = false;
  for (int i = 0; i < kNumLegs; ++i) {
    saturated_[i] = 0;
    increment_[i].setZero();
  }
  // A swing whose touch-down was the last tick's sub-step ends now, unless its feet are
  // measured still above the ground they were sent to (touch-down confirmation).
  awaiting_touchdown_ = false;
  if (swing_.active && swing_.k >= swing_.k_max) {
    if (AwaitTouchdown()) {
      awaiting_touchdown_ = true;
      ++touchdown_waited_;
      ++touchdown_wait_count_;
    } else {
      if (swing_.kind == SwingKind::kWalk) phase_ = (phase_ + 1) % table_->num_phases();
      swing_.active = false;
      touchdown_waited_ = 0;
      for (int i = 0; i < kNumLegs; ++i) {
        if (swing_.legs[i]) height_[i] = 0;
        lifted_[i] = false;
      }
    }
  }
  const FootArray before = target_;
  switch (mode_) {
    case Mode::kResting:
      activity_ = "resting";
      break;
    case Mode::kStandingUp:
    case Mode::kSittingDown:
      if (awaiting_touchdown_) {
        activity_ = kAwaitingTouchdown;
      } else if (SequenceStep(command)) {
        mode_ = mode_ == Mode::kStandingUp ? Mode::kStanding : Mode::kResting;
        activity_ = mode_ == Mode::kStanding ? "" : "resting";
        sequence_.clear();
      }
      break;
    case Mode::kStanding:
      activity_ = awaiting_touchdown_ ? kAwaitingTouchdown : "";
      ApplyPendingGait();
      BodyStep(command, /*to_neutral=*/false);
      if (!awaiting_touchdown_) WalkStep(command, /*allow_start=*/true);
      break;
  }
  RefreshTargets();
  if (joint_ramp_) return;
  // increment_ so far holds the open-loop body correction (first-order minus exact); add the
  // exact change of the targets.
  for (int i = 0; i < kNumLegs; ++i) increment_[i] += target_[i] - before[i];
  TrackTargets();
}

void GaitCore::TrackTargets() {
  for (int i = 0; i < kNumLegs; ++i) {
    const LegKinematics& leg = kin_.leg(i);
    Eigen::Vector3d foot;
    Eigen::Matrix3d jac;
    leg.FootPositionAndJacobian(q_[i], &foot, &jac);
    const Eigen::Vector3d d =
        config_.ik_mode == IkMode::kClosedLoop ? Eigen::Vector3d(target_[i] - foot) : increment_[i];
    const DiffIkResult r = DiffIkStep(leg, q_[i], jac, d, config_.ik);
    q_[i] = r.q;
    saturated_[i] = r.saturated;
    for (int j = 0; j < 3; ++j) saturation_count_ += (r.saturated >> j) & 1;
    damped_count_ += r.damped ? 1 : 0;
  }
}

}  // namespace hexapod::gait
