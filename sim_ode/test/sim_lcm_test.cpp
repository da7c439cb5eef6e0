// Tests sim_ode/sim_lcm.cpp: the messages carry the observation, stamped with sim time and
// tick, and survive an LCM encode/decode round trip.

#include "sim_ode/sim_lcm.h"

#include <gtest/gtest.h>

#include <vector>

namespace hexapod::sim {
namespace {

template <typename T>
T RoundTrip(const T& msg) {
  std::vector<uint8_t> buf(msg.getEncodedSize());
  EXPECT_EQ(msg.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  T out;
  EXPECT_EQ(out.decode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return out;
}

TEST(SimLcmTest, MessagesCarryTheObservation) {
  const RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  Simulator sim(robot, LoadSimConfig(DefaultSimConfigPath()));
  JointCommand cmd;
  cmd.tick = 41;
  cmd.position = UniformPose(robot.home_rad);
  sim.ApplyCommand(cmd);
  for (int k = 0; k < 5; ++k) sim.StepPeriod();  // tick 5 = 0.1 s; GPS is due (every 5 ticks)
  const Observation& o = sim.observation();
  ASSERT_TRUE(o.gps.has_value());

  const auto js = RoundTrip(ToJointState(o));
  EXPECT_EQ(js.utime, 100000);
  EXPECT_EQ(js.seq, 0);  // numbered by the publisher
  EXPECT_EQ(js.source, hexapod::joint_state_t::SOURCE_SIM);
  EXPECT_EQ(js.tick, 5);
  EXPECT_EQ(js.cmd_tick, 41);
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_EQ(js.position[i], o.joints.position[i]);
    EXPECT_EQ(js.effort[i], o.joints.effort[i]);
    EXPECT_TRUE(js.valid[i]);
  }
  const auto imu = RoundTrip(ToImu(o));
  EXPECT_EQ(imu.utime, 100000);
  EXPECT_EQ(imu.accel[2], o.imu.accel.z());
  EXPECT_EQ(imu.orientation[0], o.imu.orientation.w());
  EXPECT_EQ(imu.compass_heading, o.imu.compass_heading);
  const auto gps = RoundTrip(ToGps(o));
  EXPECT_TRUE(gps.fix);
  EXPECT_EQ(gps.latitude, o.gps->latitude_deg);
  const auto truth = RoundTrip(ToTruth(o));
  EXPECT_EQ(truth.tick, 5);
  EXPECT_EQ(truth.position[2], o.truth.body.position.z());
  EXPECT_EQ(truth.orientation[3], o.truth.body.orientation.z());
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_TRUE(truth.foot_contact[leg]);
    EXPECT_EQ(truth.foot_force[3 * leg + 2], o.truth.foot_force[leg].z());
    EXPECT_EQ(truth.foot_position[3 * leg], o.truth.foot_position[leg].x());
  }
}

TEST(SimLcmTest, CommandFromLcm) {
  hexapod::joint_cmd_t msg{};
  msg.tick = 12;
  for (int i = 0; i < kNumJoints; ++i) msg.position[i] = 0.01 * i;
  msg.torque_enable = false;
  const JointCommand c = FromLcm(msg);
  EXPECT_EQ(c.tick, 12);
  EXPECT_EQ(c.position[17], 0.17);
  EXPECT_FALSE(c.torque_enable);
}

}  // namespace
}  // namespace hexapod::sim
