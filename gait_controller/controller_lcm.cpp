#include "gait_controller/controller_lcm.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "robot_model/number_text.h"

namespace hexapod::gait {
namespace {

template <class T, size_t N>
void CopyTo(const T (&from)[N], std::array<T, N>* to) {
  std::copy(from, from + N, to->begin());
}

}  // namespace

TeleopInput FromLcm(const teleop_cmd_t& m) {
  TeleopInput t;
  t.utime = m.utime;
  t.seq = m.seq;
  t.sender = m.sender;
  CopyTo(m.walk_m, &t.walk_m);
  t.yaw_rate_rad_s = m.yaw_rate;
  CopyTo(m.body_velocity, &t.body_velocity_m_s);
  CopyTo(m.body_angular_rate, &t.body_rate_rad_s);
  t.gait_name = m.gait_name;
  t.stride_m = m.stride_m;
  t.foot_height_m = m.foot_height_m;
  t.k_max = m.k_max;
  t.mode_request = m.mode_request;
  return t;
}

JointMeasurement FromLcm(const joint_state_t& m) {
  JointMeasurement j;
  j.utime = m.utime;
  j.seq = m.seq;
  j.source = m.source;
  j.tick = m.tick;
  CopyTo(m.position, &j.position);
  CopyTo(m.velocity, &j.velocity);
  CopyTo(m.effort, &j.effort);
  for (int i = 0; i < kNumJoints; ++i) j.valid[i] = m.valid[i] != 0;
  return j;
}

ImuMeasurement FromLcm(const imu_t& m) {
  ImuMeasurement i;
  i.seq = m.seq;
  CopyTo(m.accel, &i.accel_m_s2);
  CopyTo(m.gyro, &i.gyro_rad_s);
  CopyTo(m.orientation, &i.orientation);
  CopyTo(m.magnetic, &i.magnetic);
  i.compass_heading_rad = m.compass_heading;
  return i;
}

joint_cmd_t ToLcm(const JointTargets& t) {
  joint_cmd_t m{};
  m.utime = t.utime;
  m.controller_id = t.controller_id;
  m.tick = t.tick;
  m.period_s = t.period_s;
  m.teleop_seq = t.teleop_seq;
  m.teleop_utime = t.teleop_utime;
  m.teleop_sender = t.teleop_sender;
  m.state_tick = t.state_tick;
  m.sim_state_seq = t.sim_state_seq;
  m.hw_state_seq = t.hw_state_seq;
  m.imu_seq = t.imu_seq;
  std::copy(t.position.begin(), t.position.end(), m.position);
  m.torque_enable = t.torque_enable;
  return m;
}

gait_status_t ToLcm(const ControllerStatus& s) {
  gait_status_t m{};
  m.utime = s.utime;
  m.tick = s.tick;
  m.controller_id = s.controller_id;
  m.other_controller_id = s.other_controller_id;
  m.other_controller_commands = s.other_controller_commands;
  m.mode = static_cast<int8_t>(s.mode);
  m.gait_name = s.gait_name;
  m.phase = s.phase;
  m.num_phases = s.num_phases;
  m.k = s.k;
  m.k_max = s.k_max;
  m.walking = s.walking;
  for (int i = 0; i < kNumLegs; ++i) m.lifted[i] = s.lifted[i];
  m.awaiting_touchdown = s.awaiting_touchdown;
  std::copy(s.foot_position.begin(), s.foot_position.end(), m.foot_position);
  std::copy(s.foot_error_m.begin(), s.foot_error_m.end(), m.foot_error_m);
  std::copy(s.body_offset.begin(), s.body_offset.end(), m.body_offset);
  std::copy(s.body_level.begin(), s.body_level.end(), m.body_level);
  m.level_held_ticks = s.level_held_ticks;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    m.foot_contact[leg] = s.foot_contact[leg];
    m.foot_load_share[leg] = s.foot_load_share[leg];
  }
  m.stride_m = s.stride_m;
  m.foot_height_m = s.foot_height_m;
  for (int j = 0; j < kNumJoints; ++j) m.saturated[j] = s.saturated[j];
  m.saturation_count = s.saturation_count;
  m.touchdown_wait_count = s.touchdown_wait_count;
  m.touchdown_timeout_count = s.touchdown_timeout_count;
  m.early_touchdown_count = s.early_touchdown_count;
  m.blocked_touchdown_count = s.blocked_touchdown_count;
  m.search_limit_count = s.search_limit_count;
  m.ground_height_m = s.ground_height_m;
  m.stability_margin_m = s.stability_margin_m;
  for (int i = 0; i < kNumLegs; ++i) {
    m.leg_failed[i] = s.leg_failed[i];
    m.leg_failure[i] = s.leg_failure[i];
  }
  m.deadman = s.deadman;
  m.estop = s.estop;
  m.active_sender = s.active_sender;
  m.reason = s.reason;
  m.num_rejects = static_cast<int32_t>(s.rejects.size());
  for (const auto& [reason, count] : s.rejects) {
    m.reject_reason.push_back(reason);
    m.reject_count.push_back(count);
  }
  return m;
}

