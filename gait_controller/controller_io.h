#pragma once

// The controller core's inputs and outputs as its own plain structs: what a teleop sender
// asks, what the joints measured, what the IMU read; the joint targets of a tick and the
// controller's status. The core (controller.h) knows nothing of LCM; controller_lcm.h
// translates these to and from the bus messages field by field, so that replaying a log
// through both reproduces every message byte for byte.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "robot_model/description.h"

namespace hexapod::gait {

/// The mode a teleop sender asks for (values as on the bus; others are rejected).
enum class ModeRequest : int8_t {
  kNone = 0,
  kStand = 1,
  kSit = 2,
  kEstop = 3,
  kRelease = 4,
  kReset = 5
};

/// A driving command from a teleop sender. Axes: the robot's centre frame.
struct TeleopInput {
  int64_t utime = 0;  // the sender's time, microseconds
  int64_t seq = 0;    // grows by one per message of this sender
  std::string sender;
  std::array<double, 2> walk_m{};             // lifted-foot travel per swing [V_x, V_y], m
  double yaw_rate_rad_s = 0;                  // + counter-clockwise from above
  std::array<double, 3> body_velocity_m_s{};  // body manipulation, centre frame
  std::array<double, 3> body_rate_rad_s{};    // [roll, pitch, yaw] rates
  std::string gait_name;                      // "" = keep
  double stride_m = 0;                        // <= 0 = keep
  double foot_height_m = 0;                   // <= 0 = keep
  int32_t k_max = 0;                          // <= 0 = keep
  int8_t mode_request = 0;                    // a ModeRequest, unchecked (the guard checks)
};

/// Where a joint measurement comes from (values as on the bus).
enum class JointSource : int8_t { kSim = 1, kHardware = 2 };

/// Measured joints, leg 1..6, each hip, knee, ankle.
struct JointMeasurement {
  int64_t utime = 0;
  int64_t seq = 0;                            // grows by one per message of this source
  int8_t source = 0;                          // a JointSource, unchecked (the guard checks)
  int64_t tick = -1;                          // simulator: the control period this state ends
  std::array<double, kNumJoints> position{};  // rad
  std::array<double, kNumJoints> velocity{};  // rad/s
  std::array<double, kNumJoints> effort{};    // N*m
  std::array<bool, kNumJoints> valid{};       // false: not read this cycle
};

/// An IMU sample at the body centre (body frame: +x forward, +y left, +z up).
struct ImuMeasurement {
  int64_t seq = 0;
  std::array<double, 3> accel_m_s2{};
  std::array<double, 3> gyro_rad_s{};
  std::array<double, 4> orientation{};  // unit quaternion [w, x, y, z], body to world
  std::array<double, 3> magnetic{};     // unit vector of the local field, body frame
  double compass_heading_rad = 0;
};

/// The joint targets of one tick, with the inputs that produced them (for replay).
struct JointTargets {
  int64_t utime = 0;
  int64_t controller_id = 0;  // ControllerConfig::controller_id
  int64_t tick = 0;
  double period_s = 0;
  int64_t teleop_seq = -1;  // the teleop message in force, -1 when none
  int64_t teleop_utime = 0;
  std::string teleop_sender;
  int64_t state_tick = -1;     // lockstep: the simulator state that triggered this tick
  int64_t sim_state_seq = -1;  // the last joint state received per source before the tick
  int64_t hw_state_seq = -1;
  int64_t imu_seq = -1;  // levelling on: the last IMU sample received before the tick, else -1
  std::array<double, kNumJoints> position{};  // rad, within the joint limits
  bool torque_enable = true;                  // false: e-stop
};

/// The controller's mode as reported (values as on the bus).
enum class ReportedMode : int8_t {
  kResting = 0,
  kStandingUp = 1,
  kStanding = 2,
  kSittingDown = 3,
  kEstop = 4
};

/// The controller's state after a tick.
struct ControllerStatus {
  int64_t utime = 0;
  int64_t tick = 0;
  int64_t controller_id = 0;
  int64_t other_controller_id = 0;        // another controller heard on the bus, 0 none
  int64_t other_controller_commands = 0;  // its commands heard since start
  ReportedMode mode = ReportedMode::kResting;
  std::string gait_name;
  int32_t phase = 0, num_phases = 0, k = 0, k_max = 0;
  bool walking = false;
  std::array<bool, kNumLegs> lifted{};
  bool awaiting_touchdown = false;
  std::array<double, 3 * kNumLegs> foot_position{};  // m, per leg [x, y, z], centre frame
  std::array<double, kNumLegs> foot_error_m{};
  std::array<double, 6> body_offset{};        // [x, y, z] m, [roll, pitch, yaw] rad
  std::array<double, 2> body_level{};         // rad, roll and pitch levelling adds to it
  int64_t level_held_ticks = 0;               // ticks levelling held for want of a fresh IMU sample
  std::array<bool, kNumLegs> foot_contact{};  // estimated from the joint loads
  std::array<double, kNumLegs> foot_load_share{};  // upward foot force / (weight / 6)
  double stride_m = 0, foot_height_m = 0;
  std::array<bool, kNumJoints> saturated{};
  int64_t saturation_count = 0;
  int64_t touchdown_wait_count = 0;
  int64_t touchdown_timeout_count = 0;
  int64_t early_touchdown_count = 0, blocked_touchdown_count = 0;  // adaptive footing
  int64_t search_limit_count = 0;
  double ground_height_m = 0;
  double stability_margin_m = 0;  // of the commanded stance (static_stability.h)
  std::array<bool, kNumLegs> leg_failed{};
  std::array<std::string, kNumLegs> leg_failure{};  // why, "" when not failed
  bool deadman = false;
  bool estop = false;
  std::string active_sender;
  std::string reason;
  std::vector<std::pair<std::string, int64_t>> rejects;  // per reason, sorted by name
};

}  // namespace hexapod::gait
