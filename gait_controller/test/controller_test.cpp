// Tests gait_controller/controller.cpp: start-up, the driver lock, the deadman, e-stop,
// validation (input_guard.cpp) and the output guard, with no bus, driven through the message
// translator (controller_lcm.h) as the shells drive it (the process tests use real udpm).

#include "gait_controller/controller.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "gait_controller/controller_lcm.h"
#include "gait_controller/input_guard.h"

namespace hexapod::gait {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return d;
}

teleop_cmd_t Cmd(const std::string& sender, int64_t seq, double vx = 0,
                 int8_t mode = teleop_cmd_t::MODE_NONE) {
  teleop_cmd_t c{};
  c.sender = sender;
  c.seq = seq;
  c.utime = 1000 * seq;
  c.walk_m[0] = vx;
  c.mode_request = mode;
  return c;
}

joint_state_t State(int64_t seq, const std::array<double, 3>& q,
                    int8_t source = joint_state_t::SOURCE_SIM) {
  joint_state_t s{};
  s.seq = seq;
  s.source = source;
  s.tick = seq;
  for (int i = 0; i < kNumLegs; ++i)
    for (int j = 0; j < 3; ++j) {
      s.position[JointIndex(i, j)] = q[j];
      s.valid[JointIndex(i, j)] = true;
    }
  return s;
}

int Lifted(const gait_status_t& s) {
  int n = 0;
  for (bool l : s.lifted) n += l;
  return n;
}

int64_t Rejects(const ControllerLcm& c, const std::string& reason) {
  auto it = c.controller().rejects().find(reason);
  return it == c.controller().rejects().end() ? 0 : it->second;
}

// A controller already standing (started from a measured home pose), driven by "pilot".
struct Rig {
  ControllerLcm c{Robot(), ControllerConfig::FromDescription(Robot())};
  int64_t tick = 0, seq = 0;
  joint_cmd_t last{};
  Rig() {
    c.OnJointState(State(0, Robot().home_rad));
    Step();
  }
  void Step() { last = c.Tick(tick, tick * 20000), ++tick; }
  void Send(double vx, int8_t mode = teleop_cmd_t::MODE_NONE, const std::string& who = "pilot") {
    c.OnTeleop(Cmd(who, ++seq, vx, mode));
  }
};

TEST(ControllerTest, SequenceTrackerTakesForgedExtremes) {
  SequenceTracker t;
  t.Record(std::numeric_limits<int64_t>::max());
  // Far behind the last: a restarted sender (last - seq would overflow).
  EXPECT_EQ(t.Classify(std::numeric_limits<int64_t>::min()), SequenceTracker::Order::kRestarted);
  EXPECT_EQ(t.Classify(std::numeric_limits<int64_t>::max() - 10), SequenceTracker::Order::kOld);
  t.Record(std::numeric_limits<int64_t>::min());
  EXPECT_EQ(t.Classify(0), SequenceTracker::Order::kNext);
}

TEST(ControllerTest, StartsFromAMeasuredPoseOrAfterTheWindowFromRest) {
  {
    ControllerLcm c(Robot(), ControllerConfig::FromDescription(Robot()));
    const std::array<double, 3> q = {0.1, 0.8, 0.2};
    c.OnJointState(State(0, q));
    joint_cmd_t out = c.Tick(0, 0);
    EXPECT_TRUE(c.started());
    EXPECT_EQ(c.Status().mode, gait_status_t::MODE_RESTING);
    for (int i = 0; i < kNumLegs; ++i) EXPECT_DOUBLE_EQ(out.position[JointIndex(i, 1)], 0.8);
  }
  {
    ControllerConfig cfg = ControllerConfig::FromDescription(Robot());
    ControllerLcm c(Robot(), cfg);
    for (int t = 0; t < cfg.startup_window_ticks; ++t) {
      c.Tick(t, 0);
      EXPECT_FALSE(c.started());
      EXPECT_EQ(c.Status().reason, "waiting for a joint state");
    }
    joint_cmd_t out = c.Tick(cfg.startup_window_ticks, 0);
    EXPECT_TRUE(c.started());
    EXPECT_DOUBLE_EQ(out.position[1], Robot().rest_rad[1]);
  }
  {
    Rig r;  // measured at home: standing straight away
    EXPECT_EQ(r.c.Status().mode, gait_status_t::MODE_STANDING);
  }
}

