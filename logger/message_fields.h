#pragma once

// The one place that lists the fields of every message type, for the log tools (export,
// summary, plots). LCM's C++ types have no reflection, so each type gets a visitor here
// that names every field in .lcm order. logger/test/message_fields_test.cpp parses
// lcmtypes/*.lcm and fails when a field is missing here, misnamed, or of the wrong shape:
// adding a field to a message without listing it below breaks the build's tests.
//
// A visitor is any object with two member templates:
//   template <class T> void Field(const char* name, const T& value, Labels labels = {});
//   template <class T> void Bool(const char* name, const T& value, Labels labels = {});
// Field for a number or a string, Bool for an LCM boolean (int8_t), where T is a scalar,
// std::string, a fixed array U[N] or a std::vector<U>; `labels` names an array's elements
// and an enumerated value (for export's columns).

#include <cstdint>
#include <string>
#include <type_traits>

#include "bus/channels.h"
#include "bus/decode.h"
#include "bus/enum_names.h"
#include "bus/message_types.h"
#include "robot_model/joint_names.h"

namespace hexapod::logger {

/// What an array's elements are, for their names: kIndex "0", "1", ..; kJoints "leg1_hip" ..
/// "leg6_ankle"; kLegs "leg1" .. "leg6"; kLegXyz "leg1_x" .. "leg6_z"; kXyz, kXy, kWxyz
/// (quaternion), kRollPitchYaw, kRollPitch, kPose (x, y, z, roll, pitch, yaw).
enum class Elements {
  kIndex,
  kJoints,
  kLegs,
  kLegXyz,
  kXyz,
  kXy,
  kWxyz,
  kRollPitchYaw,
  kRollPitch,
  kPose
};

/// How the log tools label a field beyond its name.
struct Labels {
  Elements elements = Elements::kIndex;
  std::string (*value_name)(int) = nullptr;  // an enumeration: the name of a value
};

/// The name of element `i` of an array labelled `elements` (its index when it has none).
std::string ElementName(Elements elements, size_t i);

template <class V>
void VisitFields(const gait_status_t& m, V& v) {
  v.Field("utime", m.utime);
  v.Field("tick", m.tick);
  v.Field("controller_id", m.controller_id);
  v.Field("other_controller_id", m.other_controller_id);
  v.Field("other_controller_commands", m.other_controller_commands);
  v.Field("mode", m.mode, Labels{.value_name = bus::GaitModeName});
  v.Field("gait_name", m.gait_name);
  v.Field("phase", m.phase);
  v.Field("num_phases", m.num_phases);
  v.Field("k", m.k);
  v.Field("k_max", m.k_max);
  v.Bool("walking", m.walking);
  v.Bool("lifted", m.lifted, Labels{Elements::kLegs});
  v.Bool("awaiting_touchdown", m.awaiting_touchdown);
  v.Field("foot_position", m.foot_position, Labels{Elements::kLegXyz});
  v.Field("foot_error_m", m.foot_error_m, Labels{Elements::kLegs});
  v.Field("body_offset", m.body_offset, Labels{Elements::kPose});
  v.Field("body_level", m.body_level, Labels{Elements::kRollPitch});
  v.Field("level_held_ticks", m.level_held_ticks);
  v.Bool("foot_contact", m.foot_contact, Labels{Elements::kLegs});
  v.Field("foot_load_share", m.foot_load_share, Labels{Elements::kLegs});
  v.Field("stride_m", m.stride_m);
  v.Field("foot_height_m", m.foot_height_m);
  v.Bool("saturated", m.saturated, Labels{Elements::kJoints});
  v.Field("saturation_count", m.saturation_count);
  v.Field("touchdown_wait_count", m.touchdown_wait_count);
  v.Field("touchdown_timeout_count", m.touchdown_timeout_count);
  v.Field("early_touchdown_count", m.early_touchdown_count);
  v.Field("blocked_touchdown_count", m.blocked_touchdown_count);
  v.Field("search_limit_count", m.search_limit_count);
  v.Field("ground_height_m", m.ground_height_m);
  v.Field("stability_margin_m", m.stability_margin_m);
  v.Bool("leg_failed", m.leg_failed, Labels{Elements::kLegs});
  v.Field("leg_failure", m.leg_failure, Labels{Elements::kLegs});
  v.Bool("deadman", m.deadman);
  v.Bool("estop", m.estop);
  v.Field("active_sender", m.active_sender);
  v.Field("reason", m.reason);
  v.Field("num_rejects", m.num_rejects);
  v.Field("reject_reason", m.reject_reason);
  v.Field("reject_count", m.reject_count);
}

template <class V>
void VisitFields(const gait_config_t& m, V& v) {
  v.Field("utime", m.utime);
  v.Field("tick", m.tick);
  v.Field("description_path", m.description_path);
  v.Field("description_hash", m.description_hash);
  v.Field("control_rate_hz", m.control_rate_hz);
  v.Bool("lockstep", m.lockstep);
  v.Field("ik_mode", m.ik_mode, Labels{.value_name = bus::IkModeName});
  v.Field("deadman_ticks", m.deadman_ticks);
  v.Field("startup_window_ticks", m.startup_window_ticks);
  v.Bool("auto_stand", m.auto_stand);
  v.Field("touchdown_timeout_ticks", m.touchdown_timeout_ticks);
  v.Field("touchdown_tolerance_m", m.touchdown_tolerance_m);
  v.Bool("recentre", m.recentre);
  v.Field("recentre_step_fraction", m.recentre_step_fraction);
  v.Field("level_mode", m.level_mode, Labels{.value_name = bus::LevelModeName});
  v.Field("level_kp", m.level_kp);
  v.Field("level_ki", m.level_ki);
  v.Field("level_imu_timeout_ticks", m.level_imu_timeout_ticks);
  v.Field("footing", m.footing, Labels{.value_name = bus::FootingName});
  v.Field("search_depth_m", m.search_depth_m);
  v.Field("search_speed_m_s", m.search_speed_m_s);
  v.Bool("auth_required", m.auth_required);
  v.Field("auth_key_id", m.auth_key_id);
}

template <class V>
void VisitFields(const gamepad_t& m, V& v) {
  v.Field("utime", m.utime);
  v.Field("seq", m.seq);
  v.Field("sender", m.sender);
  v.Field("device_name", m.device_name);
  v.Bool("connected", m.connected);
  v.Field("num_axes", m.num_axes);
  v.Field("axes", m.axes);
  v.Field("num_buttons", m.num_buttons);
  v.Bool("buttons", m.buttons);
}

template <class V>
void VisitFields(const gps_t& m, V& v) {
  v.Field("utime", m.utime);
  v.Field("seq", m.seq);
  v.Bool("fix", m.fix);
  v.Field("latitude", m.latitude);
  v.Field("longitude", m.longitude);
  v.Field("altitude", m.altitude);
  v.Field("horizontal_accuracy", m.horizontal_accuracy);
  v.Field("speed", m.speed);
}

template <class V>
void VisitFields(const imu_t& m, V& v) {
  v.Field("utime", m.utime);
  v.Field("seq", m.seq);
  v.Field("accel", m.accel, Labels{Elements::kXyz});
  v.Field("gyro", m.gyro, Labels{Elements::kXyz});
  v.Field("orientation", m.orientation, Labels{Elements::kWxyz});
  v.Field("magnetic", m.magnetic, Labels{Elements::kXyz});
  v.Field("compass_heading", m.compass_heading);
}

template <class V>
void VisitFields(const joint_cmd_t& m, V& v) {
  v.Field("utime", m.utime);
  v.Field("controller_id", m.controller_id);
  v.Field("tick", m.tick);
  v.Field("period_s", m.period_s);
  v.Field("teleop_seq", m.teleop_seq);
  v.Field("teleop_utime", m.teleop_utime);
  v.Field("teleop_sender", m.teleop_sender);
  v.Field("state_tick", m.state_tick);
  v.Field("sim_state_seq", m.sim_state_seq);
  v.Field("hw_state_seq", m.hw_state_seq);
  v.Field("imu_seq", m.imu_seq);
  v.Field("position", m.position, Labels{Elements::kJoints});
  v.Bool("torque_enable", m.torque_enable);
  v.Field("auth_key_id", m.auth_key_id);
  v.Field("auth_epoch", m.auth_epoch);
  v.Field("auth_counter", m.auth_counter);
  v.Field("auth_tag", m.auth_tag);
}

template <class V>
void VisitFields(const joint_state_t& m, V& v) {
  v.Field("utime", m.utime);
  v.Field("seq", m.seq);
  v.Field("source", m.source, Labels{.value_name = bus::JointSourceName});
  v.Field("tick", m.tick);
  v.Field("cmd_tick", m.cmd_tick);
  v.Field("sample_offset_us", m.sample_offset_us);
  v.Field("position", m.position, Labels{Elements::kJoints});
  v.Field("velocity", m.velocity, Labels{Elements::kJoints});
  v.Field("effort", m.effort, Labels{Elements::kJoints});
  v.Bool("valid", m.valid, Labels{Elements::kJoints});
}

template <class V>
void VisitFields(const servo_status_t& m, V& v) {
  v.Field("utime", m.utime);
  v.Field("seq", m.seq);
  v.Field("port", m.port);
  v.Bool("port_open", m.port_open);
  v.Bool("torque_enabled", m.torque_enabled);
  v.Field("state", m.state);
  v.Field("num_servos", m.num_servos);
  v.Field("id", m.id);
  v.Bool("responding", m.responding);
  v.Field("temperature", m.temperature);
  v.Field("voltage", m.voltage);
  v.Field("load", m.load);
  v.Field("hardware_error", m.hardware_error);
  v.Field("crc_errors", m.crc_errors);
  v.Field("timeouts", m.timeouts);
  v.Field("malformed", m.malformed);
  v.Field("status_errors", m.status_errors);
  v.Field("port_errors", m.port_errors);
  v.Field("cycles", m.cycles);
  v.Field("cycle_rate_hz", m.cycle_rate_hz);
  v.Field("commands_received", m.commands_received);
  v.Field("commands_rejected", m.commands_rejected);
  v.Field("commands_clamped", m.commands_clamped);
  v.Bool("fault_latched", m.fault_latched);
  v.Field("last_event", m.last_event);
  v.Field("controller_id", m.controller_id);
  v.Field("controller_takeovers", m.controller_takeovers);
  v.Field("num_rejects", m.num_rejects);
  v.Field("reject_reason", m.reject_reason);
  v.Field("reject_count", m.reject_count);
}

template <class V>
void VisitFields(const twin_divergence_t& m, V& v) {
  v.Field("utime", m.utime);
  v.Field("seq", m.seq);
  v.Field("window_s", m.window_s);
  v.Field("samples", m.samples);
  v.Field("rms_rad", m.rms_rad);
  v.Field("max_abs_rad", m.max_abs_rad);
  v.Field("worst_joint", m.worst_joint, Labels{.value_name = [](int j) -> std::string {
            return j >= 0 && j < 18 ? JointName(j) : "none";  // 18 joints
          }});
  v.Field("lag_s", m.lag_s);
  v.Field("rms_per_joint_rad", m.rms_per_joint_rad, Labels{Elements::kJoints});
  v.Field("run_rms_rad", m.run_rms_rad);
  v.Field("run_max_abs_rad", m.run_max_abs_rad);
  v.Field("rejected", m.rejected);
}

template <class V>
void VisitFields(const sim_status_t& m, V& v) {
  v.Field("utime", m.utime);
  v.Field("seq", m.seq);
  v.Field("tick", m.tick);
  v.Field("controller_id", m.controller_id);
  v.Field("controller_takeovers", m.controller_takeovers);
  v.Field("commands_received", m.commands_received);
  v.Field("commands_applied", m.commands_applied);
  v.Field("lockstep_timeouts", m.lockstep_timeouts);
  v.Field("num_rejects", m.num_rejects);
  v.Field("reject_reason", m.reject_reason);
  v.Field("reject_count", m.reject_count);
}

template <class V>
void VisitFields(const sim_settings_t& m, V& v) {
  v.Field("utime", m.utime);
  v.Field("seq", m.seq);
  v.Field("tick", m.tick);
  v.Field("terrain_path", m.terrain_path);
  v.Field("terrain_hash", m.terrain_hash);
  v.Field("sim_config_path", m.sim_config_path);
  v.Field("sim_config_hash", m.sim_config_hash);
  v.Field("seed", m.seed);
  v.Field("physics_rate_hz", m.physics_rate_hz);
}

template <class V>
void VisitFields(const sim_truth_t& m, V& v) {
  v.Field("utime", m.utime);
  v.Field("seq", m.seq);
  v.Field("tick", m.tick);
  v.Field("position", m.position, Labels{Elements::kXyz});
  v.Field("orientation", m.orientation, Labels{Elements::kWxyz});
  v.Field("linear_velocity", m.linear_velocity, Labels{Elements::kXyz});
  v.Field("angular_velocity", m.angular_velocity, Labels{Elements::kXyz});
  v.Bool("foot_contact", m.foot_contact, Labels{Elements::kLegs});
  v.Field("foot_force", m.foot_force, Labels{Elements::kLegXyz});
  v.Field("foot_position", m.foot_position, Labels{Elements::kLegXyz});
}

template <class V>
void VisitFields(const teleop_cmd_t& m, V& v) {
  v.Field("utime", m.utime);
  v.Field("seq", m.seq);
  v.Field("sender", m.sender);
  v.Field("walk_m", m.walk_m, Labels{Elements::kXy});
  v.Field("yaw_rate", m.yaw_rate);
  v.Field("body_velocity", m.body_velocity, Labels{Elements::kXyz});
  v.Field("body_angular_rate", m.body_angular_rate, Labels{Elements::kRollPitchYaw});
  v.Field("gait_name", m.gait_name);
  v.Field("stride_m", m.stride_m);
  v.Field("foot_height_m", m.foot_height_m);
  v.Field("k_max", m.k_max);
  v.Field("mode_request", m.mode_request, Labels{.value_name = bus::ModeRequestName});
  v.Field("auth_key_id", m.auth_key_id);
  v.Field("auth_epoch", m.auth_epoch);
  v.Field("auth_counter", m.auth_counter);
  v.Field("auth_tag", m.auth_tag);
}

using bus::ForEachMessageType;  // bus/message_types.h

/// The type's fingerprint as it appears in the first 8 bytes of an encoded message.
int64_t FingerprintOf(const void* data, int size);

/// Type name ("joint_cmd_t") of the message in `data` on `channel`, found by channel name
/// first (when the fingerprint agrees) and else by fingerprint alone; "" when unknown.
/// `data` may be anything (garbage included); it is only read, never trusted.
std::string DetectType(const std::string& channel, const void* data, int size);

/// Type name of the type normally published on `channel`, "" when none.
std::string TypeForChannel(const std::string& channel);

enum class DecodeResult { kOk, kUnknownType, kMalformed };

/// Decodes `data` as the type named `type_name` and calls f(msg) with the decoded message
/// (f is a generic lambda). A buffer that does not decode exactly (wrong fingerprint,
/// truncated, bytes left over) gives kMalformed and f is not called.
template <class F>
DecodeResult DecodeAs(const std::string& type_name, const void* data, int size, F&& f) {
  DecodeResult result = DecodeResult::kUnknownType;
  ForEachMessageType([&]<class T>(const char*) {
    if (type_name != T::getTypeName()) return false;
    T msg{};  // value-initialised: decode fills it, the compiler cannot tell
    if (bus::DecodeMessage(data, size, &msg) != bus::DecodeStatus::kOk) {
      result = DecodeResult::kMalformed;
    } else {
      result = DecodeResult::kOk;
      f(msg);
    }
    return true;
  });
  return result;
}

}  // namespace hexapod::logger
