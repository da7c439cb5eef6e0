// Tests gait_controller/gait_main.cpp: starts the real hexapod-gait in this test's private
// network namespace (NETNS), talks to it over real udpm, and checks its safety rules.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "bus/channels.h"
#include "bus/lcm_shell.h"
#include "hexapod/gait_config_t.hpp"
#include "hexapod/gait_status_t.hpp"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"
#include "robot_model/description.h"
#include "tests/support/child_process.h"

namespace hexapod {
namespace {

const std::string kBin = std::string(HEXAPOD_BIN_DIR) + "/hexapod-gait";

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return d;
}

// The process under test (stopped with SIGTERM and reaped on destruction).
std::unique_ptr<test::ChildProcess> Gait(std::vector<std::string> args) {
  args.insert(args.begin(), kBin);
  return std::make_unique<test::ChildProcess>(
      args, test::ChildProcess::Options{.capture = false, .env = {}});
}

struct Bus {
  std::unique_ptr<lcm::LCM> lcm{bus::OpenLcm("")};
  std::vector<joint_cmd_t> cmds;
  std::vector<std::vector<uint8_t>> cmd_bytes;
  std::vector<gait_status_t> statuses;
  Bus() {
    lcm->subscribe(channels::kJointCmd, &Bus::OnCmd, this);
    lcm->subscribe(channels::kGaitStatus, &Bus::OnStatus, this);
  }
  void OnCmd(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    joint_cmd_t m;
    if (bus::SafeDecode(rbuf, &m) != bus::DecodeStatus::kOk) return;
    cmds.push_back(m);
    const auto* b = static_cast<const uint8_t*>(rbuf->data);
    cmd_bytes.emplace_back(b, b + rbuf->data_size);
  }
  void OnStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    gait_status_t m;
    if (bus::SafeDecode(rbuf, &m) == bus::DecodeStatus::kOk) statuses.push_back(m);
  }
  // Handles messages for `ms` milliseconds.
  void Pump(int ms) {
    const int64_t end = bus::MonotonicMicros() + ms * 1000;
    while (bus::MonotonicMicros() < end) bus::HandleFor(*lcm, 5);
  }
  // Handles messages until pred() or the timeout; returns pred().
  bool PumpUntil(const std::function<bool()>& pred, int ms) {
    const int64_t end = bus::MonotonicMicros() + ms * 1000;
    while (!pred() && bus::MonotonicMicros() < end) bus::HandleFor(*lcm, 5);
    return pred();
  }
  void Teleop(const std::string& sender, int64_t seq, double vx, double vy = 0, int8_t mode = 0) {
    teleop_cmd_t c{};
    c.sender = sender;
    c.seq = seq;
    c.utime = seq * 20000;
    c.walk_m[0] = vx;
    c.walk_m[1] = vy;
    c.mode_request = mode;
    lcm->publish(channels::kTeleop, &c);
  }
  void State(int64_t seq, int64_t tick, int8_t source, const std::array<double, 3>& q) {
    joint_state_t s{};
    s.seq = seq;
    s.tick = tick;
    s.utime = tick * 20000;
    s.source = source;
    s.cmd_tick = -1;
    for (int i = 0; i < kNumLegs; ++i)
      for (int j = 0; j < 3; ++j)
        s.position[JointIndex(i, j)] = q[j], s.valid[JointIndex(i, j)] = true;
    lcm->publish(channels::kJointState, &s);
  }
};

int Lifted(const gait_status_t& s) {
  int n = 0;
  for (bool l : s.lifted) n += l;
  return n;
}

int64_t Rejects(const gait_status_t& s, const std::string& reason) {
  for (int i = 0; i < s.num_rejects; ++i)
    if (s.reject_reason[i] == reason) return s.reject_count[i];
  return 0;
}

void ExpectSafe(const joint_cmd_t& c) {
  for (int i = 0; i < kNumLegs; ++i)
    for (int j = 0; j < 3; ++j) {
      const double v = c.position[JointIndex(i, j)];
      ASSERT_TRUE(std::isfinite(v));
      ASSERT_GE(v, Robot().joint_min_rad[j]);
      ASSERT_LE(v, Robot().joint_max_rad[j]);
    }
}

// Starts hexapod-gait (wall clock) standing: a hardware joint state at home within the
// start-up window. Returns false if it never reported standing.
bool StartStanding(Bus& b) {
  for (int i = 0; i < 100; ++i) {
    b.State(i + 1, -1, joint_state_t::SOURCE_HARDWARE, Robot().home_rad);
    b.Pump(20);
    if (!b.statuses.empty() && b.statuses.back().mode == gait_status_t::MODE_STANDING) return true;
  }
  return false;
}