TEST(ControllerTest, WalksAfterANeutralCommandWithTwoFeetLifted) {
  Rig r;
  r.Send(0.04);  // not neutral: ignored until a neutral command arms the driver
  for (int t = 0; t < 5; ++t) r.Step(), r.Send(0.04);
  EXPECT_FALSE(r.c.Status().walking);
  EXPECT_EQ(r.c.Status().reason, "waiting for a neutral command before moving");
  r.Send(0);
  r.Step();
  for (int t = 0; t < 40; ++t) {
    r.Send(0.04);
    r.Step();
    EXPECT_EQ(Lifted(r.c.Status()), 2);
    EXPECT_EQ(r.last.teleop_seq, r.seq);
    EXPECT_EQ(r.last.teleop_sender, "pilot");
    EXPECT_TRUE(r.last.torque_enable);
  }
  EXPECT_TRUE(r.c.Status().walking);
}

joint_state_t StateOf(const joint_cmd_t& cmd, int64_t seq, int8_t source) {
  joint_state_t s = State(seq, {0, 0, 0}, source);
  for (int j = 0; j < kNumJoints; ++j) s.position[j] = cmd.position[j];
  return s;
}

// Walks 60 ticks feeding each tick a joint state per source: `lag` ticks behind the command
// (0 = a perfect servo), or none when lag < 0. Returns the ticks spent waiting for touch-down.
int64_t TouchdownWaits(int sim_lag, int hw_lag) {
  Rig r;
  r.Send(0);
  r.Step();
  std::vector<joint_cmd_t> sent(1, r.last);
  for (int t = 0; t < 60; ++t) {
    auto at = [&](int lag) {
      return sent[std::max<int>(0, static_cast<int>(sent.size()) - 1 - lag)];
    };
    // The simulator's state arrives last: "the latest state" would be the simulator's.
    if (hw_lag >= 0) r.c.OnJointState(StateOf(at(hw_lag), t + 1, joint_state_t::SOURCE_HARDWARE));
    if (sim_lag >= 0) r.c.OnJointState(StateOf(at(sim_lag), t + 1, joint_state_t::SOURCE_SIM));
    r.Send(0.04);
    r.Step();
    sent.push_back(r.last);
    EXPECT_EQ(Lifted(r.c.Status()), 2);
  }
  return r.c.Status().touchdown_wait_count;
}

TEST(ControllerTest, TouchdownConfirmationTrustsTheRobotOverATwinSimulator) {
  // A servo three ticks late leaves the landing feet up when the swing's sub-steps end.
  EXPECT_GT(TouchdownWaits(/*sim*/ 3, /*hw*/ -1), 0);
  EXPECT_EQ(TouchdownWaits(/*sim*/ 0, /*hw*/ -1), 0);
  // Both running (twin): the hardware's state decides, whatever arrives last.
  EXPECT_GT(TouchdownWaits(/*sim*/ 0, /*hw*/ 3), 0);
  EXPECT_EQ(TouchdownWaits(/*sim*/ 3, /*hw*/ 0), 0);
  // No measurement at all: the paper's fixed timing.
  EXPECT_EQ(TouchdownWaits(-1, -1), 0);
}

