// Tests teleop/main.cpp end to end: the real hexapod-teleop binary, over real udpm inside a
// private network namespace (tools/netns-run), driven by SDL virtual gamepads (the whole SDL
// path: GameController mapping, dead zones, hot-plug), by command scripts (wall and sim
// clock), and through a pseudo-terminal in keyboard mode. Every check reads what the process
// published on HEXAPOD_TELEOP / HEXAPOD_GAMEPAD.

#include <SDL.h>
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bus/channels.h"
#include "bus/lcm_shell.h"
#include "hexapod/gait_status_t.hpp"
#include "hexapod/gamepad_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"
#include "teleop/command_script.h"
#include "teleop/mapping.h"
#include "teleop/test/teleop_harness.h"

extern char** environ;

namespace hexapod::teleop {
namespace {

using ::testing::HasSubstr;

constexpr double kPeriod = 0.02;  // the default 50 Hz
// How late a wake-up may be on this shared 2-core machine (a build running beside the test
// delays the process by a few ms; half a period still tells a heartbeat from a missing one).
constexpr double kLateWakeup = 0.01;

// Runs the binary to completion and returns {exit code, stdout + stderr}.
std::pair<int, std::string> RunToEnd(std::vector<std::string> args, const std::string& tag) {
  Process p(std::move(args), tag);
  const int rc = p.Wait(20);
  return {rc, p.Stdout() + p.Stderr()};
}

std::vector<Received<teleop_cmd_t>> WithoutGoodbye(std::vector<Received<teleop_cmd_t>> all) {
  return WithoutGoodbyeCopy(std::move(all));
}

void ExpectSequenceOk(const std::vector<Received<teleop_cmd_t>>& all) {
  for (size_t i = 1; i < all.size(); ++i) {
    ASSERT_EQ(all[i].msg.seq, all[i - 1].msg.seq + 1) << "lost or reordered at " << i;
  }
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all.front().msg.seq, 0);
}

// What the process computes from SDL's reading of a virtual stick value v (exactly: SDL
// hands back the Sint16 we set, teleop divides by 32767).
double Quantized(double v) { return std::lround(v * 32767.0) / 32767.0; }

class TeleopProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    setenv("SDL_AUDIODRIVER", "dummy", 1);
  }
  std::string Sender() const {
    return std::string("test-") + ::testing::UnitTest::GetInstance()->current_test_info()->name();
  }
};

// ---------------------------------------------------------------------------------------
// Virtual gamepad: dead zones and linear maps through the whole SDL path.

