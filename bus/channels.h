#pragma once

// The channel names: part of the public interface (lcm-spy, logs, other robots' tools).
// This is the only place that spells them.

namespace hexapod::channels {

inline constexpr const char* kGamepad = "HEXAPOD_GAMEPAD";           // gamepad_t, teleop
inline constexpr const char* kTeleop = "HEXAPOD_TELEOP";             // teleop_cmd_t, teleop
inline constexpr const char* kJointCmd = "HEXAPOD_JOINT_CMD";        // joint_cmd_t, controller
inline constexpr const char* kGaitStatus = "HEXAPOD_GAIT_STATUS";    // gait_status_t, controller
inline constexpr const char* kGaitConfig = "HEXAPOD_GAIT_CONFIG";    // gait_config_t, controller
inline constexpr const char* kJointState = "HEXAPOD_JOINT_STATE";    // joint_state_t, sim/servo
inline constexpr const char* kImu = "HEXAPOD_IMU";                   // imu_t, sim
inline constexpr const char* kGps = "HEXAPOD_GPS";                   // gps_t, sim
inline constexpr const char* kSimTruth = "HEXAPOD_SIM_TRUTH";        // sim_truth_t, sim
inline constexpr const char* kServoStatus = "HEXAPOD_SERVO_STATUS";  // servo_status_t, servo
inline constexpr const char* kSimStatus = "HEXAPOD_SIM_STATUS";      // sim_status_t, sim
inline constexpr const char* kTwinDivergence =
    "HEXAPOD_TWIN_DIVERGENCE";                                       // twin_divergence_t, twin
inline constexpr const char* kSimSettings = "HEXAPOD_SIM_SETTINGS";  // sim_settings_t, sim
// Raw ASCII token (not an LCM type) that `hexapod-log record` publishes when asked to stop
// and waits to see in its log: everything published before it is then on disk.
inline constexpr const char* kLoggerMark = "HEXAPOD_LOGGER_MARK";

/// Regular expression matching every channel of the system (for lcm-logger).
inline constexpr const char* kAllPattern = "HEXAPOD_.*";

}  // namespace hexapod::channels
