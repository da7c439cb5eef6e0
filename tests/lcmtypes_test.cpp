// Tests lcmtypes/*.lcm: every message type encodes and decodes to itself, and a decoder
// rejects a buffer of another type or a truncated one.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "hexapod/gait_status_t.hpp"
#include "hexapod/gamepad_t.hpp"
#include "hexapod/gps_t.hpp"
#include "hexapod/imu_t.hpp"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/servo_status_t.hpp"
#include "hexapod/sim_truth_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"

namespace {

template <typename T>
std::vector<uint8_t> Encode(const T& msg) {
  std::vector<uint8_t> buf(msg.getEncodedSize());
  EXPECT_EQ(msg.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return buf;
}

template <typename T>
T RoundTrip(const T& msg) {
  std::vector<uint8_t> buf = Encode(msg);
  T out;
  EXPECT_EQ(out.decode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  // Re-encoding gives the same bytes: every field survived.
  EXPECT_EQ(Encode(out), buf);
  // A truncated buffer never decodes.
  T partial;
  EXPECT_LT(partial.decode(buf.data(), 0, static_cast<int>(buf.size()) - 1), 0);
  return out;
}

TEST(LcmTypesTest, Gamepad) {
  hexapod::gamepad_t m{};
  m.utime = 123;
  m.seq = 7;
  m.sender = "teleop-1";
  m.device_name = "Xbox 360 Controller";
  m.connected = true;
  m.num_axes = 6;
  m.axes = {0.1f, -0.2f, 0.3f, -1.0f, 0.0f, 1.0f};
  m.num_buttons = 15;
  m.buttons.assign(15, false);
  m.buttons[3] = true;
  auto out = RoundTrip(m);
  EXPECT_EQ(out.axes, m.axes);
  EXPECT_EQ(out.device_name, m.device_name);
  EXPECT_TRUE(out.buttons[3]);
}

TEST(LcmTypesTest, Teleop) {
  hexapod::teleop_cmd_t m{};
  m.utime = 1;
  m.seq = 2;
  m.sender = "script";
  m.walk_m[0] = 0.04;
  m.yaw_rate = -0.2;
  m.body_angular_rate[1] = 0.1;
  m.gait_name = "pair";
  m.k_max = 10;
  m.mode_request = hexapod::teleop_cmd_t::MODE_ESTOP;
  auto out = RoundTrip(m);
  EXPECT_EQ(out.walk_m[0], 0.04);
  EXPECT_EQ(out.mode_request, 3);
}

TEST(LcmTypesTest, JointCmd) {
  hexapod::joint_cmd_t m{};
  m.tick = 99;
  m.teleop_seq = -1;
  for (int i = 0; i < 18; ++i) m.position[i] = 0.01 * i;
  m.torque_enable = true;
  auto out = RoundTrip(m);
  EXPECT_EQ(out.position[17], 0.17);
  EXPECT_EQ(out.tick, 99);
}

TEST(LcmTypesTest, GaitStatus) {
  hexapod::gait_status_t m{};
  m.gait_name = "tripod";
  m.lifted[0] = m.lifted[3] = true;
  m.num_rejects = 2;
  m.reject_reason = {"non_finite", "truncated"};
  m.reject_count = {4, 5};
  auto out = RoundTrip(m);
  EXPECT_EQ(out.reject_reason[1], "truncated");
  EXPECT_EQ(out.reject_count[0], 4);
}

TEST(LcmTypesTest, JointState) {
  hexapod::joint_state_t m{};
  m.source = hexapod::joint_state_t::SOURCE_HARDWARE;
  m.velocity[5] = -1.5;
  m.valid[5] = true;
  auto out = RoundTrip(m);
  EXPECT_EQ(out.source, 2);
  EXPECT_EQ(out.velocity[5], -1.5);
}

TEST(LcmTypesTest, Imu) {
  hexapod::imu_t m{};
  m.orientation[0] = 1;
  m.accel[2] = 9.81;
  EXPECT_EQ(RoundTrip(m).accel[2], 9.81);
}

TEST(LcmTypesTest, Gps) {
  hexapod::gps_t m{};
  m.fix = true;
  m.latitude = 43.0845;
  EXPECT_EQ(RoundTrip(m).latitude, 43.0845);
}

TEST(LcmTypesTest, SimTruth) {
  hexapod::sim_truth_t m{};
  m.foot_contact[4] = true;
  m.foot_force[14] = 3.2;
  auto out = RoundTrip(m);
  EXPECT_TRUE(out.foot_contact[4]);
  EXPECT_EQ(out.foot_force[14], 3.2);
}

TEST(LcmTypesTest, ServoStatus) {
  hexapod::servo_status_t m{};
  m.num_servos = 2;
  m.id = {1, 2};
  m.responding = {true, false};
  m.temperature = {35, 36};
  m.voltage = {11.1, 11.0};
  m.load = {0.1, -0.2};
  m.hardware_error = {0, 4};
  m.crc_errors = 3;
  auto out = RoundTrip(m);
  EXPECT_EQ(out.hardware_error[1], 4);
  EXPECT_FALSE(out.responding[1]);
}

TEST(LcmTypesTest, WrongTypeIsRejectedByFingerprint) {
  hexapod::joint_cmd_t cmd{};
  std::vector<uint8_t> buf = Encode(cmd);
  hexapod::joint_state_t state;
  EXPECT_LT(state.decode(buf.data(), 0, static_cast<int>(buf.size())), 0);
}

}  // namespace