TEST_F(TeleopProcessTest, VirtualGamepadDeadZonesLinearMapsAndFullScale) {
  // Each value is held kHold; body rates ramp in 0.2 s, and the settled value is read in
  // [t + 0.3, t + 0.38): 0.1 s of slack after the ramp, 20 ms clear of the next change.
  constexpr double kHold = 0.4;
  const std::vector<std::string> axes = {
      "lefty=-0.20",
      "lefty=-0.24",
      "lefty=-0.26",
      "lefty=-0.30",
      "lefty=-0.50",
      "lefty=-1.0",
      "leftx=-0.7072 lefty=-0.7072",  // the corner, r >= 1: full stride, forward-left
      "leftx=0 lefty=0 rightx=0.14",  // rotation dead zone 0.15
      "rightx=0.16",
      "rightx=0.5",
      "rightx=1.0",
      "rightx=0 righty=-1.0",
      "righty=0 lefttrigger=0.05",  // trigger dead zone 0.10
      "lefttrigger=0.2",
      "lefttrigger=1.0",
      "lefttrigger=0 righttrigger=1.0",
      "righttrigger=0"};
  struct Hold {
    double t;
    std::string axes;
  };
  std::vector<Hold> holds;
  std::string file = "0 attach name=Dead Zone Pad\n";
  for (size_t i = 0; i < axes.size(); ++i) {
    holds.push_back({0.3 + kHold * i, axes[i]});
    file += std::to_string(holds.back().t) + " axis " + axes[i] + "\n";
  }
  file += std::to_string(holds.back().t + kHold) + " end\n";
  const std::string path = WriteFile("deadzones.txt", file);

  Bus bus(Sender());
  Process p({"--virtual-gamepad", path, "--sender", Sender()}, "deadzones");
  ASSERT_EQ(p.Wait(15), 0) << p.Stderr();
  bus.Settle();
  const auto all = bus.Teleop();
  ExpectSequenceOk(all);

  const double stride = 0.04, walk_dz = 0.25, body_dz = 0.15, trig_dz = 0.10;
  auto settled = [&](size_t i) {
    const auto w = Window(all, holds[i].t + 0.3, holds[i].t + kHold - 0.02);
    EXPECT_GE(w.size(), 1u) << "hold " << i;
    for (const auto& m : w)
      EXPECT_TRUE(SameContent(m, w.front())) << "hold " << i << " not settled";
    return w.empty() ? teleop_cmd_t{} : w.back();
  };
  // Walking stick: neutral inside its dead zone ...
  EXPECT_EQ(settled(0).walk_m[0], 0.0);
  EXPECT_EQ(settled(1).walk_m[0], 0.0);
  // ... just past it: exactly the linear rescale of what SDL read, starting at zero ...
  const double r[] = {Quantized(0.26), Quantized(0.30), Quantized(0.50)};
  double v[3];
  for (int k = 0; k < 3; ++k) {
    v[k] = settled(2 + k).walk_m[0];
    // Bit-exact: the same operations, in the same order, as the mapping.
    EXPECT_EQ(v[k], stride * ((r[k] - walk_dz) / (1 - walk_dz))) << "r=" << r[k];
    EXPECT_EQ(settled(2 + k).walk_m[1], 0.0);
  }
  EXPECT_GT(v[0], 0.0);
  EXPECT_LT(v[0], 0.001);  // continuous: 0.01 past the threshold is a small step, not a jump
  // Linear: equal slopes, and the line through them meets zero at the threshold (1e-9: a few
  // ulps of the slope, far below the 1/32767 stick resolution).
  const double slope1 = (v[1] - v[0]) / (r[1] - r[0]), slope2 = (v[2] - v[1]) / (r[2] - r[1]);
  EXPECT_NEAR(slope1, stride / (1 - walk_dz), 1e-9);
  EXPECT_NEAR(slope2, stride / (1 - walk_dz), 1e-9);
  EXPECT_NEAR(v[0] - slope1 * (r[0] - walk_dz), 0.0, 1e-12);
  // ... full scale at full deflection, also at the corner (radial, not per axis).
  EXPECT_EQ(settled(5).walk_m[0], stride);
  const auto corner = settled(6);
  EXPECT_NEAR(std::hypot(corner.walk_m[0], corner.walk_m[1]), stride, 1e-15);
  EXPECT_NEAR(corner.walk_m[0], corner.walk_m[1], 1e-15);
  EXPECT_GT(corner.walk_m[1], 0.0);  // stick left = +y

  // Rotation stick, its own (smaller) dead zone; roll rate after the ramp.
  EXPECT_EQ(settled(7).body_angular_rate[0], 0.0);
  EXPECT_EQ(settled(7).walk_m[0], 0.0);
  EXPECT_EQ(settled(8).body_angular_rate[0], 0.25 * ((Quantized(0.16) - body_dz) / (1 - body_dz)));
  EXPECT_GT(settled(8).body_angular_rate[0], 0.0);
  EXPECT_EQ(settled(9).body_angular_rate[0], 0.25 * ((Quantized(0.5) - body_dz) / (1 - body_dz)));
  EXPECT_EQ(settled(10).body_angular_rate[0], 0.25);
  EXPECT_EQ(settled(11).body_angular_rate[0], 0.0);
  EXPECT_EQ(settled(11).body_angular_rate[1], 0.25);  // stick up = nose down = +pitch

  // Triggers: SDL maps the virtual trigger's full range onto 0..32767, so compare with the
  // 1/32767 resolution (x 0.5 rad/s / 0.9); full pull is exact.
  EXPECT_EQ(settled(12).yaw_rate, 0.0);
  EXPECT_NEAR(settled(13).yaw_rate, 0.5 * (0.2 - trig_dz) / (1 - trig_dz), 1e-4);
  EXPECT_EQ(settled(14).yaw_rate, 0.5);
  EXPECT_EQ(settled(15).yaw_rate, -0.5);
  EXPECT_EQ(settled(16).yaw_rate, 0.0);

  // The raw channel carries the values before any dead zone.
  const auto raw = bus.Gamepad();
  ASSERT_FALSE(raw.empty());
  bool saw_inside = false;
  for (const auto& g : raw) {
    EXPECT_EQ(g.msg.num_axes, 6);
    EXPECT_EQ(g.msg.num_buttons, 21);
    if (g.msg.connected &&
        std::abs(g.msg.axes[kAxisLeftY] - static_cast<float>(Quantized(-0.2))) < 1e-6f)
      saw_inside = true;
  }
  EXPECT_TRUE(saw_inside);
  EXPECT_EQ(raw.back().msg.device_name, "Dead Zone Pad");
}

// ---------------------------------------------------------------------------------------
// Virtual gamepad: every button of the README table.

