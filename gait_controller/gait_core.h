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
#include "gait_controller/gait_table.h"
#include "robot_model/description.h"
#include "robot_model/kinematics.h"

namespace hexapod::gait {

using JointArray = std::array<JointVector, kNumLegs>;     // radians, per leg [hip, knee, ankle]
using FootArray = std::array<Eigen::Vector3d, kNumLegs>;  // metres, centre frame
inline FootArray ZeroFeet() {
  FootArray f;
  f.fill(Eigen::Vector3d::Zero());
  return f;
}

enum class Mode { kResting, kStandingUp, kStanding, kSittingDown };

/// Touch-down confirmation's measure: each foot's height (m) above the ground as the robot
/// itself measures it, the least-squares plane z = a + b x + c y through the measured feet
/// (FK of `measured`, centre frame) of the legs marked in `stance`. A tilted or sagging body
/// cancels out, since both sides come from the same encoders. NaN everywhere when fewer than
/// three stance feet span a plane.
std::array<double, kNumLegs> MeasuredClearance(const RobotKinematics& kin,
                                               const JointArray& measured,
                                               const std::array<bool, kNumLegs>& stance);
const char* ModeName(Mode mode);

/// What the driver asks for in one tick, SI units, centre frame. Non-finite values are
/// treated as zero; magnitudes are clamped by the core (stride, rate limits, body limits).
struct MotionCommand {
  Eigen::Vector2d walk_m = Eigen::Vector2d::Zero();         // V: lifted-foot travel per swing, m
  double yaw_rate = 0;                                      // rad/s, + counter-clockwise from above
  Eigen::Vector3d body_velocity = Eigen::Vector3d::Zero();  // m/s, +z raises the body
  Eigen::Vector3d body_rate = Eigen::Vector3d::Zero();      // rad/s: roll, pitch, yaw rates
  bool IsNeutral() const;
};

struct GaitParams {
  std::string name = "pair";      // a built-in gait (gait_table.h)
  double stride_m = 0.04;         // largest |V|, m (> 0)
  double foot_height_m = 0.0175;  // discrete swing apex, m (> 0)
  int k_max = 10;                 // sub-steps per swing are k = 0..k_max (>= 1)
};

/// Touch-down confirmation defaults: wait up to 0.2 s (four servo time constants at the
/// XL430's default position gain, gait_controller/README.md) for feet within 1 mm.
inline constexpr double kDefaultTouchdownTimeoutS = 0.2;
inline constexpr double kDefaultTouchdownToleranceM = 0.001;

struct GaitCoreConfig {
  double control_rate_hz = 50;  // ticks per second (> 0)
  IkMode ik_mode = IkMode::kClosedLoop;
  DiffIkParams ik;  // ik.max_joint_step_rad: the servo's travel in one tick
  GaitParams gait;
  int stand_rise_ticks = 100;        // body rise (and lowering) duration, ticks (>= 1)
  double max_body_speed_m_s = 0.05;  // clamp of |body_velocity| per axis
  double max_body_rate_rad_s = 0.5;  // clamp of |body_rate| per axis
  double max_yaw_rate_rad_s = 1.0;   // clamp of |yaw_rate| while walking
  double ramp_step_rad = 0.03;       // joint-space ramp to the rest pose, per tick (> 0)
  /// Touch-down confirmation: a swing ends only when every one of its feet, measured (FK of
  /// the measured joint angles), is within `touchdown_tolerance_m` of the plane through the
  /// measured stance feet (MeasuredClearance), or after `touchdown_timeout_ticks` ticks of
  /// waiting (0: never wait, the paper's fixed timing). Until then the swing's feet count as lifted and the next swing does not
  /// start; body manipulation goes on. Without a fresh measurement it does not wait.
  int touchdown_timeout_ticks = 10;  // FromDescription: kDefaultTouchdownTimeoutS at the rate
  double touchdown_tolerance_m = kDefaultTouchdownToleranceM;
  /// Stance re-centring. Table II moves every foot relative to where it is, so a changing walk
  /// vector or yaw rate leaves the stance wherever the changes put it: it random-walks away
  /// from home until the joints saturate (measured: 0.2 m in 40 s of a stick moved every
  /// 0.14 s). With `recentre`, a lifted foot also steers towards its landing point of the
  /// centred gait for the current command (its home position moved by half this swing's
  /// planar step), by at most `recentre_step_fraction` * stride / k_max per sub-step on top
  /// of Table II's move (2: a swing may correct by up to two strides, so that even a stick
  /// reversed every swing cannot outrun it). For a steady command the centred gait *is* Table II's (the correction
  /// is zero once the stance is centred); a zero command finishes a swing vertically as before.
  bool recentre = true;
  double recentre_step_fraction = 2.0;

  /// Defaults from the description: rate, gait, stand duration, servo step.
  static GaitCoreConfig FromDescription(const RobotDescription& robot);
  /// Throws std::invalid_argument naming the field when a value is out of range.
  void Validate() const;
};

class GaitCore {
 public:
  GaitCore(const RobotDescription& robot, const GaitCoreConfig& config);

  /// (Re)starts from joint angles q (clamped to the limits, non-finite -> mid-range), in
  /// `mode` (kResting or kStanding), feet on the ground where FK(q) puts them, body neutral.
  void Reset(const JointArray& q, Mode mode = Mode::kResting);