TEST(ControllerTest, SettingsMessageRoundTripsAndBadValuesAreRefused) {
  ControllerConfig a = ControllerConfig::FromDescription(Robot());
  a.core.ik_mode = IkMode::kOpenLoop;
  a.core.recentre = false;
  a.core.touchdown_timeout_ticks = 3;
  a.core.touchdown_tolerance_m = 0.002;
  a.deadman_ticks = 7;
  a.startup_window_ticks = 4;
  a.auto_stand = true;
  const gait_config_t m = ConfigMessage(a);
  ControllerConfig b = ControllerConfig::FromDescription(Robot());
  std::string why;
  ASSERT_TRUE(ApplyConfigMessage(m, &b, &why)) << why;
  EXPECT_EQ(ConfigMessage(b).ik_mode, m.ik_mode);
  EXPECT_EQ(b.core.ik_mode, IkMode::kOpenLoop);
  EXPECT_FALSE(b.core.recentre);
  EXPECT_EQ(b.core.touchdown_timeout_ticks, 3);
  EXPECT_EQ(b.core.touchdown_tolerance_m, 0.002);
  EXPECT_EQ(b.deadman_ticks, 7);
  EXPECT_EQ(b.startup_window_ticks, 4);
  EXPECT_TRUE(b.auto_stand);
  for (auto spoil : std::vector<std::function<void(gait_config_t&)>>{
           [](gait_config_t& x) { x.touchdown_tolerance_m = std::nan(""); },
           [](gait_config_t& x) { x.touchdown_timeout_ticks = -1; },
           [](gait_config_t& x) { x.deadman_ticks = 0; }, [](gait_config_t& x) { x.ik_mode = 9; },
           [](gait_config_t& x) { x.control_rate_hz = 0; },
           [](gait_config_t& x) { x.recentre_step_fraction = -1; }}) {
    gait_config_t bad = m;
    spoil(bad);
    ControllerConfig c = ControllerConfig::FromDescription(Robot());
    const ControllerConfig before = c;
    why.clear();
    EXPECT_FALSE(ApplyConfigMessage(bad, &c, &why));
    EXPECT_FALSE(why.empty());
    EXPECT_EQ(c.deadman_ticks, before.deadman_ticks);  // unchanged
    EXPECT_EQ(c.core.recentre, before.core.recentre);
  }
}

TEST(ControllerTest, NoDeadmanBeforeTheFirstCommandNorAfterARelease) {
  Rig r;  // ticked once, with no teleop yet (a lockstep run's tick 0)
  gait_status_t s = r.c.Status();
  EXPECT_FALSE(s.deadman);
  EXPECT_EQ(s.reason, "no teleop command yet");
  r.Send(0);
  r.Step();
  r.Send(0, teleop_cmd_t::MODE_RELEASE);
  r.Step();
  s = r.c.Status();
  EXPECT_FALSE(s.deadman);
  EXPECT_NE(s.reason.find("released"), std::string::npos) << s.reason;
}

TEST(ControllerTest, DeadmanStopsWalkingAndNeedsANeutralCommandToResume) {
  Rig r;
  r.Send(0);
  r.Step();
  for (int t = 0; t < 17; ++t) r.Send(0.04), r.Step();
  ASSERT_TRUE(r.c.Status().walking);
  const int deadman = r.c.config().deadman_ticks;
  // The stream stops: within the timeout plus one swing, all six feet are down.
  int t = 0;
  for (; t < deadman + 12; ++t) r.Step();
  gait_status_t s = r.c.Status();
  EXPECT_TRUE(s.deadman);
  EXPECT_EQ(Lifted(s), 0);
  EXPECT_FALSE(s.walking);
  EXPECT_NE(s.reason.find("deadman"), std::string::npos) << s.reason;
  EXPECT_EQ(s.active_sender, "");  // the timeout freed the lock
  // A walking command alone does not restart it...
  for (t = 0; t < 20; ++t) r.Send(0.04), r.Step();
  EXPECT_FALSE(r.c.Status().walking);
  EXPECT_FALSE(r.c.Status().deadman) << "commands arrive again";
  // ...a neutral one first does.
  r.Send(0), r.Step();
  for (t = 0; t < 3; ++t) r.Send(0.04), r.Step();
  EXPECT_TRUE(r.c.Status().walking);
}

TEST(ControllerTest, OneDriverAtATime) {
  Rig r;
  r.Send(0);
  r.Step();
  for (int t = 0; t < 10; ++t) {
    r.Send(0);
    r.c.OnTeleop(Cmd("intruder", t + 1, 0.04));
    r.Step();
  }
  EXPECT_EQ(Rejects(r.c, "teleop_other_sender"), 10);
  EXPECT_FALSE(r.c.Status().walking);
  EXPECT_EQ(r.c.Status().active_sender, "pilot");
  // Release frees the lock for the next sender.
  r.Send(0, teleop_cmd_t::MODE_RELEASE);
  r.Step();
  EXPECT_EQ(r.c.Status().active_sender, "");
  r.c.OnTeleop(Cmd("intruder", 20, 0));
  r.Step();
  r.c.OnTeleop(Cmd("intruder", 21, 0.04));
  r.Step();
  EXPECT_EQ(r.c.Status().active_sender, "intruder");
  EXPECT_TRUE(r.c.Status().walking);
}