TEST_F(TeleopProcessTest, VirtualGamepadButtonsDoWhatTheTableSays) {
  // Body buttons are held 0.4 s and then released for 0.4 s (ramp 0.2 s: 0.18 s of slack for
  // a loaded machine); the rest are short presses. Every check samples the last message
  // 20 ms before the next event.
  const std::string path = WriteFile("buttons.txt", R"(
0.0 attach name=Button Pad
0.2 press y
0.6 release y
1.0 press a
1.4 release a
1.8 press x
2.2 release x
2.6 press b
3.0 release b
3.4 press rightshoulder
3.5 release rightshoulder
3.7 press leftshoulder
3.8 release leftshoulder
3.9 press leftshoulder
4.0 release leftshoulder
4.2 press dpup
4.3 release dpup
4.5 press dpdown
4.6 release dpdown
4.8 press dpright
4.9 release dpright
5.1 press dpleft
5.2 release dpleft
5.4 press start
5.5 release start
5.8 press start
5.9 release start
6.2 press back
6.3 release back
6.5 axis lefty=-1
6.8 axis lefty=0
6.9 press start
8.1 release start
8.3 press start
8.4 release start
8.7 end
)");
  Bus bus(Sender());
  Process p({"--virtual-gamepad", path, "--sender", Sender()}, "buttons");
  ASSERT_EQ(p.Wait(20), 0) << p.Stderr();
  bus.Settle();
  const auto all = bus.Teleop();
  ExpectSequenceOk(all);
  auto at = [&](double t) {  // the last message published before script time t - 20 ms
    const auto w = Window(all, 0, t - 0.02);
    EXPECT_FALSE(w.empty());
    if (w.empty()) return teleop_cmd_t{};
    // A message from long before means the process was starved, not that it was wrong.
    EXPECT_GT(T_s(all, w.back()), t - 0.02 - kPeriod - kLateWakeup) << "no message near " << t;
    return w.back();
  };
  // Face buttons: body height and yaw, full rate once ramped, zero again after release.
  EXPECT_EQ(at(0.2).body_velocity[2], 0.0);
  EXPECT_EQ(at(0.6).body_velocity[2], 0.01);   // Y: up
  EXPECT_EQ(at(1.0).body_velocity[2], 0.0);    // released, ramped down within 0.2 s
  EXPECT_EQ(at(1.4).body_velocity[2], -0.01);  // A: down
  EXPECT_EQ(at(1.8).body_velocity[2], 0.0);
  EXPECT_EQ(at(2.2).body_angular_rate[2], 0.15);  // X: yaw left
  EXPECT_EQ(at(2.6).body_angular_rate[2], 0.0);
  EXPECT_EQ(at(3.0).body_angular_rate[2], -0.15);  // B: yaw right
  EXPECT_EQ(at(3.4).body_angular_rate[2], 0.0);
  // Smooth: no message ever changes a body rate by more than full scale x period / ramp
  // (plus one publish period of slack for a late wake-up).
  for (size_t i = 1; i < all.size(); ++i) {
    const double dt = T_s(all, all[i].msg) - T_s(all, all[i - 1].msg);
    EXPECT_LE(std::abs(all[i].msg.body_velocity[2] - all[i - 1].msg.body_velocity[2]),
              0.01 * (dt + kPeriod) / 0.2 + 1e-12);
  }
  // Bumpers: stride +/- 0.005 m per press; D-pad up/down: foot height +/- 0.0025 m.
  EXPECT_EQ(at(3.4).stride_m, 0.04);
  EXPECT_NEAR(at(3.7).stride_m, 0.045, 1e-15);
  EXPECT_NEAR(at(4.2).stride_m, 0.035, 1e-15);
  EXPECT_NEAR(at(4.5).foot_height_m, 0.02, 1e-15);
  EXPECT_NEAR(at(4.8).foot_height_m, 0.0175, 1e-15);
  // D-pad right/left: next/previous gait.
  EXPECT_EQ(at(4.8).gait_name, "");
  EXPECT_EQ(at(5.1).gait_name, "tripod");
  EXPECT_EQ(at(5.4).gait_name, "pair");
  // Start: stand / sit toggle.
  EXPECT_EQ(at(5.4).mode_request, teleop_cmd_t::MODE_NONE);
  EXPECT_EQ(at(5.8).mode_request, teleop_cmd_t::MODE_STAND);
  EXPECT_EQ(at(6.2).mode_request, teleop_cmd_t::MODE_SIT);
  // Back: e-stop, latched; the stick moves nothing while latched.
  EXPECT_EQ(at(6.5).mode_request, teleop_cmd_t::MODE_ESTOP);
  for (const auto& m : Window(all, 6.25, 6.85)) {
    EXPECT_EQ(m.mode_request, teleop_cmd_t::MODE_ESTOP);
    EXPECT_EQ(m.walk_m[0], 0.0);
  }
  // Start held 1 s while e-stopped: reset (at 7.9 s); then a press stands again.
  EXPECT_EQ(at(7.85).mode_request, teleop_cmd_t::MODE_ESTOP);
  EXPECT_EQ(at(8.3).mode_request, teleop_cmd_t::MODE_RESET);
  EXPECT_EQ(at(8.7).mode_request, teleop_cmd_t::MODE_STAND);
  // Leaving: a neutral command that gives up the driver lock.
  EXPECT_EQ(all.back().msg.mode_request, teleop_cmd_t::MODE_RELEASE);
}

// ---------------------------------------------------------------------------------------
// Virtual gamepad: hot-plug.