  /// Level requests: stand up from resting, sit down from standing. Otherwise ignored.
  void RequestStand();
  void RequestSit();
  /// New gait parameters, in force from the next swing boundary (immediately for the
  /// stride). Returns false and changes nothing when they are invalid.
  bool SetGait(const GaitParams& params);

  /// The measured joint angles for the next Step (touch-down confirmation), or nullptr when
  /// there is no fresh measurement. The pointer is not kept.
  void SetMeasured(const JointArray* q);

  /// One control tick.
  void Step(const MotionCommand& command);

  // --- State after the last Step (or Reset). ---
  Mode mode() const { return mode_; }
  const JointArray& joints() const { return q_; }
  const FootArray& targets() const { return target_; }
  /// FK of the current joint angles (computed on demand).
  Eigen::Vector3d Foot(int leg) const { return kin_.leg(leg).FootPosition(q_[leg]); }
  bool lifted(int leg) const { return lifted_[leg]; }
  int num_lifted() const;
  bool walking() const { return swing_.active && swing_.kind == SwingKind::kWalk; }
  bool swinging() const { return swing_.active; }
  /// Index of the current (or, when not swinging, the next) phase in the gait table.
  int phase() const { return phase_; }
  int k() const { return swing_.active ? swing_.k : -1; }  // sub-step just done, -1 idle
  /// This tick the swing's sub-steps were done and it waited for its feet to touch down.
  bool awaiting_touchdown() const { return awaiting_touchdown_; }
  int64_t touchdown_wait_count() const { return touchdown_wait_count_; }  // ticks waited
  int64_t touchdown_timeout_count() const { return touchdown_timeout_count_; }  // gave up
  const GaitTable& table() const { return *table_; }
  const GaitParams& gait() const { return gait_; }
  /// The gait in force after the next swing boundary (the pending change, else gait()).
  const GaitParams& requested_gait() const { return gait_pending_ ? pending_gait_ : gait_; }
  double lift_magnitude() const { return lift_mag_; }  // paper's lift_mag for the gait
  const BodyOffset& body_offset() const { return offset_; }
  int saturated(int leg) const { return saturated_[leg]; }  // bit mask, last tick
  int64_t saturation_count() const { return saturation_count_; }
  int64_t damped_count() const { return damped_count_; }
  const std::string& activity() const { return activity_; }  // what the sequence is doing
  const RobotKinematics& kinematics() const { return kin_; }
  const GaitCoreConfig& config() const { return config_; }
  /// The foot positions of the home (standing) and rest stances, body neutral.
  const FootArray& home_feet() const { return home_feet_; }
  const FootArray& rest_feet() const { return rest_feet_; }

 private:
  enum class SwingKind { kWalk, kReplace };
  struct Swing {
    bool active = false;
    SwingKind kind = SwingKind::kWalk;
    std::array<bool, kNumLegs> legs{};
    int k = -1, k_max = 10;
    double lift_mag = 0;
    // kReplace: anchors at lift-off and at touch-down (zeroed: Eigen leaves them unset).
    FootArray start = ZeroFeet(), goal = ZeroFeet();
  };
  enum class ActionKind { kJointRamp, kBodyHeight, kReplace, kFinishSwing, kBodyNeutral };
  struct Action {
    ActionKind kind;
    std::array<bool, kNumLegs> legs{};  // kReplace
    bool to_home = true;                // kReplace: home stance, else rest stance
    double z_goal = 0;                  // kBodyHeight: anchor height at the end, m
  };

  void ApplyPendingGait();
  void BodyStep(const MotionCommand& c, bool to_neutral);
  void WalkStep(const MotionCommand& c, bool allow_start);
  void StartReplace(const std::array<bool, kNumLegs>& legs, bool to_home);
  void SwingSubStep(const Eigen::Vector2d& v, double psi);
  bool SequenceStep(const MotionCommand& c);  // true when the sequence finished
  void TrackTargets();
  void StartSequence(Mode mode, std::vector<Action> actions);
  void RefreshTargets();
  bool AwaitTouchdown();  // at the end of a swing: wait one more tick for its feet?

  RobotKinematics kin_;
  GaitCoreConfig config_;
  double dt_;
  FootArray home_feet_{}, rest_feet_{};
  JointArray rest_q_{};

  Mode mode_ = Mode::kResting;
  JointArray q_{};
  FootArray anchor_{}, target_{}, increment_{};
  std::array<double, kNumLegs> height_{};
  std::array<bool, kNumLegs> lifted_{};
  BodyOffset offset_ = BodyOffset::Zero();
  Swing swing_;
  int phase_ = 0;
  const GaitTable* table_;
  GaitParams gait_, pending_gait_;
  bool gait_pending_ = false;
  double lift_mag_ = 0;
  bool joint_ramp_ = false;  // this tick the joints were set directly (no IK)

  bool have_measured_ = false;
  JointArray measured_{};
  bool awaiting_touchdown_ = false;
  int touchdown_waited_ = 0;  // ticks waited at the end of the current swing
  int64_t touchdown_wait_count_ = 0, touchdown_timeout_count_ = 0;

  std::vector<Action> sequence_;
  size_t action_ = 0;
  int action_tick_ = 0;
  FootArray action_start_{};  // kBodyHeight: anchors when the move began
  std::string activity_;

  std::array<int, kNumLegs> saturated_{};
  int64_t saturation_count_ = 0, damped_count_ = 0;
};

}  // namespace hexapod::gait
