#pragma once

// Servo calibration: which servo drives which joint and how its ticks map to joint radians.
// One TOML file (servo_driver/config/calibration.toml), one table per joint:
//
//   [defaults]                      # optional; any per-joint key except id, min, max
//   ticks_per_radian = 651.8986469044033
//   [leg1.hip]
//   id = 1            # DYNAMIXEL id, 1..252, unique
//   direction = 1     # +1: ticks grow with the joint angle, -1: they shrink
//   zero_offset = 2048  # ticks at joint angle 0, 0..4095
//   min = -0.70       # joint radians; default and bound: the robot description's limit
//   max = 0.70
//
// This file is the ONE place where joint radians and servo ticks are converted.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "robot_model/description.h"

namespace hexapod::servo {

struct JointCalibration {
  std::string name;   // "leg3.knee": the file's table name
  uint8_t id = 0;     // DYNAMIXEL id
  int direction = 1;  // +1 or -1
  int zero_offset_ticks = 2048;
  double min_rad = 0;  // joint radians, within the robot description's limits
  double max_rad = 0;
  double ticks_per_rad = 0;  // servo ticks per joint radian (> 0)

  /// `rad` clamped to [min_rad, max_rad]. Precondition: `rad` is finite (checked: aborts).
  double Clamp(double rad) const;
  /// The goal ticks for joint angle `rad`, clamped to the limits first and rounded to the
  /// nearest tick; always within 0..4095. Precondition: `rad` is finite (checked: aborts).
  int32_t RadToTicks(double rad) const;
  /// Joint radians of a present position in ticks (no clamping: a reading is a reading).
  double TicksToRad(int64_t ticks) const;
  /// Joint rad/s of a Present Velocity value (0.229 rev/min per unit, servo shaft).
  double VelocityToRadPerS(int64_t units) const;
  /// Joint N*m of a Present Load value (0.1 % of `stall_torque_nm` per unit, servo shaft).
  double LoadToNm(int64_t units, double stall_torque_nm) const;
};

struct Calibration {
  std::string source;                               // the file it was read from
  std::array<JointCalibration, kNumJoints> joints;  // leg 1..6, each hip, knee, ankle

  /// Servo ids in joint order.
  std::vector<uint8_t> Ids() const;
  /// The joint index driven by servo `id`, or -1.
  int JointOfId(uint8_t id) const;
};

/// Parses calibration TOML. `source` names the text in errors. Throws ConfigError naming
/// the key and the value for a missing joint, an unknown key, a wrong type, a duplicate id,
/// a direction other than +-1, a zero offset outside 0..4095, a limit outside the robot
/// description's limit for that joint, or limits whose ticks fall outside 0..4095.
Calibration ParseCalibration(std::string_view toml_text, std::string_view source,
                             const RobotDescription& robot);

/// Reads and parses a calibration file. Throws ConfigError (also when it cannot be read).
Calibration LoadCalibration(const std::string& path, const RobotDescription& robot);

/// $HEXAPOD_SERVO_CALIBRATION if set, else the shipped share/hexapod/servo/calibration.toml
/// (servo_driver/config/calibration.toml; robot_model/data_files.h).
std::string DefaultCalibrationPath();

/// "leg<n>.<hip|knee|ankle>" of joint index `joint` (0..17).
std::string JointName(int joint);

}  // namespace hexapod::servo