gait_config_t ConfigMessage(const ControllerConfig& c) {
  gait_config_t m{};
  m.control_rate_hz = c.core.control_rate_hz;
  m.ik_mode = c.core.ik_mode == IkMode::kOpenLoop ? gait_config_t::IK_OPEN_LOOP
                                                  : gait_config_t::IK_CLOSED_LOOP;
  m.deadman_ticks = c.deadman_ticks;
  m.startup_window_ticks = c.startup_window_ticks;
  m.auto_stand = c.auto_stand;
  m.touchdown_timeout_ticks = c.core.touchdown_timeout_ticks;
  m.touchdown_tolerance_m = c.core.touchdown_tolerance_m;
  m.recentre = c.core.recentre;
  m.recentre_step_fraction = c.core.recentre_step_fraction;
  m.level_mode =
      c.levelling.mode == LevelMode::kLevel ? gait_config_t::LEVEL_IMU : gait_config_t::LEVEL_OFF;
  m.level_kp = c.levelling.kp;
  m.level_ki = c.levelling.ki_per_s;
  m.level_imu_timeout_ticks = c.levelling.imu_timeout_ticks;
  m.footing = c.core.footing == Footing::kAdaptive ? gait_config_t::FOOTING_ADAPTIVE
                                                   : gait_config_t::FOOTING_BLIND;
  m.search_depth_m = c.core.search_depth_m;
  m.search_speed_m_s = c.core.search_speed_m_s;
  return m;
}

bool ApplyConfigMessage(const gait_config_t& m, ControllerConfig* config, std::string* why) {
  ControllerConfig c = *config;
  if (!(std::isfinite(m.control_rate_hz) && m.control_rate_hz > 0)) {
    if (why) *why = "control_rate_hz " + NumberText(m.control_rate_hz);
    return false;
  }
  if (m.ik_mode != gait_config_t::IK_CLOSED_LOOP && m.ik_mode != gait_config_t::IK_OPEN_LOOP) {
    if (why) *why = "ik_mode " + std::to_string(m.ik_mode);
    return false;
  }
  if (m.level_mode != gait_config_t::LEVEL_OFF && m.level_mode != gait_config_t::LEVEL_IMU) {
    if (why) *why = "level_mode " + std::to_string(m.level_mode);
    return false;
  }
  if (m.footing != gait_config_t::FOOTING_BLIND && m.footing != gait_config_t::FOOTING_ADAPTIVE) {
    if (why) *why = "footing " + std::to_string(m.footing);
    return false;
  }
  if (m.control_rate_hz != c.core.control_rate_hz) {
    // The rate-derived settings (servo step, stand-up ticks) come from the description at
    // the config's rate: build the config at the recorded rate first.
    if (why)
      *why = "recorded at " + NumberText(m.control_rate_hz) + " Hz, config built for " +
             NumberText(c.core.control_rate_hz) + " Hz";
    return false;
  }
  c.core.ik_mode =
      m.ik_mode == gait_config_t::IK_OPEN_LOOP ? IkMode::kOpenLoop : IkMode::kClosedLoop;
  c.deadman_ticks = m.deadman_ticks;
  c.startup_window_ticks = m.startup_window_ticks;
  c.auto_stand = m.auto_stand;
  c.core.touchdown_timeout_ticks = m.touchdown_timeout_ticks;
  c.core.touchdown_tolerance_m = m.touchdown_tolerance_m;
  c.core.recentre = m.recentre;
  c.core.recentre_step_fraction = m.recentre_step_fraction;
  c.levelling.mode = m.level_mode == gait_config_t::LEVEL_IMU ? LevelMode::kLevel : LevelMode::kOff;
  c.levelling.kp = m.level_kp;
  c.levelling.ki_per_s = m.level_ki;
  c.levelling.imu_timeout_ticks = m.level_imu_timeout_ticks;
  c.core.footing =
      m.footing == gait_config_t::FOOTING_ADAPTIVE ? Footing::kAdaptive : Footing::kBlind;
  c.core.search_depth_m = m.search_depth_m;
  c.core.search_speed_m_s = m.search_speed_m_s;
  try {
    c.Validate();
  } catch (const std::invalid_argument& e) {
    if (why) *why = e.what();
    return false;
  }
  *config = c;
  return true;
}

}  // namespace hexapod::gait
