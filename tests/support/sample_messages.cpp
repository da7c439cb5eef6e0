#include "tests/support/sample_messages.h"

namespace hexapod::test {

template <>
gamepad_t Sample() {
  gamepad_t m{};
  m.utime = 1;
  m.seq = 2;
  m.sender = "teleop-1";
  m.device_name = "pad";
  m.connected = true;
  m.num_axes = 3;
  m.axes = {0.1f, -0.5f, 1.0f};
  m.num_buttons = 2;
  m.buttons = {1, 0};
  return m;
}
template <>
teleop_cmd_t Sample() {
  teleop_cmd_t m{};
  m.seq = 3;
  m.sender = "teleop-gamepad-1234";
  m.walk_m[0] = 0.04;
  m.gait_name = "pair";
  m.stride_m = 0.04;
  m.k_max = 10;
  return m;
}
template <>
joint_cmd_t Sample() {
  joint_cmd_t m{};
  m.tick = 7;
  m.period_s = 0.02;
  m.teleop_sender = "teleop-script";
  for (int i = 0; i < 18; ++i) m.position[i] = 0.01 * i;
  m.torque_enable = true;
  return m;
}
template <>
joint_state_t Sample() {
  joint_state_t m{};
  m.source = joint_state_t::SOURCE_SIM;
  for (int i = 0; i < 18; ++i) m.valid[i] = 1;
  return m;
}
template <>
gait_status_t Sample() {
  gait_status_t m{};
  m.gait_name = "pair";
  m.active_sender = "teleop-1";
  m.reason = "walking";
  m.num_rejects = 2;
  m.reject_reason = {"teleop_malformed", "joint_state_non_finite"};
  m.reject_count = {3, 4};
  return m;
}
template <>
gait_config_t Sample() {
  gait_config_t m{};
  m.description_path = "config/tigerbug.toml";
  m.control_rate_hz = 50;
  return m;
}
template <>
imu_t Sample() {
  imu_t m{};
  m.orientation[0] = 1;
  return m;
}
template <>
gps_t Sample() {
  return gps_t{};
}
template <>
sim_truth_t Sample() {
  sim_truth_t m{};
  m.orientation[0] = 1;
  return m;
}
template <>
servo_status_t Sample() {
  servo_status_t m{};
  m.port = "/dev/ttyUSB0";
  m.state = "tracking";
  m.num_servos = 2;
  m.id = {1, 2};
  m.responding = {1, 1};
  m.temperature = {30, 31};
  m.voltage = {11.1, 11.2};
  m.load = {0.1, -0.1};
  m.hardware_error = {0, 0};
  m.last_event = "started";
  m.num_rejects = 1;
  m.reject_reason = {"outside_limits"};
  m.reject_count = {3};
  return m;
}
template <>
sim_status_t Sample() {
  sim_status_t m{};
  m.controller_id = 42;
  m.num_rejects = 2;
  m.reject_reason = {"other_controller", "auth_unsigned"};
  m.reject_count = {1, 2};
  return m;
}
template <>
twin_divergence_t Sample() {
  twin_divergence_t m{};
  m.utime = 2'000'000;
  m.window_s = 5;
  m.samples = 250;
  m.rms_rad = 0.004;
  m.worst_joint = 4;
  return m;
}
template <>
sim_settings_t Sample() {
  sim_settings_t m{};
  m.tick = 100;
  m.terrain_path = "missions/terrain/step.toml";
  m.terrain_hash = 0x1234567890abcdefll;
  m.sim_config_path = "sim.toml";
  m.sim_config_hash = -5;
  m.seed = 1;
  m.physics_rate_hz = 1000;
  return m;
}
}  // namespace hexapod::test