TEST(ControllerTest, EstopFromAnySenderHoldsThePoseWithTorqueOff) {
  Rig r;
  r.Send(0);
  r.Step();
  for (int t = 0; t < 15; ++t) r.Send(0.04), r.Step();
  const joint_cmd_t before = r.last;
  r.c.OnTeleop(Cmd("bystander", 1, 0, teleop_cmd_t::MODE_ESTOP));
  for (int t = 0; t < 10; ++t) {
    r.Send(0.04);
    r.Step();
    EXPECT_FALSE(r.last.torque_enable);
    for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(r.last.position[j], before.position[j]);
    EXPECT_EQ(r.c.Status().mode, gait_status_t::MODE_ESTOP);
  }
  // Only the lock holder clears it.
  r.c.OnTeleop(Cmd("bystander", 2, 0, teleop_cmd_t::MODE_RESET));
  r.Step();
  EXPECT_TRUE(r.c.controller().estop());
  r.Send(0, teleop_cmd_t::MODE_RESET);
  r.Step();
  EXPECT_FALSE(r.c.controller().estop());
  EXPECT_TRUE(r.last.torque_enable);
}

TEST(ControllerTest, StandAndSitOnRequest) {
  ControllerLcm c(Robot(), ControllerConfig::FromDescription(Robot()));
  c.OnJointState(State(0, Robot().rest_rad));
  int64_t t = 0, seq = 0;
  c.Tick(t++, 0);
  EXPECT_EQ(c.Status().mode, gait_status_t::MODE_RESTING);
  for (int i = 0; i < 400 && c.Status().mode != gait_status_t::MODE_STANDING; ++i) {
    c.OnTeleop(Cmd("pilot", ++seq, 0, teleop_cmd_t::MODE_STAND));
    c.Tick(t++, 0);
  }
  EXPECT_EQ(c.Status().mode, gait_status_t::MODE_STANDING);
  for (int i = 0; i < 400 && c.Status().mode != gait_status_t::MODE_RESTING; ++i) {
    c.OnTeleop(Cmd("pilot", ++seq, 0, teleop_cmd_t::MODE_SIT));
    c.Tick(t++, 0);
  }
  EXPECT_EQ(c.Status().mode, gait_status_t::MODE_RESTING);
}

TEST(ControllerTest, AutoStand) {
  ControllerConfig cfg = ControllerConfig::FromDescription(Robot());
  cfg.auto_stand = true;
  ControllerLcm c(Robot(), cfg);
  c.OnJointState(State(0, Robot().rest_rad));
  for (int t = 0; t < 400; ++t) c.Tick(t, 0);
  EXPECT_EQ(c.Status().mode, gait_status_t::MODE_STANDING);
}

TEST(ControllerTest, ValidationCountsEachReason) {
  Rig r;
  teleop_cmd_t bad = Cmd("pilot", 100);
  bad.walk_m[1] = std::numeric_limits<double>::quiet_NaN();
  r.c.OnTeleop(bad);
  bad = Cmd("pilot", 101);
  bad.body_angular_rate[2] = 1e9;
  r.c.OnTeleop(bad);
  bad = Cmd("pilot", 102);
  bad.gait_name = "gallop";
  r.c.OnTeleop(bad);
  bad = Cmd("pilot", 103);
  bad.mode_request = 42;
  r.c.OnTeleop(bad);
  r.c.OnTeleop(Cmd("", 104));
  r.c.OnTeleop(Cmd("pilot", 5));
  r.c.OnTeleop(Cmd("pilot", 5));  // duplicate
  r.c.CountReject("teleop_malformed");
  joint_state_t s = State(1, Robot().home_rad);
  s.position[4] = INFINITY;
  r.c.OnJointState(s);
  s = State(3, Robot().home_rad);  // a joint not read (NaN, not valid): incomplete, not bad
  s.position[5] = NAN;
  s.valid[5] = false;
  r.c.OnJointState(s);
  s = State(2, Robot().home_rad, 7);
  r.c.OnJointState(s);
  imu_t imu{};
  imu.orientation[0] = 2;
  r.c.OnImu(imu);
  r.Step();
  EXPECT_EQ(Rejects(r.c, "teleop_non_finite"), 1);
  EXPECT_EQ(Rejects(r.c, "teleop_out_of_range"), 1);
  EXPECT_EQ(Rejects(r.c, "teleop_unknown_gait"), 1);
  EXPECT_EQ(Rejects(r.c, "teleop_bad_mode"), 1);
  EXPECT_EQ(Rejects(r.c, "teleop_no_sender"), 1);
  EXPECT_EQ(Rejects(r.c, "teleop_old_seq"), 1);
  EXPECT_EQ(Rejects(r.c, "teleop_malformed"), 1);
  EXPECT_EQ(Rejects(r.c, "joint_state_non_finite"), 1);
  EXPECT_EQ(Rejects(r.c, "joint_state_incomplete"), 1);
  EXPECT_EQ(Rejects(r.c, "joint_state_bad_source"), 1);
  EXPECT_EQ(Rejects(r.c, "imu_out_of_range"), 1);
  const gait_status_t st = r.c.Status();
  EXPECT_EQ(st.num_rejects, static_cast<int>(st.reject_reason.size()));
  EXPECT_EQ(st.reject_count.size(), st.reject_reason.size());
}

