// Tests sim_ode/main.cpp end to end over real udpm, inside the test's private network
// namespace: the lockstep exchange with a stand-in controller, the timeout when the
// controller is silent, stale answers, bit-identical runs, the --summary JSON, and the
// settings it publishes (the terrain's hash).

#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bus/channels.h"
#include "bus/lcm_shell.h"
#include "hexapod/gait_status_t.hpp"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/sim_settings_t.hpp"
#include "hexapod/sim_truth_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"
#include "robot_model/description.h"
#include "tests/support/child_process.h"

extern char** environ;

namespace {

const char* kUrl = "udpm://239.255.76.67:7667?ttl=0";

using hexapod::test::ChildProcess;
const ChildProcess::Options kInheritOutput{.capture = false, .env = {}};

std::string Bin() { return std::string(HEXAPOD_BIN_DIR) + "/hexapod-sim"; }

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "/" + name + "_" + std::to_string(getpid()) + ".json";
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// A stand-in for the gait controller in lockstep: answers every joint state of tick n with
// the home pose plus a wiggle that depends on n only, state_tick = n, tick = 1000 + n.
struct Controller {
  // kTwoControllers: a second controller (another id) answers each state too, with a
  // different pose; the simulator must follow only the first it heard.
  enum class Mode { kAnswer, kSilent, kWrongTick, kTwoControllers };
  Mode mode = Mode::kAnswer;
  lcm::LCM* lcm = nullptr;
  std::vector<hexapod::joint_state_t> states;
  std::vector<std::vector<uint8_t>> truths;  // raw SIM_TRUTH bytes, in order
  std::vector<hexapod::sim_settings_t> settings;
  hexapod::RobotDescription robot = hexapod::LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);

  void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    hexapod::joint_state_t s;
    if (hexapod::bus::SafeDecode(rbuf, &s) != hexapod::bus::DecodeStatus::kOk) return;
    states.push_back(s);
    if (mode == Mode::kSilent) return;
    hexapod::joint_cmd_t cmd{};
    cmd.controller_id = 0x7e57;  // the simulator follows one non-zero controller id
    cmd.tick = 1000 + s.tick;
    cmd.utime = s.utime;
    cmd.period_s = 0.02;
    cmd.teleop_seq = -1;
    cmd.state_tick = mode == Mode::kWrongTick ? s.tick + 7 : s.tick;
    for (int i = 0; i < hexapod::kNumJoints; ++i)
      cmd.position[i] =
          robot.home_rad[i % 3] + 0.05 * std::sin(0.1 * static_cast<double>(s.tick) + i);
    cmd.torque_enable = true;
    lcm->publish(hexapod::channels::kJointCmd, &cmd);
    if (mode != Mode::kTwoControllers || s.tick == 0) return;  // the first holds the lock
    cmd.controller_id = 0x0dd;
    cmd.tick = 5000 + s.tick;
    for (int i = 0; i < hexapod::kNumJoints; ++i) cmd.position[i] = robot.home_rad[i % 3];
    lcm->publish(hexapod::channels::kJointCmd, &cmd);
  }
  void OnSettings(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    hexapod::sim_settings_t s;
    if (hexapod::bus::SafeDecode(rbuf, &s) == hexapod::bus::DecodeStatus::kOk)
      settings.push_back(s);
  }
  void OnTruth(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    const auto* p = static_cast<const uint8_t*>(rbuf->data);
    truths.emplace_back(p, p + rbuf->data_size);
  }
};

// Runs hexapod-sim with `args` against a controller in `mode` until the sim exits.
nlohmann::json RunSim(Controller& c, std::vector<std::string> args, const std::string& summary) {
  std::unique_ptr<lcm::LCM> lcm(hexapod::bus::OpenLcm(kUrl));
  c.lcm = lcm.get();
  lcm->subscribe(hexapod::channels::kJointState, &Controller::OnState, &c);
  lcm->subscribe(hexapod::channels::kSimTruth, &Controller::OnTruth, &c);
  lcm->subscribe(hexapod::channels::kSimSettings, &Controller::OnSettings, &c);
  args.insert(args.begin(), {Bin(), "--lcm-url", kUrl, "--quiet", "--summary", summary});
  ChildProcess sim(args, kInheritOutput);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (sim.Alive() && std::chrono::steady_clock::now() < deadline)
    hexapod::bus::HandleFor(*lcm, 10);
  // Drain what is still in flight.
  while (hexapod::bus::HandleFor(*lcm, 50)) {
  }
  EXPECT_EQ(sim.Wait(60), 0);
  return ReadJson(summary);
}

