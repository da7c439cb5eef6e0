#pragma once

// The gait core's vocabulary: joint and foot arrays, modes, what the driver asks for per
// tick, the gait parameters and the core's settings.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>

#include "gait_controller/diff_ik.h"
#include "robot_model/description.h"
#include "robot_model/kinematics.h"

namespace hexapod::gait {

using LegJointArray = std::array<JointVector, kNumLegs>;  // radians, per leg [hip, knee, ankle]
using FootArray = std::array<Eigen::Vector3d, kNumLegs>;  // metres, centre frame
inline FootArray ZeroFeet() {
  FootArray f;
  f.fill(Eigen::Vector3d::Zero());
  return f;
}

enum class Mode { kResting, kStandingUp, kStanding, kSittingDown };

/// Where a walking swing puts its feet down (footing.cpp).
enum class Footing {
  kBlind,     // the paper's: at the height it lifted from, after Eq. 4's k_max sub-steps
  kAdaptive,  // where the feet's loads say the ground is; the body follows the ground's height
};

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
  /// waiting (0: never wait, the paper's fixed timing). Until then the swing's feet count as lifted
  /// and the next swing does not start; body manipulation goes on. Without a fresh measurement it
  /// does not wait.
  int touchdown_timeout_ticks = 10;  // FromDescription: kDefaultTouchdownTimeoutS at the rate
  double touchdown_tolerance_m = kDefaultTouchdownToleranceM;
  /// Stance re-centring. Table II moves every foot relative to where it is, so a changing walk
  /// vector or yaw rate leaves the stance wherever the changes put it: it random-walks away
  /// from home until the joints saturate (measured: 0.2 m in 40 s of a stick moved every
  /// 0.14 s). With `recentre`, a lifted foot also steers towards its landing point of the
  /// centred gait for the current command (its home position moved by half this swing's
  /// planar step), by at most `recentre_step_fraction` * stride / k_max per sub-step on top
  /// of Table II's move (2: a swing may correct by up to two strides, so that even a stick
  /// reversed every swing cannot outrun it). For a steady command the centred gait *is* Table II's
  /// (the correction is zero once the stance is centred); a zero command finishes a swing
  /// vertically as before.
  bool recentre = true;
  double recentre_step_fraction = 2.0;
  /// A failed leg (GaitCore::SetFailedLegs) is lifted this far above its home foot position
  /// and held there, moving at most `failed_leg_speed_m_s`; the body shifts towards the
  /// remaining feet at most `support_shift_speed_m_s` (failed_legs.cpp).
  double failed_leg_lift_m = 0.05;
  double failed_leg_speed_m_s = 0.15;
  double support_shift_speed_m_s = 0.1;
  /// The shift goes this far times the way to the centroid of the remaining feet: beyond it,
  /// the phases that lift a leg beside the failed one gain margin faster than the others
  /// lose it (five_legs_test: 0.9 cm at 1, 1.6 cm at 1.25, 2.3 cm at 1.5 with the joints
  /// at their limits five times as often).
  double support_shift_factor = 1.25;
  /// With a leg failed the body also rises, with the shift, to this far above its home height
  /// (less what the body offset already raises it): a dead leg hangs from its joint stops and,
  /// with the body at home height, a dead front leg's femur and tibia drag on the ground in
  /// front of the other feet (failed_legs.cpp, gait_controller/README.md).
  double failed_body_raise_m = 0.05;
  /// Adaptive footing (footing.cpp), with a fresh measurement; blind without one. A walking
  /// swing's foot that the contact estimate puts on the ground in Eq. 4's descending half
  /// stops there. One still in the air at its nominal landing height goes on down at
  /// `search_speed_m_s` for at most `search_depth_m`; the swing ends when all its feet are
  /// down or at that depth. The body rises and lowers, at max_body_speed_m_s, with the mean
  /// height of the feet on the ground.
  Footing footing = Footing::kBlind;
  double search_depth_m = 0.04;    // below the nominal landing height (>= 0)
  double search_speed_m_s = 0.15;  // (> 0)

  /// Defaults from the description: rate, gait, stand duration, servo step.
  static GaitCoreConfig FromDescription(const RobotDescription& robot);
  /// Throws std::invalid_argument naming the field when a value is out of range.
  void Validate() const;
};

}  // namespace hexapod::gait