// Any sequence of messages (random, extreme, NaN, other senders, mode requests) and ticks:
// every command is finite, within the limits, and within the servo's one-tick travel.
RC_GTEST_PROP(ControllerProp, CommandsAreAlwaysSafe, ()) {
  const auto any = [] {
    return *rc::gen::oneOf(
        rc::gen::map(rc::gen::inRange(-1000, 1001), [](int i) { return i / 10000.0; }),
        rc::gen::arbitrary<double>(),
        rc::gen::element(std::numeric_limits<double>::quiet_NaN(),
                         std::numeric_limits<double>::infinity(), -1e300, 0.0));
  };
  ControllerConfig cfg = ControllerConfig::FromDescription(Robot());
  cfg.core.ik_mode = *rc::gen::element(IkMode::kClosedLoop, IkMode::kOpenLoop);
  ControllerLcm c(Robot(), cfg);
  RobotDescription robot = Robot();
  const double max_step = robot.MaxJointStepRad();
  joint_cmd_t prev{};
  bool have_prev = false;
  int64_t seq = 0;
  for (int t = 0; t < 400; ++t) {
    const int n = *rc::gen::inRange(0, 3);
    for (int m = 0; m < n; ++m) {
      teleop_cmd_t cmd = Cmd(*rc::gen::element<std::string>("a", "a", "a", "b"),
                             *rc::gen::inRange(0, 3) ? ++seq : seq - 3);
      cmd.walk_m[0] = any();
      cmd.walk_m[1] = any();
      cmd.yaw_rate = any();
      for (int a = 0; a < 3; ++a) cmd.body_velocity[a] = any(), cmd.body_angular_rate[a] = any();
      if (*rc::gen::inRange(0, 4) == 0)
        cmd.stride_m = any(), cmd.foot_height_m = any(), cmd.k_max = *rc::gen::inRange(-3, 30);
      cmd.mode_request = static_cast<int8_t>(*rc::gen::inRange(-1, 7));
      c.OnTeleop(cmd);
    }
    if (*rc::gen::inRange(0, 10) == 0) {
      std::array<double, 3> q = {any(), any(), any()};
      c.OnJointState(State(t, q));
    }
    const joint_cmd_t out = c.Tick(t, t);
    for (int i = 0; i < kNumLegs; ++i)
      for (int j = 0; j < 3; ++j) {
        const double v = out.position[JointIndex(i, j)];
        RC_ASSERT(std::isfinite(v));
        RC_ASSERT(v >= robot.joint_min_rad[j] && v <= robot.joint_max_rad[j]);
        if (have_prev && c.started())
          RC_ASSERT(std::abs(v - prev.position[JointIndex(i, j)]) <= max_step + 1e-12);
      }
    if (c.started()) prev = out, have_prev = true;
  }
}