TEST(SimLockstepTest, ExchangesOnePeriodPerCommand) {
  Controller c;
  const std::string summary = TempPath("lockstep");
  const nlohmann::json s = RunSim(c, {"--lockstep", "--duration", "1.0"}, summary);
  EXPECT_EQ(s["commands"]["lockstep_timeouts"], 0);
  EXPECT_EQ(s["commands"]["applied"], 50);
  EXPECT_DOUBLE_EQ(s["sim_time_s"].get<double>(), 1.0);
  ASSERT_EQ(c.states.size(), 51u);  // ticks 0..50
  for (size_t n = 0; n < c.states.size(); ++n) {
    const auto& st = c.states[n];
    EXPECT_EQ(st.tick, static_cast<int64_t>(n));
    EXPECT_EQ(st.utime, static_cast<int64_t>(n) * 20000);
    EXPECT_EQ(st.source, hexapod::joint_state_t::SOURCE_SIM);
    EXPECT_EQ(st.seq, static_cast<int64_t>(n));
    // The state of tick n ends the period that ran the answer to tick n-1.
    EXPECT_EQ(st.cmd_tick, n == 0 ? -1 : 1000 + static_cast<int64_t>(n) - 1);
  }
  for (const char* key :
       {"sim_time_s", "wall_time_s", "real_time_factor", "distance_m", "max_tilt_rad"})
    EXPECT_TRUE(s.contains(key)) << key;
}

TEST(SimLockstepTest, SilentControllerTimesOutAndTheSimGoesOn) {
  Controller c;
  c.mode = Controller::Mode::kSilent;
  const nlohmann::json s = RunSim(
      c, {"--lockstep", "--duration", "0.2", "--lockstep-timeout", "0.05"}, TempPath("silent"));
  EXPECT_EQ(s["commands"]["lockstep_timeouts"], 10);
  EXPECT_EQ(s["commands"]["applied"], 0);
  EXPECT_DOUBLE_EQ(s["sim_time_s"].get<double>(), 0.2);
  ASSERT_FALSE(c.states.empty());
  EXPECT_EQ(c.states.back().cmd_tick, -1);  // holding the start pose
}

TEST(SimLockstepTest, AnswersForAnotherTickAreStale) {
  Controller c;
  c.mode = Controller::Mode::kWrongTick;
  const nlohmann::json s = RunSim(
      c, {"--lockstep", "--duration", "0.1", "--lockstep-timeout", "0.05"}, TempPath("stale"));
  EXPECT_EQ(s["commands"]["applied"], 0);
  EXPECT_EQ(s["commands"]["lockstep_timeouts"], 5);
  EXPECT_GE(s["commands"]["stale"].get<int>(), 5);
}

TEST(SimLockstepTest, FollowsOneControllerAndCountsTheOther) {
  Controller c;
  c.mode = Controller::Mode::kTwoControllers;
  const nlohmann::json s = RunSim(c, {"--lockstep", "--duration", "1.0"}, TempPath("two"));
  EXPECT_EQ(s["commands"]["applied"], 50);
  EXPECT_EQ(s["commands"]["lockstep_timeouts"], 0);
  // Most of its 50 answers (the last ones may come after the end).
  EXPECT_GE(s["commands_refused"]["other_controller"].get<int>(), 45) << s.dump();
  EXPECT_EQ(s["commands"]["controller_takeovers"], 0) << s.dump();
  ASSERT_EQ(c.states.size(), 51u);
  for (size_t n = 1; n < c.states.size(); ++n)  // never the other's ticks
    EXPECT_EQ(c.states[n].cmd_tick, 1000 + static_cast<int64_t>(n) - 1);
}