// Sends `n` teleop messages at 50 Hz from `sender`, pumping the bus in between.
void Drive(Bus& b, const std::string& sender, int64_t* seq, int n, double vx, double vy = 0) {
  for (int i = 0; i < n; ++i) {
    b.Teleop(sender, ++*seq, vx, vy);
    b.Pump(20);
  }
}

TEST(GaitMainTest, HelpDocumentsEveryFlagAndBadInputFails) {
  const test::RunResult help = test::Run({kBin, "--help"});
  EXPECT_EQ(help.status, 0);
  for (const char* flag :
       {"--lcm-url", "--config", "--rate", "--lockstep", "--auto-stand", "--deadman",
        "--startup-window", "--ik-mode", "--touchdown-timeout", "--touchdown-tolerance",
        "--no-recentre", "--footing", "--search-depth", "--search-speed", "--level"})
    EXPECT_NE(help.all().find(flag), std::string::npos) << flag;
  const test::RunResult bogus = test::Run({kBin, "--bogus"});
  EXPECT_NE(bogus.status, 0);
  EXPECT_NE(bogus.all().find("--bogus"), std::string::npos) << bogus.all();
  const test::RunResult config = test::Run({kBin, "--config", "/nonexistent.toml"});
  EXPECT_EQ(config.status, 2);
  EXPECT_NE(config.all().find("/nonexistent.toml"), std::string::npos) << config.all();
  EXPECT_NE(test::Run({kBin, "--rate", "-5"}).status, 0);
  EXPECT_NE(test::Run({kBin, "--footing", "sideways"}).status, 0);
  EXPECT_NE(test::Run({kBin, "--search-depth", "nan"}).status, 0);
  EXPECT_NE(test::Run({kBin, "--search-speed", "0"}).status, 0);
}

TEST(GaitMainTest, PublishesItsSettingsOnceASecond) {
  // What replay needs is on the bus: the flags as given, first at tick 0, then every 50.
  Bus b;
  std::vector<gait_config_t> configs;
  struct Sink {
    std::vector<gait_config_t>* out;
    void On(const lcm::ReceiveBuffer* rbuf, const std::string&) {
      gait_config_t m;
      if (bus::SafeDecode(rbuf, &m) == bus::DecodeStatus::kOk) out->push_back(m);
    }
  } sink{&configs};
  b.lcm->subscribe(channels::kGaitConfig, &Sink::On, &sink);
  const auto p = Gait({"--ik-mode", "open", "--no-recentre", "--touchdown-timeout", "0.1",
                       "--deadman", "0.3", "--auto-stand", "--footing", "adaptive",
                       "--search-depth", "0.03", "--search-speed", "0.1"});
  ASSERT_TRUE(b.PumpUntil([&] { return configs.size() >= 2; }, 5000));
  const gait_config_t& c = configs.front();
  EXPECT_EQ(c.tick, 0);
  EXPECT_EQ(configs[1].tick, 50);
  EXPECT_EQ(c.ik_mode, gait_config_t::IK_OPEN_LOOP);
  EXPECT_FALSE(c.recentre);
  EXPECT_EQ(c.touchdown_timeout_ticks, 5);
  EXPECT_EQ(c.deadman_ticks, 15);
  EXPECT_TRUE(c.auto_stand);
  EXPECT_EQ(c.footing, gait_config_t::FOOTING_ADAPTIVE);
  EXPECT_DOUBLE_EQ(c.search_depth_m, 0.03);
  EXPECT_DOUBLE_EQ(c.search_speed_m_s, 0.1);
  EXPECT_FALSE(c.lockstep);
  EXPECT_DOUBLE_EQ(c.control_rate_hz, 50.0);
  EXPECT_EQ(c.description_path, DefaultConfigPath());
  EXPECT_EQ(c.description_hash, FileHash(DefaultConfigPath()));
  EXPECT_NE(c.description_hash, 0);
}

