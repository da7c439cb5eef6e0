#include "servo_driver/servo_lcm.h"

#include <limits>

namespace hexapod::servo {

JointCommand FromLcm(const hexapod::joint_cmd_t& msg) {
  JointCommand c;
  c.tick = msg.tick;
  c.utime = msg.utime;
  for (int j = 0; j < kNumJoints; ++j) c.position[j] = msg.position[j];
  c.torque_enable = msg.torque_enable;
  return c;
}

hexapod::joint_state_t ToJointState(const JointFeedback& f, int64_t utime) {
  hexapod::joint_state_t m{};
  m.utime = utime;
  m.source = hexapod::joint_state_t::SOURCE_HARDWARE;
  m.tick = -1;
  m.cmd_tick = f.cmd_tick;
  m.sample_offset_us = f.cmd_tick < 0 ? -1 : f.sample_offset_us;
  for (int j = 0; j < kNumJoints; ++j) {
    // An invalid joint carries NaN: a reader that ignores `valid` gets a value every
    // process rejects, never a plausible wrong position.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    m.valid[j] = f.valid[j];
    m.position[j] = f.valid[j] ? f.position[j] : nan;
    m.velocity[j] = f.valid[j] ? f.velocity[j] : nan;
    m.effort[j] = f.valid[j] ? f.effort[j] : nan;
  }
  return m;
}

hexapod::servo_status_t ToServoStatus(const DriverStatus& s, const std::string& port, int64_t utime,
                                      const bus::CommandGate& gate) {
  hexapod::servo_status_t m{};
  m.utime = utime;
  m.port = port;
  m.port_open = s.port_open;
  m.torque_enabled = s.torque_enabled;
  m.state = StateName(s.state);
  m.num_servos = kNumJoints;
  for (const ServoHealth& h : s.servos) {
    m.id.push_back(h.id);
    m.responding.push_back(h.responding);
    m.temperature.push_back(h.temperature_c);
    m.voltage.push_back(h.voltage_v);
    m.load.push_back(h.load);
    m.hardware_error.push_back(h.hardware_error);
  }
  m.crc_errors = s.counters.crc_errors;
  m.timeouts = s.counters.timeouts;
  m.malformed = s.counters.malformed;
  m.status_errors = s.counters.status_errors;
  m.port_errors = s.counters.port_errors;
  m.cycles = s.cycles;
  m.cycle_rate_hz = s.cycle_rate_hz;
  m.commands_received = s.commands_received + gate.reject_total();
  m.commands_rejected = s.commands_rejected + gate.reject_total();
  m.commands_clamped = s.commands_clamped;
  m.fault_latched = s.fault_latched;
  m.last_event = s.last_event;
  bus::ReportGate(
      gate, {{"non_finite", s.rejected_non_finite}, {"outside_limits", s.rejected_outside_limits}},
      &m);
  return m;
}

}  // namespace hexapod::servo