TEST(SimLockstepTest, TwoRunsPublishBitIdenticalTruth) {
  Controller a, b;
  RunSim(a, {"--lockstep", "--duration", "1.0"}, TempPath("run_a"));
  RunSim(b, {"--lockstep", "--duration", "1.0"}, TempPath("run_b"));
  ASSERT_EQ(a.truths.size(), 51u);
  ASSERT_EQ(a.truths.size(), b.truths.size());
  for (size_t i = 0; i < a.truths.size(); ++i)
    EXPECT_EQ(a.truths[i], b.truths[i]) << "message " << i;
}

TEST(SimLockstepTest, FreeRunningAtFullSpeedStopsAfterTheDuration) {
  Controller c;
  c.mode = Controller::Mode::kSilent;
  const nlohmann::json s = RunSim(c, {"--speed", "0", "--duration", "0.5"}, TempPath("free"));
  EXPECT_DOUBLE_EQ(s["sim_time_s"].get<double>(), 0.5);
  EXPECT_GT(s["real_time_factor"].get<double>(), 0.0);
  EXPECT_LT(s["max_tilt_rad"].get<double>(), 1e-3);
  EXPECT_LT(s["distance_m"].get<double>(), 1e-3);
}

TEST(SimLockstepTest, PublishesItsSettingsWithTheTerrainHash) {
  // At start and once a second of sim time: the terrain file and the hash of its bytes (the
  // hash of gait_config_t's description_hash), the sim config, the seed.
  const std::string terrain = std::string(HEXAPOD_SOURCE_DIR) + "/missions/terrain/step.toml";
  Controller c;
  c.mode = Controller::Mode::kSilent;
  RunSim(c, {"--speed", "0", "--duration", "2.5", "--terrain", terrain, "--seed", "9"},
         TempPath("settings"));
  ASSERT_EQ(c.settings.size(), 3u);  // ticks 0, 50, 100
  for (size_t i = 0; i < c.settings.size(); ++i) {
    const hexapod::sim_settings_t& s = c.settings[i];
    EXPECT_EQ(s.seq, static_cast<int64_t>(i));
    EXPECT_EQ(s.tick, 50 * static_cast<int64_t>(i));
    EXPECT_EQ(s.terrain_path, terrain);
    EXPECT_EQ(s.terrain_hash, hexapod::FileHash(terrain));
    EXPECT_NE(s.terrain_hash, 0);
    EXPECT_EQ(s.sim_config_hash, hexapod::FileHash(s.sim_config_path));
    EXPECT_EQ(s.seed, 9);
  }
  // Without --terrain: no path, hash 0.
  Controller flat;
  flat.mode = Controller::Mode::kSilent;
  RunSim(flat, {"--speed", "0", "--duration", "0.1"}, TempPath("settings_flat"));
  ASSERT_EQ(flat.settings.size(), 1u);
  EXPECT_EQ(flat.settings[0].terrain_path, "");
  EXPECT_EQ(flat.settings[0].terrain_hash, 0);
}

// The real pair: hexapod-gait --lockstep answers hexapod-sim --lockstep, and this test plays
// teleop (one command per simulator tick, as teleop --sim-clock does): stand, then walk
// forward with V = 0.04 m for 10 gait cycles (30 swings, counted on HEXAPOD_GAIT_STATUS: a
// swing lasts k_max + 1 ticks plus its touch-down wait). The body must travel 1.5 V per gait
// cycle (within 15%: which tick a teleop message reaches the controller in is up to the bus),
// with no lockstep timeouts.
struct Pilot {
  lcm::LCM* lcm = nullptr;
  int64_t seq = 0;
  int64_t walk_from = 10;
  int swings = 0, target_swings = 30;
  int32_t last_phase = -1;
  int64_t last_tick = -1;
  void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    hexapod::joint_state_t s;
    if (hexapod::bus::SafeDecode(rbuf, &s) != hexapod::bus::DecodeStatus::kOk ||
        s.tick == last_tick)
      return;
    last_tick = s.tick;
    hexapod::teleop_cmd_t t{};
    t.utime = s.utime;
    t.seq = ++seq;
    t.sender = "sim-lockstep-test";
    t.walk_m[0] = (s.tick >= walk_from && swings < target_swings) ? 0.04 : 0.0;
    t.mode_request = hexapod::teleop_cmd_t::MODE_NONE;
    lcm->publish(hexapod::channels::kTeleop, &t);
  }
  void OnStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    hexapod::gait_status_t g;
    if (hexapod::bus::SafeDecode(rbuf, &g) != hexapod::bus::DecodeStatus::kOk) return;
    if (last_phase >= 0 && g.phase != last_phase) ++swings;  // a swing ended
    last_phase = g.phase;
  }
};