TEST(ControllerTest, SameInputsSameOutputsBitForBit) {
  auto run = [] {
    Rig r;
    std::vector<joint_cmd_t> out;
    r.Send(0);
    for (int t = 0; t < 300; ++t) {
      if (t % 3 == 0) r.Send(t < 150 ? 0.03 : -0.02);
      if (t % 50 == 0) r.c.OnTeleop(Cmd("other", t + 1, 0.04));
      r.Step();
      out.push_back(r.last);
    }
    return out;
  };
  auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    std::vector<uint8_t> ea(a[i].getEncodedSize()), eb(b[i].getEncodedSize());
    a[i].encode(ea.data(), 0, ea.size());
    b[i].encode(eb.data(), 0, eb.size());
    ASSERT_EQ(ea, eb) << "tick " << i;
  }
}

TEST(ControllerTest, GaitChangeSentOnceTakesEffectAtTheBoundary) {
  Rig r;
  r.Send(0);
  r.Step();
  for (int t = 0; t < 5; ++t) r.Send(0.04), r.Step();  // mid-swing of the pair gait
  teleop_cmd_t change = Cmd("pilot", ++r.seq, 0.04);
  change.gait_name = "tripod";
  change.k_max = 8;
  r.c.OnTeleop(change);
  r.Step();
  for (int t = 0; t < 20; ++t) r.Send(0.04), r.Step();  // later messages say "keep"
  EXPECT_EQ(r.c.Status().gait_name, "tripod");
  EXPECT_EQ(r.c.Status().k_max, 8);
  EXPECT_EQ(Lifted(r.c.Status()), 3);
}

}  // namespace
}  // namespace hexapod::gait

namespace hexapod::gait {
namespace {

imu_t Tilted(int64_t seq, double roll, double pitch) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  imu_t m{};
  m.seq = seq;
  m.orientation[0] = q.w();
  m.orientation[1] = q.x();
  m.orientation[2] = q.y();
  m.orientation[3] = q.z();
  m.magnetic[0] = 1;
  return m;
}

TEST(ControllerTest, LevelsTheBodyFromTheImuAndHoldsWhenItStops) {
  ControllerConfig cfg = ControllerConfig::FromDescription(Robot());
  cfg.levelling.mode = LevelMode::kLevel;
  ControllerLcm c(Robot(), cfg);
  c.OnJointState(State(0, Robot().home_rad));
  int64_t tick = 0, seq = 0;
  // The ground is tilted 0.1 rad in roll; the IMU reads it plus what the body turned.
  for (; tick < 150; ++tick) {
    const gait_status_t s = c.Status();
    c.OnImu(Tilted(++seq, 0.1 + s.body_level[0], s.body_level[1]));
    c.Tick(tick, tick * 20000);
  }
  EXPECT_NEAR(c.Status().body_level[0], -0.1, 0.005);
  EXPECT_NEAR(c.Status().body_level[1], 0.0, 0.005);
  EXPECT_EQ(c.Status().level_held_ticks, 0);
  // A NaN sample is refused and counted; past the timeout (5 ticks) the correction holds.
  imu_t bad = Tilted(++seq, 0.3, 0.0);
  bad.orientation[1] = NAN;
  c.OnImu(bad);
  const double held = c.Status().body_level[0];
  for (int t = 0; t < 20; ++t) c.Tick(tick, tick * 20000), ++tick;
  EXPECT_EQ(Rejects(c, "imu_non_finite"), 1);
  EXPECT_EQ(c.Status().level_held_ticks, 15);  // ticks 6..20 after the last sample
  EXPECT_EQ(c.Status().body_level[0], held);
  // The joint command names the IMU sample it had (replay feeds up to it).
  EXPECT_EQ(c.Tick(tick, tick * 20000).imu_seq, seq - 1);
}

TEST(ControllerTest, WithoutLevellingTheImuMovesNothing) {
  ControllerLcm c(Robot(), ControllerConfig::FromDescription(Robot()));
  c.OnJointState(State(0, Robot().home_rad));
  c.Tick(0, 0);
  const joint_cmd_t before = c.Tick(1, 20000);
  for (int64_t t = 2; t < 30; ++t) {
    c.OnImu(Tilted(t, 0.2, 0.1));
    c.Tick(t, t * 20000);
  }
  const joint_cmd_t after = c.Tick(30, 30 * 20000);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(after.position[j], before.position[j]);
  EXPECT_EQ(c.Status().body_level[0], 0.0);
}

}  // namespace
}  // namespace hexapod::gait
