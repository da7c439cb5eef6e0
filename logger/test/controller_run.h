#pragma once

// A run of the gait controller core as hexapod-gait's shell would do it, with every input
// and output logged (for the replay tests and benchmark): stand, walk forward, change
// direction mid-step, turn, stop; a second teleop sender that is ignored.

#include <string>
#include <vector>

#include "bus/channels.h"
#include "gait_controller/controller_lcm.h"
#include "logger/test/log_test_util.h"

namespace hexapod::logger::testing {

inline teleop_cmd_t Teleop(const std::string& sender, int64_t seq, int64_t utime, double vx,
                           double vy, double yaw) {
  teleop_cmd_t m{};
  m.utime = utime;
  m.seq = seq;
  m.sender = sender;
  m.walk_m[0] = vx;
  m.walk_m[1] = vy;
  m.yaw_rate = yaw;
  return m;
}

inline joint_state_t HomeState(const RobotDescription& robot, int64_t seq, int64_t tick,
                               int64_t utime) {
  joint_state_t s{};
  s.utime = utime;
  s.seq = seq;
  s.source = joint_state_t::SOURCE_SIM;
  s.tick = tick;
  s.cmd_tick = tick - 1;
  for (int i = 0; i < kNumLegs; ++i)
    for (int j = 0; j < 3; ++j) {
      s.position[JointIndex(i, j)] = robot.home_rad[j];
      s.valid[JointIndex(i, j)] = 1;
    }
  return s;
}

// `lockstep`: one sim
// state per tick, named by state_tick; else one state at the start and the wall clock.
inline std::vector<RawEvent> RecordRun(const RobotDescription& robot, bool lockstep,
                                       int ticks = 260) {
  gait::ControllerLcm c(robot, gait::ControllerConfig::FromDescription(robot));
  std::vector<RawEvent> log;
  const int64_t t0 = 1'700'000'000'000'000;
  int64_t seq = 0, other_seq = 0;
  for (int64_t tick = 0; tick < ticks; ++tick) {
    const int64_t utime = t0 + tick * 20000;
    if (lockstep || tick == 0) {
      const joint_state_t s = HomeState(robot, tick, lockstep ? tick : -1, utime);
      log.push_back(testing::Encode(utime + 100, channels::kJointState, s));
      c.OnJointState(s);
    }
    if (tick % 2 == 0) {  // teleop at 25 Hz, two messages now and then
      double vx = 0, vy = 0, yaw = 0;
      const int64_t phase = tick % 260;  // the pattern repeats in longer runs
      if (phase >= 10 && phase < 90) vx = 0.03;
      if (phase >= 90 && phase < 150) vx = 0.01, vy = 0.025;  // direction change mid-step
      if (phase >= 150 && phase < 210) vx = 0.02, yaw = 0.4;
      for (int burst = 0; burst < (tick % 10 == 0 ? 2 : 1); ++burst) {
        const teleop_cmd_t m = Teleop("pad", seq++, utime + 300 + burst, vx, vy, yaw);
        log.push_back(testing::Encode(utime + 400 + burst, channels::kTeleop, m));
        c.OnTeleop(m);
      }
    }
    if (tick % 40 == 5) {
      const teleop_cmd_t m = Teleop("intruder", other_seq++, utime + 500, 0.04, 0, 0);
      log.push_back(testing::Encode(utime + 600, channels::kTeleop, m));
      c.OnTeleop(m);
    }
    const joint_cmd_t cmd = c.Tick(tick, utime, lockstep ? tick : -1);
    if (!c.started()) continue;
    log.push_back(testing::Encode(utime + 1000, channels::kJointCmd, cmd));
    log.push_back(testing::Encode(utime + 1100, channels::kGaitStatus, c.Status()));
  }
  return log;
}

}  // namespace hexapod::logger::testing