TEST(SimLockstepTest, WalksWithTheRealGaitControllerInLockstep) {
  std::unique_ptr<lcm::LCM> lcm(hexapod::bus::OpenLcm(kUrl));
  Pilot pilot;
  pilot.lcm = lcm.get();
  lcm->subscribe(hexapod::channels::kJointState, &Pilot::OnState, &pilot);
  lcm->subscribe(hexapod::channels::kGaitStatus, &Pilot::OnStatus, &pilot);
  ChildProcess gait(
      {std::string(HEXAPOD_BIN_DIR) + "/hexapod-gait", "--lcm-url", kUrl, "--lockstep"},
      kInheritOutput);
  // Let the controller subscribe before the simulator publishes its first state.
  for (int i = 0; i < 30; ++i) hexapod::bus::HandleFor(*lcm, 10);
  const std::string summary = TempPath("gait");
  ChildProcess sim(
      {Bin(), "--lcm-url", kUrl, "--quiet", "--lockstep", "--duration", "12", "--summary", summary},
      kInheritOutput);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (sim.Alive() && std::chrono::steady_clock::now() < deadline)
    hexapod::bus::HandleFor(*lcm, 10);
  ASSERT_EQ(sim.Wait(60), 0);
  const nlohmann::json s = ReadJson(summary);
  const double dx = s["displacement_m"][0].get<double>(), dy = s["displacement_m"][1].get<double>();
  // The neutral command may reach the controller a tick after the 30th swing ended, in time
  // for one more swing to have begun: each swing is a third of a cycle.
  const double expected = pilot.swings / 3.0 * 1.5 * 0.04;
  std::printf(
      "lockstep with hexapod-gait: %d swings, displacement %.4f %.4f m (expected %.4f), timeouts "
      "%d, stale %d\n",
      pilot.swings, dx, dy, expected, s["commands"]["lockstep_timeouts"].get<int>(),
      s["commands"]["stale"].get<int>());
  EXPECT_GE(pilot.swings, pilot.target_swings);  // all walked, and stopped
  EXPECT_LE(pilot.swings, pilot.target_swings + 1);
  EXPECT_NEAR(dx, expected, 0.15 * expected);
  EXPECT_LT(std::abs(dy), 0.05 * expected);
  EXPECT_EQ(s["commands"]["lockstep_timeouts"], 0);
  EXPECT_EQ(s["commands"]["applied"], 600);
  EXPECT_EQ(s["commands"]["rejected_non_finite"], 0);
  EXPECT_EQ(s["commands"]["rejected_outside_limits"], 0);
}

TEST(SimLockstepTest, BadFlagsAndConfigFailClearly) {
  EXPECT_NE(hexapod::test::Run({Bin(), "--speed", "-1"}, 30).status, 0);
  EXPECT_NE(hexapod::test::Run({Bin(), "--start", "sideways"}, 30).status, 0);
  EXPECT_EQ(hexapod::test::Run({Bin(), "--config", "/nonexistent.toml"}, 30).status, 2);
  // A bad terrain file names the file, the key and the value, and exits 2.
  const std::string bad = ::testing::TempDir() + "/bad_terrain_" + std::to_string(getpid());
  std::ofstream(bad) << "[rough]\namplitude = nan\ncell = 0.05\nx_range = [0, 1]\n";
  const hexapod::test::RunResult r = hexapod::test::Run({Bin(), "--terrain", bad}, 30);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(bad + ": key 'rough.amplitude': must be finite, got nan"), std::string::npos)
      << r.err;
  EXPECT_EQ(hexapod::test::Run({Bin(), "--terrain", "/nonexistent.toml"}, 30).status, 2);
  EXPECT_EQ(hexapod::test::Run({Bin(), "--help"}, 30).status, 0);
}

}  // namespace
