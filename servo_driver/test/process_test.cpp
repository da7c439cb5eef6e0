// Tests the two executables as real processes (servo_driver/main.cpp and
// emulator/main.cpp), inside a private network namespace: hexapod-servo-emu on a pty,
// hexapod-servo on its symlink, this test as the gait controller on LCM. Also the command
// line: a bad flag or a bad calibration file gives a clear error and a non-zero exit.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "bus/channels.h"
#include "bus/lcm_shell.h"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/servo_status_t.hpp"
#include "servo_driver/calibration.h"
#include "tests/support/child_process.h"

extern char** environ;

namespace hexapod::servo {
namespace {

const std::string kBin = HEXAPOD_BIN_DIR;

using hexapod::test::ChildProcess;

// A command of the home pose from one controller (the gate follows one non-zero id), tick 0.
hexapod::joint_cmd_t HomeCommand(const RobotDescription& robot) {
  hexapod::joint_cmd_t cmd{};
  for (int j = 0; j < kNumJoints; ++j) cmd.position[j] = robot.home_rad[j % kJointsPerLeg];
  cmd.torque_enable = true;
  cmd.teleop_seq = -1;
  cmd.state_tick = -1;
  cmd.period_s = 0.02;
  cmd.controller_id = 0x5e570;
  return cmd;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The output of a bad invocation: its exit status and what it said on stdout and stderr.
int RunCommand(const std::vector<std::string>& args, std::string* output) {
  const hexapod::test::RunResult r = hexapod::test::Run(args, 20);
  *output = r.all();
  return r.status;
}

class Listener {
 public:
  void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    hexapod::joint_state_t m;
    if (bus::SafeDecode(rbuf, &m) != bus::DecodeStatus::kOk) return;
    std::lock_guard<std::mutex> lock(mu);
    state = m;
    ++states;
    bool none_valid = true;
    for (int j = 0; j < 18; ++j)
      none_valid = none_valid && !m.valid[j] && std::isnan(m.position[j]);
    if (none_valid) saw_all_invalid = true;
  }
  void OnStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    hexapod::servo_status_t m;
    if (bus::SafeDecode(rbuf, &m) != bus::DecodeStatus::kOk) return;
    std::lock_guard<std::mutex> lock(mu);
    status = m;
    ++statuses;
    if (!m.port_open) saw_port_closed = true;
  }
  std::mutex mu;
  hexapod::joint_state_t state{};
  hexapod::servo_status_t status{};
  int states = 0, statuses = 0;
  bool saw_port_closed = false;
  bool saw_all_invalid = false;  // a joint state with every joint invalid and NaN
};

class ProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() / ("hexapod_servo_pt_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  // Waits up to 2 s for the emulator's pty link, Path("bus").
  bool WaitForLink() const {
    for (int i = 0; i < 200 && !std::filesystem::exists(Path("bus")); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return std::filesystem::exists(Path("bus"));
  }
  std::filesystem::path dir_;
};

TEST_F(ProcessTest, DriverAndEmulatorOverAPtyAndLcm) {
  // Unloaded (a robot on the bench): the servos then reach their goals to the tick.
  ChildProcess emu({kBin + "/hexapod-servo-emu", "--link", Path("bus"), "--control", Path("ctl"),
                    "--state-file", Path("state.json"), "--spread", "30", "--load", "none"});
  ASSERT_TRUE(emu.started());
  ASSERT_TRUE(WaitForLink()) << emu.Stderr();
  ChildProcess drv({kBin + "/hexapod-servo", "--port", Path("bus"), "--ramp-time", "0.3",
                    "--retry-interval", "0.1", "--reply-margin-us", "20000"});
  ASSERT_TRUE(drv.started());

  lcm::LCM lcm;
  ASSERT_TRUE(lcm.good());
  Listener listener;
  lcm.subscribe(channels::kJointState, &Listener::OnState, &listener);
  lcm.subscribe(channels::kServoStatus, &Listener::OnStatus, &listener);

  const RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  const Calibration cal = LoadCalibration(DefaultCalibrationPath(), robot);
  hexapod::joint_cmd_t cmd = HomeCommand(robot);
  cmd.position[0] = 0.2;
  // Publishes commands at 50 Hz for `seconds` (or just listens when `send` is false).
  auto drive = [&](double seconds, bool send) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      if (send) {
        ++cmd.tick;
        cmd.utime = bus::WallTimeMicros();
        lcm.publish(channels::kJointCmd, &cmd);
      }
      bus::HandleFor(lcm, 20);
    }
  };
  auto state_of = [&](const std::string& want, double seconds, bool send) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      drive(0.05, send);
      std::lock_guard<std::mutex> lock(listener.mu);
      if (listener.status.state == want) return true;
    }
    return false;
  };

  ASSERT_TRUE(state_of("tracking", 5.0, true)) << drv.Stderr();
  drive(0.5, true);
  {
    std::lock_guard<std::mutex> lock(listener.mu);
    EXPECT_EQ(listener.state.source, hexapod::joint_state_t::SOURCE_HARDWARE);
    for (int j = 0; j < kNumJoints; ++j) {
      EXPECT_TRUE(listener.state.valid[j]) << j;
      EXPECT_NEAR(listener.state.position[j], cmd.position[j], 1.0 / cal.joints[j].ticks_per_rad)
          << j;
    }
    EXPECT_GT(listener.state.cmd_tick, 0);
    EXPECT_TRUE(listener.status.torque_enabled);
    EXPECT_EQ(listener.status.num_servos, 18);
    EXPECT_GT(listener.status.commands_received, 0);
  }
  const auto state = nlohmann::json::parse(ReadFile(Path("state.json")));
  for (const auto& s : state["servos"]) {
    const int j = cal.JointOfId(s["id"].get<int>());
    EXPECT_EQ(s["goal_position"].get<int64_t>(), cal.joints[j].RadToTicks(cmd.position[j]));
  }

  // Unplug and replug through the control FIFO.
  { std::ofstream(Path("ctl")) << "unplug\n"; }
  drive(0.6, true);
  { std::ofstream(Path("ctl")) << "replug\n"; }
  EXPECT_TRUE(state_of("tracking", 5.0, true)) << drv.Stderr();
  {
    std::lock_guard<std::mutex> lock(listener.mu);
    EXPECT_TRUE(listener.saw_port_closed);
    EXPECT_TRUE(listener.saw_all_invalid);
    EXPECT_GE(listener.status.port_errors, 1);
  }

  // Commands stop: hold.
  EXPECT_TRUE(state_of("holding", 2.0, false)) << drv.Stderr();

  EXPECT_EQ(drv.Stop(SIGTERM), 0) << drv.Stderr();
  EXPECT_EQ(emu.Stop(SIGTERM), 0) << emu.Stderr();
  const std::string log = drv.Stderr();
  EXPECT_NE(log.find("port lost"), std::string::npos) << log;
}