TEST_F(TeleopProcessTest, VirtualGamepadUnplugIsNeutralWithinOnePeriodAndReplugResumes) {
  const double detach_t = 1.0;
  const std::string path = WriteFile("hotplug.txt", R"(
0.0 attach name=Plug Pad A
0.3 axis lefty=-1 righty=-1
0.31 press y
1.0 detach
1.5 attach name=Plug Pad B
2.0 axis lefty=-0.5
2.5 end
)");
  Bus bus(Sender());
  Process p({"--virtual-gamepad", path, "--sender", Sender()}, "hotplug");
  ASSERT_EQ(p.Wait(15), 0) << p.Stderr();
  bus.Settle();
  const auto all = bus.Teleop();
  const auto raw = bus.Gamepad();
  ExpectSequenceOk(all);
  ASSERT_FALSE(raw.empty());

  // Walking at full stride, body pitching and rising, until the unplug.
  const auto before = Window(all, 0.6, detach_t);
  ASSERT_FALSE(before.empty());
  EXPECT_EQ(before.back().walk_m[0], 0.04);
  EXPECT_EQ(before.back().body_angular_rate[1], 0.25);
  EXPECT_EQ(before.back().body_velocity[2], 0.01);
  // The first neutral message after it: within one publish period, every motion field zero.
  const Received<teleop_cmd_t>* neutral = nullptr;
  for (const auto& r : all)
    if (T_s(all, r.msg) > 0.6 && r.msg.walk_m[0] == 0.0) {
      neutral = &r;
      break;
    }
  ASSERT_NE(neutral, nullptr);
  const double t_neutral = T_s(all, neutral->msg);
  EXPECT_GE(t_neutral, detach_t - 0.002);  // 2 ms: the two clocks' reading of "start"
  EXPECT_LE(t_neutral, detach_t + kPeriod) << "publisher time of the neutral command";
  EXPECT_LE(neutral->recv_s - all.front().recv_s, detach_t + kPeriod + 0.01) << "received too late";
  EXPECT_EQ(neutral->msg.yaw_rate, 0.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(neutral->msg.body_velocity[i], 0.0);
    EXPECT_EQ(neutral->msg.body_angular_rate[i], 0.0);
  }
  // HEXAPOD_GAMEPAD says connected=false at the same moment, all neutral.
  const Received<gamepad_t>* off = nullptr;
  for (const auto& g : raw)
    if (!g.msg.connected && T_s(raw, g.msg) > 0.5) {
      off = &g;
      break;
    }
  ASSERT_NE(off, nullptr);
  EXPECT_LE(T_s(raw, off->msg), detach_t + kPeriod);
  EXPECT_EQ(off->msg.device_name, "");
  for (float a : off->msg.axes) EXPECT_EQ(a, 0.0f);
  // While unplugged: neutral at the fixed rate (50 Hz: 25 in 0.5 s; 20..30 allows scheduling).
  const auto gap = Window(all, detach_t + kPeriod, 1.5);
  EXPECT_GE(gap.size(), 20u);
  EXPECT_LE(gap.size(), 30u);
  for (const auto& m : gap) EXPECT_EQ(m.walk_m[0], 0.0);
  // The heartbeat: never more than one period without a message, plus kLateWakeup.
  for (size_t i = 1; i < all.size(); ++i)
    EXPECT_LE(T_s(all, all[i].msg) - T_s(all, all[i - 1].msg), kPeriod + kLateWakeup) << i;
  // Plugged back (another name): resumes from neutral, then follows the stick.
  const auto motion = WithoutGoodbye(all);
  for (const auto& m : Window(motion, 1.5, 1.98)) EXPECT_EQ(m.walk_m[0], 0.0);
  const auto after = Window(motion, 2.05, 2.5);
  ASSERT_FALSE(after.empty());
  EXPECT_EQ(after.back().walk_m[0], 0.04 * ((Quantized(0.5) - 0.25) / 0.75));
  bool b_connected = false;
  for (const auto& g : raw)
    if (g.msg.connected && g.msg.device_name == "Plug Pad B") b_connected = true;
  EXPECT_TRUE(b_connected);
}

// ---------------------------------------------------------------------------------------
// Script mode.

const char* kScript = R"(# a short mission
0.0 stand
0.25 walk vx=0.02
0.5 walk vy=-0.01
0.505 turn rate=0.3      # 5 ms later: still its own message
0.8 body z=0.01 roll=0.1
1.0 gait name=tripod stride=0.05 foot_height=0.02 k_max=12
1.2 neutral
1.4 estop
1.6 end
)";

void ExpectScriptReproduced(const std::vector<Received<teleop_cmd_t>>& all,
                            const CommandScript& script, double late_tolerance_s) {
  ExpectSequenceOk(all);
  // The distinct commands, in order, are exactly the script's steps.
  std::vector<size_t> firsts;
  for (size_t i = 0; i < all.size(); ++i)
    if (i == 0 || !SameContent(all[i].msg, all[i - 1].msg)) firsts.push_back(i);
  ASSERT_EQ(firsts.size(), script.steps.size());
  for (size_t k = 0; k < firsts.size(); ++k) {
    const teleop_cmd_t& got = all[firsts[k]].msg;
    const teleop_cmd_t& want = script.steps[k].command;
    EXPECT_TRUE(SameContent(got, want)) << "step " << k << " (line " << script.steps[k].line << ")";
    EXPECT_EQ(got.walk_m[0], want.walk_m[0]);
    EXPECT_EQ(got.gait_name, want.gait_name);
    EXPECT_EQ(got.k_max, want.k_max);
    // On time: no earlier than its time, at most one period late (publisher's clock).
    const double t = T_s(all, got);
    EXPECT_GE(t, script.steps[k].t_s - 1e-6) << "step " << k << " early";
    EXPECT_LE(t, script.steps[k].t_s + late_tolerance_s) << "step " << k << " late";
  }
  // Between steps, the fixed-rate heartbeat repeats the command in force.
  for (size_t i = 1; i < all.size(); ++i)
    EXPECT_LE(T_s(all, all[i].msg) - T_s(all, all[i - 1].msg), kPeriod + kLateWakeup) << i;
}

