#pragma once

// The gait core: the paper's method for the whole robot, one control tick at a time.
//
// State per leg: an anchor (where the foot is, or would be, on the ground, in the centre
// frame C) and a swing height h; the nominal foot target is anchor + h * z. Each tick:
//   1. body manipulation: the body offset moves by the commanded rates (clamped to the
//      description's body_limits) and every anchor by the inverse of that body motion;
//   2. walking: one sub-step k of the current swing phase: Eq. 4 for the lifted legs'
//      height, Table II (generalised, see gait_table.h) for the horizontal moves, with the
//      yaw rate turning the feet along arcs about the body centre;
//   3. differential IK per leg (diff_ik.h): closed loop (D = target - FK(theta)) or the
//      paper's open loop (D = Eq. 3's increment, integrated by Eq. 2).
// One tick is one sub-step: a swing lasts k_max + 1 ticks, plus any ticks it waits for its
// feet to be measured down (touch-down confirmation). The yaw turned per swing is the yaw
// rate times k_max + 1 ticks, so waits lower the effective turning rate as they lower the
// walking speed.
//
// Modes: resting (body on the ground) -> standing up (raise the body with the feet planted,
// then re-place the feet pair by pair with an Eq. 4 swing to the home stance) -> standing
// (walking and body manipulation, any combination) -> sitting down (finish the swing, body
// back to neutral, feet re-placed pair by pair to the rest stance, body lowered) -> resting.
//
// Pure: no clock, no I/O; deterministic. Not thread-safe.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "gait_controller/body_motion.h"
#include "gait_controller/diff_ik.h"
#include "gait_controller/gait_core_config.h"
#include "gait_controller/gait_table.h"
#include "gait_controller/touchdown.h"
#include "robot_model/description.h"
#include "robot_model/kinematics.h"

namespace hexapod::gait {

/// What does not change while the robot runs (MuJoCo's mjModel): the kinematics, the
/// settings, the home and rest stances.
struct GaitModel {
  GaitModel(const RobotDescription& robot, const GaitCoreConfig& config);
  RobotKinematics kin;
  GaitCoreConfig config;
  double dt;  // s, one tick
  FootArray home_feet{}, rest_feet{};
  LegJointArray rest_q{};
};

namespace internal {
enum class SwingKind { kWalk, kReplace };
struct Swing {
  bool active = false;
  SwingKind kind = SwingKind::kWalk;
  std::array<bool, kNumLegs> legs{};
  int k = -1, k_max = 10;
  double lift_mag = 0;
  // kReplace: anchors at lift-off and at touch-down (zeroed: Eigen leaves them unset).
  FootArray start = ZeroFeet(), goal = ZeroFeet();
  // Adaptive footing (footing.cpp): the foot's contact has gone since lift-off; it is down;
  // how far below its nominal landing height it has searched, m.
  std::array<bool, kNumLegs> left_ground{}, landed{};
  std::array<double, kNumLegs> searched{};
  std::array<double, kNumLegs> measured_before{};  // the foot's measured height, last tick
  std::array<int, kNumLegs> blocked_ticks{};       // ticks the search found it stopped
};
enum class ActionKind { kJointRamp, kBodyHeight, kReplace, kFinishSwing, kBodyNeutral };
struct Action {
  ActionKind kind;
  std::array<bool, kNumLegs> legs{};  // kReplace
  bool to_home = true;                // kReplace: home stance, else rest stance
  double z_goal = 0;                  // kBodyHeight: anchor height at the end, m
};

}  // namespace internal

/// Everything that changes (MuJoCo's mjData): a value, so that a state can be copied,
/// compared, kept and restored (GaitCore::Restore), e.g. to start a replay from a snapshot.
struct GaitState {
  using Swing = internal::Swing;
  using Action = internal::Action;
  Mode mode = Mode::kResting;
  LegJointArray q{};
  FootArray anchor{}, target{}, increment{};
  std::array<double, kNumLegs> height{};
  std::array<bool, kNumLegs> lifted{};
  BodyOffset offset = BodyOffset::Zero();
  Swing swing;
  int phase = 0;
  const GaitTable* table = nullptr;  // a built-in table (static)
  GaitParams gait, pending_gait;
  bool gait_pending = false;
  double lift_mag = 0;
  bool joint_ramp = false;  // this tick the joints were set directly (no IK)