TEST_F(ProcessTest, TheDriverAppliesACommandAsItArrives) {
  // Each command is sent 1 ms after one of the driver's states. On a free-running 100 Hz
  // timer the driver would apply it at its next cycle, about 9 ms later; it starts a cycle
  // for it at once instead (cycle_schedule.h). The hardware state dates the application:
  // utime (when it was sampled) - sample_offset_us.
  ChildProcess emu({kBin + "/hexapod-servo-emu", "--link", Path("bus"), "--load", "none"});
  ASSERT_TRUE(emu.started());
  ASSERT_TRUE(WaitForLink()) << emu.Stderr();
  // Long reply margins and faults only reported: a starved emulator must not stop the driver
  // writing (this test is about when it writes).
  ChildProcess drv({kBin + "/hexapod-servo", "--port", Path("bus"), "--ramp-time", "0.1",
                    "--reply-margin-us", "20000", "--fault-action", "report"});
  ASSERT_TRUE(drv.started());

  struct Applied {
    int states = 0;
    std::map<int64_t, int64_t> applied_us;  // cmd_tick -> first utime - sample_offset_us
    void On(const lcm::ReceiveBuffer* rbuf, const std::string&) {
      hexapod::joint_state_t m;
      if (bus::SafeDecode(rbuf, &m) != bus::DecodeStatus::kOk) return;
      ++states;
      if (m.cmd_tick >= 0 && m.sample_offset_us >= 0) {
        applied_us.emplace(m.cmd_tick, m.utime - m.sample_offset_us);
      }
    }
  } seen;
  lcm::LCM lcm;
  ASSERT_TRUE(lcm.good());
  lcm.subscribe(channels::kJointState, &Applied::On, &seen);

  hexapod::joint_cmd_t cmd = HomeCommand(LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG));
  std::map<int64_t, int64_t> sent_us;
  for (int k = 0; k < 200; ++k) {
    // Wait for the driver's next state, then 1 ms.
    const int before = seen.states;
    for (int i = 0; i < 100 && seen.states == before; ++i) bus::HandleFor(lcm, 5);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ++cmd.tick;
    cmd.utime = bus::WallTimeMicros();
    sent_us[cmd.tick] = cmd.utime;
    lcm.publish(channels::kJointCmd, &cmd);
    bus::HandleFor(lcm, 12);
  }
  std::vector<int64_t> delays;
  for (const auto& [tick, sent] : sent_us) {
    const auto it = seen.applied_us.find(tick);
    if (tick > 100 && it != seen.applied_us.end()) delays.push_back(it->second - sent);
  }
  ASSERT_GE(delays.size(), 50u) << drv.Stderr();
  std::sort(delays.begin(), delays.end());
  const int64_t median = delays[delays.size() / 2];
  std::printf("applied %lld us after sending (median of %zu)\n", static_cast<long long>(median),
              delays.size());
  EXPECT_LT(median, 4000) << "the driver waits for its timer";
  EXPECT_GT(median, -1000);
  EXPECT_EQ(drv.Stop(SIGTERM), 0) << drv.Stderr();
  EXPECT_EQ(emu.Stop(SIGTERM), 0) << emu.Stderr();
}

