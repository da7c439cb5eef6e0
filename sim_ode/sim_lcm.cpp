#include "sim_ode/sim_lcm.h"

#include <cmath>

namespace hexapod::sim {
namespace {

void Copy3(const Eigen::Vector3d& v, double* out) {
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}

void CopyQuat(const Eigen::Quaterniond& q, double* out) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}

}  // namespace

int64_t SimMicros(double time_s) { return std::llround(time_s * 1e6); }

JointCommand FromLcm(const hexapod::joint_cmd_t& msg) {
  JointCommand c;
  c.tick = msg.tick;
  for (int i = 0; i < kNumJoints; ++i) c.position[i] = msg.position[i];
  c.torque_enable = msg.torque_enable;
  return c;
}

hexapod::joint_state_t ToJointState(const Observation& o) {
  hexapod::joint_state_t m{};
  m.utime = SimMicros(o.time_s);
  m.source = hexapod::joint_state_t::SOURCE_SIM;
  m.tick = o.tick;
  m.cmd_tick = o.cmd_tick;
  m.sample_offset_us = o.sample_offset_us;
  for (int i = 0; i < kNumJoints; ++i) {
    m.position[i] = o.joints.position[i];
    m.velocity[i] = o.joints.velocity[i];
    m.effort[i] = o.joints.effort[i];
    m.valid[i] = true;
  }
  return m;
}

hexapod::imu_t ToImu(const Observation& o) {
  hexapod::imu_t m{};
  m.utime = SimMicros(o.time_s);
  Copy3(o.imu.accel, m.accel);
  Copy3(o.imu.gyro, m.gyro);
  CopyQuat(o.imu.orientation, m.orientation);
  Copy3(o.imu.magnetic, m.magnetic);
  m.compass_heading = o.imu.compass_heading;
  return m;
}

hexapod::gps_t ToGps(const Observation& o) {
  const GpsReading& g = o.gps.value();
  hexapod::gps_t m{};
  m.utime = SimMicros(o.time_s);
  m.fix = g.fix;
  m.latitude = g.latitude_deg;
  m.longitude = g.longitude_deg;
  m.altitude = g.altitude_m;
  m.horizontal_accuracy = g.horizontal_accuracy_m;
  m.speed = g.speed_m_s;
  return m;
}

hexapod::sim_truth_t ToTruth(const Observation& o) {
  const Truth& t = o.truth;
  hexapod::sim_truth_t m{};
  m.utime = SimMicros(o.time_s);
  m.tick = o.tick;
  Copy3(t.body.position, m.position);
  CopyQuat(t.body.orientation, m.orientation);
  Copy3(t.linear_velocity, m.linear_velocity);
  Copy3(t.angular_velocity, m.angular_velocity);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    m.foot_contact[leg] = t.foot_contact[leg];
    Copy3(t.foot_force[leg], &m.foot_force[3 * leg]);
    Copy3(t.foot_position[leg], &m.foot_position[3 * leg]);
  }
  return m;
}

}  // namespace hexapod::sim