  bool have_measured = false;
  LegJointArray measured{};
  bool awaiting_touchdown = false;
  int touchdown_waited = 0;  // ticks waited at the end of the current swing
  int64_t touchdown_wait_count = 0, touchdown_timeout_count = 0;
  std::array<bool, kNumLegs> contact{};  // the contact estimate for the next Step
  double ground_height = 0;  // m, the body raised with the ground under the feet (adaptive)
  // Feet, adaptive footing: stopped early by their load, found stopped by the position error
  // while searching, at the search's limit.
  int64_t early_touchdown_count = 0, blocked_touchdown_count = 0, search_limit_count = 0;

  std::vector<Action> sequence;
  size_t action = 0;
  int action_tick = 0;
  FootArray action_start{};  // kBodyHeight: anchors when the move began
  std::string activity;

  std::array<int, kNumLegs> saturated{};
  int64_t saturation_count = 0, damped_count = 0;

  // Failed legs: lifted clear and held in the centre frame; the gait walks without them.
  std::array<bool, kNumLegs> failed{};
  std::array<bool, kNumLegs> returning{};  // no longer failed, on its way down to home
  Eigen::Vector3d support_shift = Eigen::Vector3d::Zero();  // m, body towards the stance, and up
  Eigen::Vector2d level = Eigen::Vector2d::Zero();  // rad, roll and pitch added by levelling
  Eigen::Vector2d level_goal = Eigen::Vector2d::Zero();
  double stability_margin_m = 0;  // of the commanded stance
};

class GaitCore {
 public:
  GaitCore(const RobotDescription& robot, const GaitCoreConfig& config);

  /// The whole changing state, and a state to continue from (one this core, or one of the
  /// same model, produced).
  const GaitState& state() const { return s_; }
  void Restore(const GaitState& state) { s_ = state; }

  /// (Re)starts from joint angles q (clamped to the limits, non-finite -> mid-range), in
  /// `mode` (kResting or kStanding), feet on the ground where FK(q) puts them, body neutral.
  void Reset(const LegJointArray& q, Mode mode = Mode::kResting);

  /// Level requests: stand up from resting, sit down from standing. Otherwise ignored.
  void RequestStand();
  void RequestSit();
  /// New gait parameters, in force from the next swing boundary (immediately for the
  /// stride). Returns false and changes nothing when they are invalid.
  bool SetGait(const GaitParams& params);

  /// The measured joint angles for the next Step (touch-down confirmation), or nullptr when
  /// there is no fresh measurement. The pointer is not kept.
  void SetMeasured(const LegJointArray* q);

  /// Each foot's contact as the loads say (contact_estimator.h), for the next Step: adaptive
  /// footing uses it while the measurement is fresh (SetMeasured).
  void SetContacts(const std::array<bool, kNumLegs>& contact) { s_.contact = contact; }

  /// Marks legs failed (or, all false, none). A failed leg stops swinging and pushing at
  /// once, rises `failed_leg_lift_m` above its home foot position and is held there; the next
  /// swing starts the five-leg gait without it (FiveLegGait), the body shifts towards the
  /// centroid of the remaining feet, and the gait asked for returns when no leg is failed.
  /// With two or more legs failed it stands still. Standing up and sitting down are refused
  /// while a leg is failed.
  void SetFailedLegs(const std::array<bool, kNumLegs>& failed);

  /// The levelling correction (body_levelling.h), roll and pitch in rad: while standing the
  /// body turns towards it on top of the commanded offset, at the body rate limit; sitting
  /// down brings it back to zero. Non-finite values count as zero.
  void SetLevelling(const Eigen::Vector2d& roll_pitch);

  /// One control tick.
  void Step(const MotionCommand& command);