TEST_F(ProcessTest, EmulatorServosStartAtTheDescriptionsPose) {
  const RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  const Calibration cal = LoadCalibration(DefaultCalibrationPath(), robot);
  for (const std::string pose : {"home", "rest"}) {
    std::string out;
    ASSERT_EQ(RunCommand({kBin + "/hexapod-servo-emu", "--link", Path("bus"), "--state-file",
                          Path("state.json"), "--start-pose", pose, "--load", "dynamic",
                          "--duration", "0.3"},
                         &out),
              0)
        << out;
    const auto state = nlohmann::json::parse(ReadFile(Path("state.json")));
    const auto& rad = pose == "home" ? robot.home_rad : robot.rest_rad;
    ASSERT_EQ(state["servos"].size(), 18u);
    for (const auto& s : state["servos"]) {
      const int joint = cal.JointOfId(s["id"].get<int>());
      ASSERT_GE(joint, 0);
      EXPECT_EQ(s["present_position"].get<int>(),
                cal.joints[joint].RadToTicks(rad[joint % kJointsPerLeg]))
          << pose << " " << joint;
    }
  }
}

TEST_F(ProcessTest, BadFlagsAndBadFilesExitNonZeroWithAClearMessage) {
  std::string out;
  EXPECT_NE(RunCommand({kBin + "/hexapod-servo"}, &out), 0);
  EXPECT_NE(out.find("--port is required"), std::string::npos) << out;
  EXPECT_NE(
      RunCommand({kBin + "/hexapod-servo", "--port", "/dev/null", "--timeout-action", "run"}, &out),
      0);
  EXPECT_NE(out.find("--timeout-action"), std::string::npos) << out;
  EXPECT_NE(RunCommand({kBin + "/hexapod-servo", "--port", "/dev/null", "--baud", "250000"}, &out),
            0);
  EXPECT_NE(out.find("unsupported baud rate"), std::string::npos) << out;
  EXPECT_NE(RunCommand({kBin + "/hexapod-servo", "--port", "/dev/null", "--rate", "0.5"}, &out), 0);
  EXPECT_NE(out.find("at least 1 Hz"), std::string::npos) << out;
  std::string text = ReadFile(DefaultCalibrationPath());
  text.replace(text.find("id = 4\n"), 7, "id = 400\n");
  { std::ofstream(Path("bad.toml")) << text; }
  EXPECT_EQ(RunCommand(
                {kBin + "/hexapod-servo", "--port", "/dev/null", "--calibration", Path("bad.toml")},
                &out),
            2);
  EXPECT_NE(out.find("leg2.hip.id"), std::string::npos) << out;
  EXPECT_NE(RunCommand({kBin + "/hexapod-servo-emu", "--ids", "1-300"}, &out), 0);
  // The emulator's load and start pose: a value it does not know, or a start pose given with
  // the start ticks it replaces, is refused, naming the flag.
  for (const std::vector<std::string>& bad :
       std::vector<std::vector<std::string>>{{"--load", "wobbly"},
                                             {"--start-pose", "sitting"},
                                             {"--start-pose", "home", "--start-ticks", "100"},
                                             {"--start-pose", "rest", "--spread", "10"}}) {
    std::vector<std::string> argv = {kBin + "/hexapod-servo-emu", "--duration", "0.1"};
    argv.insert(argv.end(), bad.begin(), bad.end());
    EXPECT_NE(RunCommand(argv, &out), 0) << bad[0] << " " << bad[1];
    EXPECT_NE(out.find(bad[0]), std::string::npos) << out;
  }
  EXPECT_EQ(RunCommand({kBin + "/hexapod-servo", "--help"}, &out), 0);
  EXPECT_NE(out.find("--fault-action"), std::string::npos);
}

}  // namespace
}  // namespace hexapod::servo
