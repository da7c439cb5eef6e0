#pragma once

// The robot description: one TOML file (config/tigerbug.toml) read by every process.

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hexapod {

inline constexpr int kNumLegs = 6;
inline constexpr int kJointsPerLeg = 3;
inline constexpr int kNumJoints = kNumLegs * kJointsPerLeg;

/// Joint index of leg `leg` (0-based, leg 1 is 0) and joint `joint` (0 hip, 1 knee, 2 ankle).
constexpr int JointIndex(int leg, int joint) { return leg * kJointsPerLeg + joint; }

/// A bad robot description: the message names the file, the key and the value.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LinkDescription {
  double mass_kg = 0;
  double radius_m = 0;  // capsule radius
};

struct ServoDescription {
  std::string model;
  double stall_torque_nm = 0;
  double no_load_speed_rad_s = 0;
  int ticks_per_revolution = 0;
  double mass_kg = 0;
  // The position loop (servo_model/servo_model.h): control table units, as on the servo.
  int position_p_gain = 0, position_i_gain = 0, position_d_gain = 0;
  int feedforward_1st_gain = 0, feedforward_2nd_gain = 0;
  int pwm_limit = 0;
  double control_rate_hz = 0;  // the servo's own controller samples
  double backlash_rad = 0;

  /// Smallest angle step the servo resolves, radians.
  double ResolutionRad() const;
};

struct GaitDefaults {
  std::string name;  // "pair", "tripod" or "wave"
  double stride_m = 0;
  double foot_height_m = 0;
  int k_max = 0;
  double control_rate_hz = 0;
  double stand_duration_s = 0;
};

struct RobotDescription {
  std::string name;
  std::string source;  // the file it was read from (for messages)

  /// Table I link lengths L1..L6 in metres: index 0 is L1.
  std::array<double, 6> link_m{};
  double foot_radius_m = 0;

  double body_radius_m = 0;
  double body_thickness_m = 0;
  double body_mass_kg = 0;
  std::array<double, 3> body_inertia_kg_m2{};  // principal moments about x, y, z

  LinkDescription coxa, femur, tibia;

  /// Per joint of a leg [hip, knee, ankle], radians.
  std::array<double, 3> joint_min_rad{};
  std::array<double, 3> joint_max_rad{};
  std::array<double, 3> home_rad{};  // standing pose
  std::array<double, 3> rest_rad{};  // sitting pose (body on the ground)

  ServoDescription servo;
  double ground_friction = 0;
  double ground_restitution = 0;
  GaitDefaults gait;

  std::array<double, 3> body_limit_translation_m{};  // |x|, |y|, |z| from neutral
  std::array<double, 3> body_limit_rotation_rad{};   // |roll|, |pitch|, |yaw| from neutral

  double L(int i) const { return link_m.at(i - 1); }  // L(1) .. L(6), as in the paper
  double TotalMassKg() const;
  /// Largest angle a servo can travel in one control tick at no load, radians.
  double MaxJointStepRad() const;

  /// Whether a commanded angle of joint `joint` (0..17, leg-major) is one the controller can
  /// send: finite and within the joint's limits, 1e-9 rad of rounding allowed. The servo
  /// driver and the simulator refuse a command with any joint that is not.
  enum class CommandedJoint { kOk, kNonFinite, kBelowLimit, kAboveLimit };
  CommandedJoint CheckCommandedJoint(int joint, double rad) const;
};

/// "is not finite", "is below its limit", "is above its limit" ("" for kOk).
const char* CommandedJointProblem(RobotDescription::CommandedJoint check);

/// Parses a description from TOML text. `source` names the text in error messages.
/// Throws ConfigError naming the key and the value on a missing key, a wrong type, a
/// non-finite or out-of-range number, or an inconsistent pose (home/rest outside the limits).
RobotDescription ParseRobotDescription(std::string_view toml_text, std::string_view source);

/// Reads and parses a description file. Throws ConfigError (also when it cannot be read).
RobotDescription LoadRobotDescription(const std::string& path);

/// The file a process reads when given no --config: $HEXAPOD_CONFIG if set, else the shipped
/// share/hexapod/config/tigerbug.toml next to the program (robot_model/data_files.h).
std::string DefaultConfigPath();

/// FNV-1a (64 bit) of a file's bytes, 0 when it cannot be read: names the description a run
/// used (HEXAPOD_GAIT_CONFIG), stable across builds and machines.
int64_t FileHash(const std::string& path);

}  // namespace hexapod