  // --- State after the last Step (or Reset). ---
  Mode mode() const { return s_.mode; }
  const LegJointArray& joints() const { return s_.q; }
  const FootArray& targets() const { return s_.target; }
  /// FK of the current joint angles (computed on demand).
  Eigen::Vector3d Foot(int leg) const { return model_.kin.leg(leg).FootPosition(s_.q[leg]); }
  bool lifted(int leg) const { return s_.lifted[leg]; }
  int num_lifted() const;
  bool walking() const { return s_.swing.active && s_.swing.kind == internal::SwingKind::kWalk; }
  bool swinging() const { return s_.swing.active; }
  /// Index of the current (or, when not swinging, the next) phase in the gait table.
  int phase() const { return s_.phase; }
  int k() const { return s_.swing.active ? s_.swing.k : -1; }  // sub-step just done, -1 idle
  /// This tick the swing's sub-steps were done and it waited for its feet to touch down.
  bool awaiting_touchdown() const { return s_.awaiting_touchdown; }
  int64_t touchdown_wait_count() const { return s_.touchdown_wait_count; }        // ticks waited
  int64_t touchdown_timeout_count() const { return s_.touchdown_timeout_count; }  // gave up
  /// Adaptive footing: feet stopped before their nominal landing height, searching feet found
  /// stopped by their position error, feet that reached the search depth without touching,
  /// and the body's height with the ground under it (m).
  int64_t early_touchdown_count() const { return s_.early_touchdown_count; }
  int64_t blocked_touchdown_count() const { return s_.blocked_touchdown_count; }
  int64_t search_limit_count() const { return s_.search_limit_count; }
  double ground_height() const { return s_.ground_height; }
  /// The roll and pitch (rad) that put the body parallel to the least-squares plane through
  /// the feet on the ground, in the neutral frame; zero when they span no plane (footing.cpp).
  /// The neutral frame moves with the levelling, so a foot's place in it does not: this is the
  /// ground's attitude itself, a goal for SetLevelling.
  Eigen::Vector2d GroundPlaneAttitude() const;
  const GaitTable& table() const { return *s_.table; }
  const GaitParams& gait() const { return s_.gait; }
  /// The gait in force after the next swing boundary (the pending change, else gait()).
  const GaitParams& requested_gait() const { return s_.gait_pending ? s_.pending_gait : s_.gait; }
  double lift_magnitude() const { return s_.lift_mag; }  // paper's lift_mag for the gait
  const BodyOffset& body_offset() const { return s_.offset; }
  const Eigen::Vector2d& body_level() const { return s_.level; }  // roll, pitch added, rad
  int saturated(int leg) const { return s_.saturated[leg]; }      // bit mask, last tick
  int64_t saturation_count() const { return s_.saturation_count; }
  int64_t damped_count() const { return s_.damped_count; }
  const std::string& activity() const { return s_.activity; }  // what the sequence is doing
  const std::array<bool, kNumLegs>& failed_legs() const { return s_.failed; }
  int num_failed() const;
  /// The body's shift towards the remaining feet, neutral frame x, y, metres.
  const Eigen::Vector3d& support_shift() const { return s_.support_shift; }
  /// Static stability margin of the commanded stance after the last Step, metres
  /// (static_stability.h): feet on the ground = legs neither lifted nor failed.
  double stability_margin() const { return s_.stability_margin_m; }
  const RobotKinematics& kinematics() const { return model_.kin; }
  const GaitCoreConfig& config() const { return model_.config; }
  /// The foot positions of the home (standing) and rest stances, body neutral.
  const FootArray& home_feet() const { return model_.home_feet; }
  const FootArray& rest_feet() const { return model_.rest_feet; }

 private:
  void ApplyPendingGait();
  void BodyStep(const MotionCommand& c, bool to_neutral);
  void WalkStep(const MotionCommand& c, bool allow_start);
  // The stand and sit sequences (gait_sequences.cpp).
  void StartReplace(const std::array<bool, kNumLegs>& legs, bool to_home);
  void SwingSubStep(const Eigen::Vector2d& v, double psi);
  bool SequenceStep(const MotionCommand& c);  // true when the sequence finished
  void TrackTargets();
  void StartSequence(Mode mode, std::vector<internal::Action> actions);
  void RefreshTargets();
  bool AwaitTouchdown();  // at the end of a swing: wait one more tick for its feet? (touchdown.cpp)
  // Adaptive footing (footing.cpp).
  bool FeelsGround() const;  // adaptive footing, with a fresh measurement, in a walking swing
  void DetectLanding();      // before a sub-step: feet whose loads say they are down stop
  bool SearchForGround();    // at the end of a swing: lower the feet still in the air one tick?
  bool OnGround(int leg) const;
  double LandingHeight(int leg) const;  // the anchor's height for a foot that touched
  void Land(int leg);                   // the swing's foot is down: where it touched
  double GroundHeightGoal() const;
  // Failed legs (failed_legs.cpp).
  const GaitTable& TableInForce() const;
  Eigen::Vector3d SupportShiftGoal() const;
  bool SupportShiftDone() const;
  void HoldFailedLegs();
  void UpdateStabilityMargin();
  Eigen::Isometry3d ToNeutral() const;  // centre frame -> neutral frame, support shift included

  GaitModel model_;
  GaitState s_;
};

}  // namespace hexapod::gait