TEST_F(TeleopProcessTest, ScriptModeReproducesTheFileOnTime) {
  const std::string path = WriteFile("mission.txt", kScript);
  const CommandScript script = LoadCommandScript(path);
  Bus bus(Sender());
  Process p({"--script", path, "--sender", Sender()}, "script");
  ASSERT_EQ(p.Wait(15), 0) << p.Stderr();
  bus.Settle();
  const auto all = bus.Teleop();
  ExpectScriptReproduced(all, script, kPeriod);
  // Received on time as well (loopback: a few ms at most; one period of slack).
  for (const auto& r : all) EXPECT_LE(r.recv_s - all.front().recv_s, T_s(all, r.msg) + kPeriod);
  // It stops at `end`: nothing published for script time past 1.6 s.
  EXPECT_LT(T_s(all, all.back().msg), 1.6 + 1e-3);
  EXPECT_EQ(all.back().msg.mode_request, teleop_cmd_t::MODE_ESTOP);
}

TEST_F(TeleopProcessTest, ScriptModeFollowsTheSimClock) {
  const std::string path = WriteFile("mission_sim.txt", kScript);
  const CommandScript script = LoadCommandScript(path);
  Bus bus(Sender());
  Process p({"--script", path, "--sim-clock", "--sender", Sender()}, "script_sim");
  // The simulator: 10 ms of sim time every 5 ms of wall time (2x real time; faster still can
  // overflow a starved receiver's socket buffer on a loaded machine, and a lost state moves a
  // step to the next one), plus traffic teleop must ignore: hardware states and a sim state
  // from the past.
  const int64_t u0 = 1'000'000'000;
  const int64_t sim_step_us = 10'000;
  int64_t u = u0;
  std::vector<int64_t> sent;
  for (int i = 0; i < 2000 && p.Wait(0) == -1; ++i) {
    joint_state_t js{};
    js.source = joint_state_t::SOURCE_SIM;
    js.utime = u;
    js.seq = i;
    js.tick = i;
    bus.lcm().publish(channels::kJointState, &js);
    sent.push_back(u);
    // The traffic to ignore only once teleop follows this clock (it has published): a teleop
    // that joins the bus between a state and the stale one after it would start from the
    // stale one, a time never sent as the clock's.
    if (i % 7 == 3 && !bus.Teleop().empty()) {
      joint_state_t hw = js;
      hw.source = joint_state_t::SOURCE_HARDWARE;
      hw.utime = 42;
      bus.lcm().publish(channels::kJointState, &hw);
      joint_state_t old = js;
      old.utime = u - 5 * sim_step_us;
      bus.lcm().publish(channels::kJointState, &old);
    }
    u += sim_step_us;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(p.Wait(5), 0) << p.Stderr();
  bus.Settle();
  SCOPED_TRACE("sent " + std::to_string(sent.size()) + " sim states; teleop said:\n" + p.Stderr());
  auto all = bus.Teleop();
  ASSERT_FALSE(all.empty());
  // Every utime is a simulator time that was sent (never the hardware's or the wall clock's).
  for (const auto& r : all)
    EXPECT_NE(std::find(sent.begin(), sent.end(), r.msg.utime), sent.end()) << r.msg.utime;
  // Steps appear at the first sim state at or after their time: within one sim step.
  ExpectScriptReproduced(all, script, sim_step_us / 1e6);
  EXPECT_THAT(p.Stderr(), HasSubstr("not from the simulator"));
}

// ---------------------------------------------------------------------------------------
// Keyboard mode through a pseudo-terminal.

class Pty {
 public:
  explicit Pty(std::vector<std::string> args) {
    args.insert(args.begin(), kBinary);
    pid_ = forkpty(&master_, nullptr, nullptr, nullptr);
    if (pid_ == 0) {
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(kBinary.c_str(), argv.data());
      _exit(127);
    }
    // Our own handle on the terminal: its settings outlive the child (the pty driver resets
    // them only when the last handle closes), so the test can see what the child left.
    slave_ = open(ptsname(master_), O_RDWR | O_NOCTTY);
    reader_ = std::thread([this] {
      char buf[512];
      while (!stop_) {
        pollfd pfd{master_, POLLIN, 0};
        if (poll(&pfd, 1, 20) <= 0) continue;
        const ssize_t n = read(master_, buf, sizeof buf);
        if (n <= 0) break;
        std::lock_guard<std::mutex> l(mu_);
        output_.append(buf, n);
      }
    });
  }
  ~Pty() {
    if (!exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    stop_ = true;
    reader_.join();
    if (slave_ >= 0) close(slave_);
    close(master_);
  }
  void Type(const std::string& keys) {
    ASSERT_EQ(write(master_, keys.data(), keys.size()), ssize_t(keys.size()));
  }
  std::string Output() {
    std::lock_guard<std::mutex> l(mu_);
    return output_;
  }
  int Wait(double timeout_s) {
    if (exited_) return status_;
    const double end = MonoS() + timeout_s;
    do {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        return status_;
      }
      if (timeout_s > 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    } while (MonoS() < end);
    return -1;
  }
  int terminal() const { return slave_; }

 private:
  int master_ = -1;
  int slave_ = -1;
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = -1;
  std::atomic<bool> stop_{false};
  std::thread reader_;
  std::mutex mu_;
  std::string output_;
};

TEST_F(TeleopProcessTest, KeyboardModeThroughAPseudoTerminal) {
  Bus bus(Sender());
  Pty pty({"--keyboard", "--sender", Sender(), "--realtime"});
  ASSERT_TRUE(bus.WaitFor([](const teleop_cmd_t&) { return true; }, 5)) << pty.Output();
  // Raw mode is on in the terminal: no canonical line editing, no echo, no signals.
  termios tio{};
  ASSERT_EQ(tcgetattr(pty.terminal(), &tio), 0);
  EXPECT_FALSE(tio.c_lflag & ICANON);
  EXPECT_FALSE(tio.c_lflag & ECHO);
  EXPECT_FALSE(tio.c_lflag & ISIG);

  auto expect = [&](const std::string& keys, const std::function<bool(const teleop_cmd_t&)>& pred,
                    const char* what) {
    pty.Type(keys);
    EXPECT_TRUE(bus.WaitFor(pred)) << what << "\n" << pty.Output();
  };
  expect(
      "t", [](const teleop_cmd_t& m) { return m.mode_request == teleop_cmd_t::MODE_STAND; },
      "t: stand");
  expect(
      "ww", [](const teleop_cmd_t& m) { return std::abs(m.walk_m[0] - 0.02) < 1e-12; },
      "ww: V_x = 2 x stride/4");
  expect(
      "a",
      [](const teleop_cmd_t& m) {
        return std::abs(m.walk_m[1] - 0.01) < 1e-12 && std::abs(m.walk_m[0] - 0.02) < 1e-12;
      },
      "a: V_y left");
  expect(
      "q", [](const teleop_cmd_t& m) { return std::abs(m.yaw_rate - 0.125) < 1e-12; },
      "q: turn left");
  expect(
      "r", [](const teleop_cmd_t& m) { return m.body_velocity[2] == 0.01; },
      "r: body up (after the ramp)");
  expect(
      "]", [](const teleop_cmd_t& m) { return std::abs(m.stride_m - 0.045) < 1e-12; },
      "]: stride up");
  expect(
      "2", [](const teleop_cmd_t& m) { return m.gait_name == "tripod"; }, "2: tripod");
  expect(
      " ",
      [](const teleop_cmd_t& m) {
        return m.walk_m[0] == 0 && m.walk_m[1] == 0 && m.yaw_rate == 0 && m.body_velocity[2] == 0;
      },
      "space: stop");
  expect(
      "x", [](const teleop_cmd_t& m) { return m.mode_request == teleop_cmd_t::MODE_ESTOP; },
      "x: e-stop");
  pty.Type("w");
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(bus.Teleop().back().msg.walk_m[0], 0.0) << "motion while e-stopped";
  expect(
      "R", [](const teleop_cmd_t& m) { return m.mode_request == teleop_cmd_t::MODE_RESET; },
      "R: reset");
  // The status line shows the controller's state from its status messages.
  gait_status_t status{};
  status.mode = gait_status_t::MODE_STANDING;
  status.walking = 1;
  status.gait_name = "tripod";
  status.phase = 1;
  status.num_phases = 2;
  bus.lcm().publish(channels::kGaitStatus, &status);
  const double until = MonoS() + 3;
  while (MonoS() < until &&
         pty.Output().find("robot: standing, walking (tripod gait, phase 2 of 2)") ==
             std::string::npos) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_THAT(pty.Output(), HasSubstr("robot: standing, walking (tripod gait, phase 2 of 2)"));
  EXPECT_THAT(pty.Output(), HasSubstr("| robot: no controller status yet"));
  pty.Type("?");
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  pty.Type("Q");
  ASSERT_EQ(pty.Wait(5), 0) << pty.Output();
  bus.Settle();
  const std::string out = pty.Output();
  EXPECT_THAT(out, HasSubstr("E-STOP latched: motion keys ignored"));
  EXPECT_THAT(out, HasSubstr("w / s   walk forward / backward"));
  const auto all = bus.Teleop();
  ExpectSequenceOk(all);
  EXPECT_EQ(all.back().msg.mode_request, teleop_cmd_t::MODE_RELEASE);
  EXPECT_EQ(all.back().msg.walk_m[0], 0.0);
  // The terminal is given back as it was.
  ASSERT_EQ(tcgetattr(pty.terminal(), &tio), 0);
  EXPECT_TRUE(tio.c_lflag & ICANON);
  EXPECT_TRUE(tio.c_lflag & ECHO);
}

// ---------------------------------------------------------------------------------------
// Command line and the no-gamepad case.

TEST_F(TeleopProcessTest, HelpDocumentsEveryFlag) {
  const auto [rc, out] = RunToEnd({"--help"}, "help");
  EXPECT_EQ(rc, 0);
  for (const char* flag :
       {"--lcm-url", "--config", "--mapping", "--device", "--controller-db", "--rate", "--max-rate",
        "--sender", "--keyboard", "--script", "--sim-clock", "--virtual-gamepad", "--list-devices"})
    EXPECT_THAT(out, HasSubstr(flag));
}

TEST_F(TeleopProcessTest, BadFlagsAndFilesGiveAClearErrorAndNonZeroExit) {
  auto [rc, out] = RunToEnd({"--bogus"}, "bad1");
  EXPECT_NE(rc, 0);
  EXPECT_THAT(out, HasSubstr("--bogus"));
  std::tie(rc, out) = RunToEnd({"--rate", "0"}, "bad2");
  EXPECT_NE(rc, 0);
  EXPECT_THAT(out, HasSubstr("--rate"));
  std::tie(rc, out) = RunToEnd({"--sim-clock"}, "bad3");
  EXPECT_NE(rc, 0);
  EXPECT_THAT(out, HasSubstr("--sim-clock requires --script"));
  std::tie(rc, out) = RunToEnd({"--keyboard", "--script", "x"}, "bad4");
  EXPECT_NE(rc, 0);
  const std::string bad_mapping = WriteFile("bad.toml", "[walk]\ndead_zone = 2\n");
  std::tie(rc, out) = RunToEnd({"--mapping", bad_mapping}, "bad5");
  EXPECT_EQ(rc, 2);
  EXPECT_THAT(out, HasSubstr("bad.toml: key 'walk.dead_zone'"));
  std::tie(rc, out) = RunToEnd({"--config", "/nonexistent.toml"}, "bad6");
  EXPECT_EQ(rc, 2);
  EXPECT_THAT(out, HasSubstr("/nonexistent.toml"));
  const std::string bad_script = WriteFile("bad_script.txt", "0 stand\n1 fly\n");
  std::tie(rc, out) = RunToEnd({"--script", bad_script}, "bad7");
  EXPECT_EQ(rc, 2);
  EXPECT_THAT(out, HasSubstr("bad_script.txt:2: unknown command 'fly'"));
  const std::string bad_virtual = WriteFile("bad_virtual.txt", "0 press a\n");
  std::tie(rc, out) = RunToEnd({"--virtual-gamepad", bad_virtual}, "bad8");
  EXPECT_EQ(rc, 2);
  EXPECT_THAT(out, HasSubstr("bad_virtual.txt:1:"));
  std::tie(rc, out) = RunToEnd({"--rate", "100", "--max-rate", "50"}, "bad9");
  EXPECT_EQ(rc, 2);
  EXPECT_THAT(out, HasSubstr("--max-rate"));
}

TEST_F(TeleopProcessTest, NoGamepadSaysSoAndPublishesNeutralDisconnected) {
  Bus bus(Sender());
  // A name no device has, so a pad plugged into the test machine cannot interfere.
  Process p({"--device", "no-such-pad-0x5eed", "--sender", Sender()}, "nopad");
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  p.Signal(SIGTERM);
  ASSERT_EQ(p.Wait(5), 0) << p.Stderr();
  bus.Settle();
  EXPECT_THAT(p.Stderr(), HasSubstr("no gamepad found"));
  EXPECT_THAT(p.Stderr(), HasSubstr("waiting for one to be plugged in"));
  const auto all = bus.Teleop();
  ExpectSequenceOk(all);
  const auto raw = bus.Gamepad();
  ASSERT_FALSE(raw.empty());
  for (const auto& g : raw) EXPECT_FALSE(g.msg.connected);
  for (const auto& r : all) EXPECT_EQ(r.msg.walk_m[0], 0.0);
  // The fixed rate, 50 Hz: the median interval between the messages' own stamps is 20 ms
  // (a loaded machine delays a few, which a count in a window would call a slower rate).
  const auto second = Window(all, 0.25, 1.25);
  ASSERT_GE(second.size(), 20u);
  std::vector<int64_t> intervals;
  for (size_t i = 1; i < second.size(); ++i)
    intervals.push_back(second[i].utime - second[i - 1].utime);
  std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
  EXPECT_NEAR(intervals[intervals.size() / 2], 20000, 2000);
  EXPECT_EQ(all.back().msg.mode_request, teleop_cmd_t::MODE_RELEASE);  // SIGTERM: goodbye
}

TEST_F(TeleopProcessTest, DeviceChosenByName) {
  // Two virtual pads would need two feeders; one named pad and a selector that does not
  // match it stays disconnected, one that matches (case-insensitively) connects.
  const std::string path =
      WriteFile("named.txt", "0 attach name=Left Hand Pad\n0.1 axis lefty=-1\n0.6 end\n");
  for (const auto& [selector, expect_connected] :
       std::vector<std::pair<std::string, bool>>{{"hand pad", true}, {"right", false}}) {
    const std::string sender = Sender() + "-" + (expect_connected ? "match" : "nomatch");
    Bus bus(sender);
    Process p({"--virtual-gamepad", path, "--device", selector, "--sender", sender}, "named");
    ASSERT_EQ(p.Wait(10), 0) << p.Stderr();
    bus.Settle();
    bus.Settle();
    const auto raw = bus.Gamepad();
    ASSERT_FALSE(raw.empty());
    EXPECT_EQ(raw.back().msg.connected, expect_connected) << selector;
    EXPECT_EQ(bus.Teleop().back().msg.mode_request, teleop_cmd_t::MODE_RELEASE);
    const auto w = Window(WithoutGoodbye(bus.Teleop()), 0.3, 0.6);
    ASSERT_FALSE(w.empty());
    EXPECT_EQ(w.back().walk_m[0], expect_connected ? 0.04 : 0.0) << selector;
  }
}

// ---------------------------------------------------------------------------------------
// Controller mappings: SDL's database and a user mapping file.

TEST_F(TeleopProcessTest, SdlDatabaseMappingOfAnXboxNamedPad) {
  // SDL's database maps a pad named like this the xpad way: Start on joystick button 7, the
  // d-pad on hat 0, left trigger on axis 2. Raw inputs must come out as the layout says.
  const std::string path = WriteFile("xbox_raw.txt", R"(
0.0 attach name=Virtual Xbox 360 Pad
0.2 joybutton 7=1
0.3 joybutton 7=0
0.5 joyhat 0=1
0.6 joyhat 0=0
0.8 joyaxis 2=32767
1.1 joyaxis 2=-32768
1.3 end
)");
  Bus bus(Sender());
  Process p({"--virtual-gamepad", path, "--sender", Sender()}, "xbox_raw");
  ASSERT_EQ(p.Wait(10), 0) << p.Stderr();
  bus.Settle();
  const auto all = WithoutGoodbye(bus.Teleop());
  auto last_before = [&](double t) { return Window(all, 0, t).back(); };
  EXPECT_EQ(last_before(0.45).mode_request, teleop_cmd_t::MODE_STAND);  // b7 = start
  EXPECT_NEAR(last_before(0.75).foot_height_m, 0.02, 1e-15);            // hat up = dpup
  EXPECT_EQ(last_before(1.05).yaw_rate, 0.5);                           // a2 = lefttrigger
  EXPECT_EQ(last_before(1.3).yaw_rate, 0.0);
}

// The GUID SDL gives a virtual pad of this name (the mapping file is keyed by it).
std::string VirtualGuid(const std::string& name) {
  SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
  if (SDL_Init(SDL_INIT_JOYSTICK) != 0) return "";
  SDL_VirtualJoystickDesc desc;
  SDL_zero(desc);
  desc.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
  desc.type = SDL_JOYSTICK_TYPE_GAMECONTROLLER;
  desc.naxes = 6;
  desc.nbuttons = 21;
  desc.nhats = 1;
  desc.name = name.c_str();
  const int index = SDL_JoystickAttachVirtualEx(&desc);
  char guid[64] = "";
  if (index >= 0) SDL_JoystickGetGUIDString(SDL_JoystickGetDeviceGUID(index), guid, sizeof guid);
  if (index >= 0) SDL_JoystickDetachVirtual(index);
  SDL_Quit();
  return guid;
}

TEST_F(TeleopProcessTest, UserMappingFileIsApplied) {
  std::string guid = VirtualGuid("Odd Pad");
  ASSERT_EQ(guid.size(), 32u);
  // Mapping GUIDs carry no name CRC (SDL clears bytes 2-3 before matching; "crc:" may follow).
  const std::string crc = guid.substr(4, 4);
  guid.replace(4, 4, "0000");
  // An unusual wiring: sticks swapped axis by axis, Start on button 12, Y on button 0.
  const std::string db =
      WriteFile("user_db.txt",
                "# gamecontrollerdb.txt format\n" + guid +
                    ",Odd Pad (user mapping),a:b1,b:b2,x:b3,y:b0,back:b4,start:b12,"
                    "leftx:a1,lefty:a0,rightx:a3,righty:a2,lefttrigger:a4,righttrigger:a5,crc:" +
                    crc + ",platform:Linux,\n");
  const std::string path = WriteFile("odd.txt", R"(
0.0 attach name=Odd Pad
0.2 joybutton 12=1
0.3 joybutton 12=0
0.5 joyaxis 0=-32767
0.8 joyaxis 0=0
0.9 joybutton 0=1
1.3 joybutton 0=0
1.4 end
)");
  Bus bus(Sender());
  Process p({"--virtual-gamepad", path, "--controller-db", db, "--sender", Sender()}, "odd");
  ASSERT_EQ(p.Wait(10), 0) << p.Stderr();
  bus.Settle();
  EXPECT_THAT(p.Stderr(), HasSubstr("added 1 controller mappings from"));
  const auto all = WithoutGoodbye(bus.Teleop());
  auto last_before = [&](double t) { return Window(all, 0, t).back(); };
  EXPECT_EQ(last_before(0.45).mode_request, teleop_cmd_t::MODE_STAND);  // b12 = start
  EXPECT_EQ(last_before(0.75).walk_m[0], 0.04);                         // a0 = lefty: full forward
  EXPECT_EQ(last_before(1.25).body_velocity[2], 0.01);                  // b0 = y: body up
  bool named = false;
  for (const auto& g : bus.Gamepad()) named |= g.msg.device_name == "Odd Pad (user mapping)";
  EXPECT_TRUE(named);
  // A mapping file that cannot be read is an error at start-up.
  const auto [rc, out] =
      RunToEnd({"--virtual-gamepad", path, "--controller-db", "/nonexistent.db"}, "baddb");
  EXPECT_NE(rc, 0);
  EXPECT_THAT(out, HasSubstr("/nonexistent.db"));
}

}  // namespace
}  // namespace hexapod::teleop
