// Tests logger/plot.cpp: data extraction from a log of a controller run (the core
// in-process), the gnuplot scripts (axes with units), and real PNGs from gnuplot. The PNGs
// stay in <build>/tests/plot_test_out for a look.

#include "logger/plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "bus/channels.h"
#include "gait_controller/controller_lcm.h"
#include "hexapod/sim_truth_t.hpp"
#include "logger/gnuplot.h"
#include "logger/log_files.h"
#include "logger/test/log_test_util.h"

namespace hexapod::logger {
namespace {

// 6 s of walking at 50 Hz: commands and status from the controller core, a "measured"
// state that lags the command by one tick, sim truth moving forward and yawing slowly.
// `twin`: also a servo driver's state, two ticks behind, stamped with the wall clock.
std::vector<testing::RawEvent> WalkLog(bool with_truth, bool twin = false) {
  const RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  gait::ControllerLcm c(robot, gait::ControllerConfig::FromDescription(robot));
  std::vector<testing::RawEvent> log;
  joint_state_t state{};
  state.source = joint_state_t::SOURCE_SIM;
  for (int i = 0; i < kNumLegs; ++i)
    for (int j = 0; j < 3; ++j) {
      state.position[JointIndex(i, j)] = robot.home_rad[j];
      state.valid[JointIndex(i, j)] = 1;
    }
  c.OnJointState(state);
  joint_state_t hardware = state;
  for (int64_t tick = 0; tick < 300; ++tick) {
    const int64_t utime = 1'000'000'000 + tick * 20000;
    teleop_cmd_t t{};
    t.utime = utime;
    t.seq = tick;
    t.sender = "pad";
    t.walk_m[0] = tick > 10 ? 0.03 : 0;
    t.yaw_rate = tick > 150 ? 0.3 : 0;
    c.OnTeleop(t);
    const joint_cmd_t cmd = c.Tick(tick, utime, -1);
    log.push_back(testing::Encode(utime, channels::kJointCmd, cmd));
    log.push_back(testing::Encode(utime + 10, channels::kGaitStatus, c.Status()));
    state.utime = utime + 15;
    state.seq = tick;
    log.push_back(testing::Encode(state.utime, channels::kJointState, state));
    if (twin) {  // the servos follow the state the simulator reached a tick earlier
      joint_state_t hw = hardware;
      hw.source = joint_state_t::SOURCE_HARDWARE;
      hw.utime = 1'797'591'343'000'000 + tick * 20000;
      hw.seq = tick;
      log.push_back(testing::Encode(utime + 17, channels::kJointState, hw));
      hardware = state;
    }
    for (int j = 0; j < 18; ++j) state.position[j] = cmd.position[j];  // measured lags a tick
    if (with_truth) {
      sim_truth_t truth{};
      truth.utime = utime + 20;
      truth.seq = tick;
      truth.position[0] = 0.002 * static_cast<double>(tick) * 0.1;
      truth.position[2] = 0.1;
      for (int leg = 0; leg < 6; ++leg) {  // a level body 0.1343 m above the ground
        truth.foot_position[3 * leg + 2] = c.Status().foot_position[3 * leg + 2] + 0.1343;
      }
      const double yaw = 0.001 * static_cast<double>(tick);
      truth.orientation[0] = std::cos(yaw / 2);
      truth.orientation[3] = std::sin(yaw / 2);
      log.push_back(testing::Encode(truth.utime, channels::kSimTruth, truth));
    }
  }
  return log;
}

TEST(PlotTest, ExtractsFeetLiftedJointsAndPose) {
  testing::TempDir dir;
  testing::WriteLog(dir.File("walk.lcmlog"), WalkLog(true));
  const PlotData d = ExtractPlotData(dir.File("walk.lcmlog"), TimeBase::kLog, 0.02);
  ASSERT_EQ(d.foot_height.size(), 300u);
  ASSERT_EQ(d.lifted.size(), 300u);
  EXPECT_EQ(d.joint_cmd.size(), 300u);
  ASSERT_EQ(d.joint_state.size(), 1u);
  EXPECT_EQ(d.joint_state[0].source, "sim");
  EXPECT_EQ(d.joint_state[0].samples.size(), 300u);
  EXPECT_EQ(d.body_pose.size(), 300u);
  EXPECT_EQ(d.pose_source, "sim truth");
  EXPECT_NEAR(d.foot_height[0].t_s, 0.0, 1e-4);  // status is logged 10 µs after the command
  EXPECT_NEAR(d.foot_height[299].t_s, 299 * 0.02, 1e-4);
  // Walking: some feet rise above the stance height, and the yaw of the truth comes out.
  double z_min = 1, z_max = -1;
  int lifted = 0;
  for (size_t i = 0; i < d.foot_height.size(); ++i) {
    for (int leg = 0; leg < 6; ++leg) {
      z_min = std::min(z_min, d.foot_height[i].values[leg]);
      z_max = std::max(z_max, d.foot_height[i].values[leg]);
      lifted += d.lifted[i].values[leg] > 0.5;
    }
  }
  EXPECT_NEAR(z_min, 0.0, 1e-3) << "standing feet on the ground";
  EXPECT_GT(z_max - z_min, 0.01) << "foot height 1.75 cm";
  EXPECT_GT(lifted, 200);
  EXPECT_NEAR(d.body_pose[299].values[5], 0.299, 1e-9);
}

TEST(PlotTest, ScriptsLabelAxesWithUnitsAndNoteWhatIsMissing) {
  testing::TempDir dir;
  testing::WriteLog(dir.File("walk.lcmlog"), WalkLog(false));
  std::vector<std::string> notes;
  const auto files = MakePlotFiles(ExtractPlotData(dir.File("walk.lcmlog"), TimeBase::kUtime),
                                   TimeBase::kUtime, &notes);
  for (const char* name : {"foot_height.gp", "gait_diagram.gp", "joints.gp"}) {
    ASSERT_EQ(files.count(name), 1u) << name;
    EXPECT_NE(files.at(name).find("message time (utime) [s]"), std::string::npos) << name;
  }
  EXPECT_NE(files.at("foot_height.gp").find("height [m]"), std::string::npos);
  EXPECT_NE(files.at("joints.gp").find("angle [rad]"), std::string::npos);
  EXPECT_EQ(files.count("body_pose.gp"), 0u);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("no HEXAPOD_SIM_TRUTH or HEXAPOD_IMU"), std::string::npos);
}

TEST(PlotTest, GnuplotWritesEveryPng) {
  testing::TempDir dir;
  testing::WriteLog(dir.File("walk.lcmlog"), WalkLog(true, true));
  std::vector<std::string> notes;
  const auto files = MakePlotFiles(ExtractPlotData(dir.File("walk.lcmlog"), TimeBase::kUtime),
                                   TimeBase::kUtime, &notes);
  EXPECT_TRUE(notes.empty());
  const std::string out = std::string(HEXAPOD_BIN_DIR) + "/../tests/plot_test_out";
  std::filesystem::remove_all(out);
  const auto pngs = RunGnuplot(files, out);
  ASSERT_EQ(pngs.size(), 4u);
  ASSERT_EQ(files.count("joint_state_hardware.dat"), 1u);
  for (const std::string& png : pngs) {
    const auto bytes = testing::ReadBytes(png);
    ASSERT_GT(bytes.size(), 10000u) << png << ": too small for a plot";
    EXPECT_EQ(std::string(bytes.begin() + 1, bytes.begin() + 4), "PNG") << png;
  }
  EXPECT_THROW(RunGnuplot(files, out, "/nonexistent/gnuplot"), std::runtime_error);
}

}  // namespace
}  // namespace hexapod::logger