TEST(GaitMainTest, WalksThenDeadmanStopsWithAllFeetDown) {
  Bus b;
  const auto p = Gait({});
  ASSERT_TRUE(StartStanding(b));
  int64_t seq = 0;
  Drive(b, "pilot", &seq, 10, 0);  // neutral: arms the driver
  b.statuses.clear();
  b.cmds.clear();
  Drive(b, "pilot", &seq, 100, 0.04);  // 2 s of walking
  ASSERT_GT(b.statuses.size(), 60u);
  std::set<int> phases;
  int walking = 0;
  for (size_t i = 20; i < b.statuses.size(); ++i) {  // after the first swing started
    const gait_status_t& s = b.statuses[i];
    EXPECT_EQ(Lifted(s), 2) << "status " << i;
    phases.insert(s.phase);
    walking += s.walking;
  }
  EXPECT_EQ(phases, (std::set<int>{0, 1, 2}));
  EXPECT_GT(walking, 40);
  // Joint commands change with the phase.
  ASSERT_GT(b.cmds.size(), 60u);
  double moved = 0;
  for (int j = 0; j < kNumJoints; ++j)
    moved = std::max(moved, std::abs(b.cmds.back().position[j] - b.cmds[10].position[j]));
  EXPECT_GT(moved, 0.01);
  for (const auto& c : b.cmds) ExpectSafe(c);

  // Kill the command stream: within the timeout (0.5 s) plus one swing (11 ticks) plus a
  // margin for scheduling, walking has stopped with all six feet down.
  b.statuses.clear();
  const int budget_ms = 500 + 11 * 20 + 600;
  b.Pump(budget_ms);
  ASSERT_FALSE(b.statuses.empty());
  const gait_status_t& s = b.statuses.back();
  EXPECT_TRUE(s.deadman);
  EXPECT_FALSE(s.walking);
  EXPECT_EQ(Lifted(s), 0);
  EXPECT_NE(s.reason.find("deadman"), std::string::npos) << s.reason;
  EXPECT_EQ(s.active_sender, "");
  // It was still walking shortly after the stream stopped (the timeout is not instant).
  EXPECT_TRUE(b.statuses.front().walking || Lifted(b.statuses.front()) == 2);
  EXPECT_TRUE(p->Alive());
}

TEST(GaitMainTest, SecondSenderIgnoredWhileTheFirstHoldsTheLock) {
  Bus b;
  const auto p = Gait({});
  ASSERT_TRUE(StartStanding(b));
  int64_t seq_a = 0, seq_b = 0;
  Drive(b, "alice", &seq_a, 5, 0);
  b.statuses.clear();
  for (int i = 0; i < 50; ++i) {
    b.Teleop("alice", ++seq_a, 0);
    b.Teleop("bob", ++seq_b, 0.04);
    b.Pump(20);
  }
  ASSERT_FALSE(b.statuses.empty());
  for (const auto& s : b.statuses) {
    EXPECT_FALSE(s.walking);
    EXPECT_EQ(Lifted(s), 0);
  }
  EXPECT_EQ(b.statuses.back().active_sender, "alice");
  EXPECT_GE(Rejects(b.statuses.back(), "teleop_other_sender"), 45);
  // Released, bob gets the lock and (after a neutral command) drives.
  b.Teleop("alice", ++seq_a, 0, 0, teleop_cmd_t::MODE_RELEASE);
  b.Pump(40);
  Drive(b, "bob", &seq_b, 3, 0);
  Drive(b, "bob", &seq_b, 30, 0.04);
  EXPECT_EQ(b.statuses.back().active_sender, "bob");
  EXPECT_TRUE(b.statuses.back().walking);
}

