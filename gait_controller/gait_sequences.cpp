// The stand-up and sit-down sequences of the gait core: the body raised or lowered with the
// feet planted, the feet re-placed pair by pair (four always planted).

#include <algorithm>
#include <cmath>

#include "gait_controller/gait_core.h"

namespace hexapod::gait {
namespace {

// Smooth 0 -> 1 with zero velocity at both ends (cubic smoothstep); s(1) == 1 exactly.
double Smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// Pairs of opposite legs, the stand-up and sit-down order (four feet always planted).
constexpr std::array<std::array<bool, kNumLegs>, 3> kPairs = {{
    {true, false, false, true, false, false},
    {false, true, false, false, true, false},
    {false, false, true, false, false, true},
}};

}  // namespace

using internal::Action;
using internal::ActionKind;
using internal::Swing;
using internal::SwingKind;

void GaitCore::StartSequence(Mode mode, std::vector<Action> actions) {
  s_.mode = mode;
  s_.sequence = std::move(actions);
  s_.action = 0;
  s_.action_tick = 0;
}

void GaitCore::RequestStand() {
  if (s_.mode != Mode::kResting || num_failed() > 0) return;
  const double z_home = model_.home_feet[0].z();
  StartSequence(Mode::kStandingUp, {{ActionKind::kJointRamp},
                                    {ActionKind::kBodyHeight, {}, true, z_home},
                                    {ActionKind::kReplace, kPairs[0], true},
                                    {ActionKind::kReplace, kPairs[1], true},
                                    {ActionKind::kReplace, kPairs[2], true}});
}

void GaitCore::RequestSit() {
  if (s_.mode != Mode::kStanding || num_failed() > 0) return;
  const double z_rest = model_.rest_feet[0].z();
  StartSequence(Mode::kSittingDown, {{ActionKind::kFinishSwing},
                                     {ActionKind::kBodyNeutral},
                                     {ActionKind::kReplace, kPairs[0], false},
                                     {ActionKind::kReplace, kPairs[1], false},
                                     {ActionKind::kReplace, kPairs[2], false},
                                     {ActionKind::kBodyHeight, {}, false, z_rest}});
}

void GaitCore::StartReplace(const std::array<bool, kNumLegs>& legs, bool to_home) {
  s_.swing = Swing{};
  s_.swing.active = true;
  s_.swing.kind = SwingKind::kReplace;
  s_.swing.legs = legs;
  s_.swing.k = -1;
  const FootArray& goal = to_home ? model_.home_feet : model_.rest_feet;
  double longest = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    s_.swing.start[i] = s_.anchor[i];
    s_.swing.goal[i] = Eigen::Vector3d(goal[i].x(), goal[i].y(), s_.anchor[i].z());
    if (legs[i]) longest = std::max(longest, (s_.swing.goal[i] - s_.swing.start[i]).norm());
  }
  // No faster than walking at full stride: the sub-steps of a re-placement swing move a foot
  // at most stride / k_max each (the home and rest stances are 7 cm apart).
  const double max_move = s_.gait.stride_m / s_.gait.k_max;
  s_.swing.k_max = std::max(s_.gait.k_max, static_cast<int>(std::ceil(longest / max_move - 1e-9)));
  s_.swing.k_max = std::min(s_.swing.k_max, 10000);
  s_.swing.lift_mag = LiftMagnitudeForHeight(s_.gait.foot_height_m, s_.swing.k_max);
}

bool GaitCore::SequenceStep(const MotionCommand& c) {
  while (s_.action < s_.sequence.size()) {
    const Action& a = s_.sequence[s_.action];
    bool done = false, used_tick = true;
    switch (a.kind) {
      case ActionKind::kJointRamp: {
        s_.activity = "moving the joints to the rest pose";
        bool at_rest = true;
        for (int i = 0; i < kNumLegs; ++i)
          at_rest = at_rest && (s_.q[i] - model_.rest_q[i]).cwiseAbs().maxCoeff() == 0;
        if (at_rest) {
          used_tick = false;
          done = true;
          break;
        }
        s_.joint_ramp = true;
        at_rest = true;
        for (int i = 0; i < kNumLegs; ++i) {
          const JointVector step = (model_.rest_q[i] - s_.q[i])
                                       .cwiseMax(-model_.config.ramp_step_rad)
                                       .cwiseMin(model_.config.ramp_step_rad);
          s_.q[i] += step;
          if ((s_.q[i] - model_.rest_q[i]).cwiseAbs().maxCoeff() < 1e-12)
            s_.q[i] = model_.rest_q[i];
          at_rest = at_rest && s_.q[i] == model_.rest_q[i];
          s_.anchor[i] = model_.kin.leg(i).FootPosition(s_.q[i]);
          s_.height[i] = 0;
        }
        done = at_rest;
        break;
      }
      case ActionKind::kBodyHeight: {
        s_.activity = a.z_goal < s_.anchor[0].z() ? "raising the body" : "lowering the body";
        if (s_.action_tick == 0) s_.action_start = s_.anchor;
        ++s_.action_tick;
        const double s =
            Smoothstep(static_cast<double>(s_.action_tick) / model_.config.stand_rise_ticks);
        for (int i = 0; i < kNumLegs; ++i)
          s_.anchor[i].z() = s_.action_start[i].z() + (a.z_goal - s_.action_start[i].z()) * s;
        done = s_.action_tick >= model_.config.stand_rise_ticks;
        if (done)
          for (int i = 0; i < kNumLegs; ++i) s_.anchor[i].z() = a.z_goal;
        break;
      }
      case ActionKind::kReplace: {
        s_.activity = a.to_home ? "placing the feet at the home stance"
                                : "placing the feet at the rest stance";
        if (s_.action_tick == 0) StartReplace(a.legs, a.to_home);
        ++s_.action_tick;
        SwingSubStep(Eigen::Vector2d::Zero(), 0);
        done = s_.swing.k >= s_.swing.k_max;
        break;
      }
      case ActionKind::kFinishSwing: {
        s_.activity = "finishing the step";
        if (!s_.swing.active) {
          used_tick = false;
          done = true;
          break;
        }
        WalkStep(MotionCommand{}, /*allow_start=*/false);
        done = s_.swing.k >= s_.swing.k_max;
        break;
      }
      case ActionKind::kBodyNeutral: {
        s_.activity = "bringing the body back to neutral";
        if (s_.offset.isZero(0) && s_.level.isZero(0)) {
          used_tick = false;
          done = true;
          break;
        }
        BodyStep(c, /*to_neutral=*/true);
        done = s_.offset.isZero(0) && s_.level.isZero(0);
        break;
      }
    }
    if (done) {
      ++s_.action;
      s_.action_tick = 0;
    }
    if (used_tick) break;
  }
  return s_.action >= s_.sequence.size();
}

}  // namespace hexapod::gait