TEST(GaitMainTest, FloodOfBadMessagesLeavesItRunningCountingAndSafe) {
  Bus b;
  const auto p = Gait({});
  ASSERT_TRUE(StartStanding(b));
  int64_t seq = 0;
  Drive(b, "pilot", &seq, 5, 0);
  b.cmds.clear();
  teleop_cmd_t good{};
  good.sender = "pilot";
  good.walk_m[0] = 0.04;
  std::vector<uint8_t> enc(good.getEncodedSize());
  good.encode(enc.data(), 0, enc.size());
  joint_state_t wrong_type{};
  std::vector<uint8_t> wt(wrong_type.getEncodedSize());
  wrong_type.encode(wt.data(), 0, wt.size());
  uint32_t rng = 12345;
  auto next = [&] { return rng = rng * 1664525u + 1013904223u; };
  for (int round = 0; round < 60; ++round) {
    b.Teleop("pilot", ++seq, 0.04);  // the real driver keeps walking meanwhile
    for (int k = 0; k < 10; ++k) {
      // garbage of random length
      std::vector<uint8_t> g(next() % 200);
      for (auto& c : g) c = next() & 0xff;
      b.lcm->publish(channels::kTeleop, g.data(), g.size());
      b.lcm->publish(channels::kJointState, g.data(), g.size());
      b.lcm->publish(channels::kImu, g.data(), g.size());
      // truncated teleop, wrong type on the teleop channel
      b.lcm->publish(channels::kTeleop, enc.data(), next() % enc.size());
      b.lcm->publish(channels::kTeleop, wt.data(), wt.size());
    }
    // NaN and infinite values
    teleop_cmd_t nan{};
    nan.sender = "pilot";
    nan.seq = ++seq;
    nan.walk_m[0] = NAN;
    nan.body_angular_rate[2] = INFINITY;
    b.lcm->publish(channels::kTeleop, &nan);
    joint_state_t s{};
    s.source = joint_state_t::SOURCE_HARDWARE;
    s.seq = 1000 + round;
    for (auto& v : s.valid) v = 1;  // a NaN in a joint read this cycle
    s.position[3] = NAN;
    b.lcm->publish(channels::kJointState, &s);
    b.Pump(20);
  }
  b.Pump(100);
  EXPECT_TRUE(p->Alive());
  ASSERT_FALSE(b.statuses.empty());
  const gait_status_t& st = b.statuses.back();
  // UDP drops some of a flood this dense (the socket buffer overflows), so the counts are
  // lower bounds well below what was sent: 1800 garbage/truncated/wrong-type teleop
  // messages, 600 garbage joint states and IMU messages, 60 NaN teleop and joint states.
  EXPECT_GT(Rejects(st, "teleop_malformed"), 100);
  EXPECT_GT(Rejects(st, "teleop_non_finite"), 5);
  EXPECT_GT(Rejects(st, "joint_state_malformed") + Rejects(st, "joint_state_trailing_bytes"), 100);
  EXPECT_GT(Rejects(st, "joint_state_non_finite"), 5);
  EXPECT_GT(Rejects(st, "imu_malformed") + Rejects(st, "imu_trailing_bytes"), 100);
  ASSERT_GT(b.cmds.size(), 30u);
  for (const auto& c : b.cmds) ExpectSafe(c);
  // Still obeying the real driver: walking.
  EXPECT_TRUE(st.walking);
}

// One lockstep run acting as the simulator: teleop for tick n, then the state for tick n,
// then wait for the joint command answering it. Returns the encoded commands.
std::vector<std::vector<uint8_t>> LockstepRun(int ticks) {
  Bus b;
  const auto p = Gait({"--lockstep", "--controller-id", "c0ffee"});
  // Tick 0 (no teleop yet): repeat the state until the controller is up and answers.
  const bool up = b.PumpUntil(
      [&] {
        b.State(1, 0, joint_state_t::SOURCE_SIM, Robot().home_rad);
        b.Pump(20);
        return !b.cmds.empty();
      },
      5000);
  EXPECT_TRUE(up);
  if (!up) return {};
  int64_t seq = 0;
  for (int n = 1; n < ticks; ++n) {
    const double vx = n < 5 ? 0 : (n < 150 ? 0.04 : -0.02);
    const double vy = (n / 40) % 2 ? 0.01 : 0;
    b.Teleop("sim-test", ++seq, vx, vy);
    b.State(n + 1, n, joint_state_t::SOURCE_SIM, Robot().home_rad);
    const bool answered = b.PumpUntil([&] { return b.cmds.back().state_tick == n; }, 2000);
    EXPECT_TRUE(answered) << "tick " << n;
    if (!answered) break;
  }
  EXPECT_GT(b.statuses.size(), 0u);
  if (!b.statuses.empty()) {
    EXPECT_EQ(Lifted(b.statuses.back()), 2);  // it walked
  }
  EXPECT_EQ(static_cast<int>(b.cmds.size()), ticks);
  for (size_t i = 0; i < b.cmds.size(); ++i) {
    EXPECT_EQ(b.cmds[i].state_tick, static_cast<int64_t>(i));
    EXPECT_EQ(b.cmds[i].utime, static_cast<int64_t>(i) * 20000);
  }
  return b.cmd_bytes;
}

TEST(GaitMainTest, LockstepRunsAreByteIdentical) {
  const auto a = LockstepRun(300);
  const auto b = LockstepRun(300);
  ASSERT_EQ(a.size(), 300u);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i)
    ASSERT_EQ(a[i], b[i]) << "joint command " << i << " differs";
}

}  // namespace
}  // namespace hexapod
