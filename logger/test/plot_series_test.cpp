// Tests what `hexapod-log plot` draws: a twin log's sim and hardware as separate lines, foot
// heights above the ground, and a minimum y range per panel against float noise.

#include <gtest/gtest.h>

#include <string>

#include "bus/channels.h"
#include "hexapod/gait_status_t.hpp"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/sim_truth_t.hpp"
#include "logger/plot.h"
#include "logger/test/log_test_util.h"

namespace hexapod::logger {
namespace {

PlotData Build(const std::vector<testing::RawEvent>& log, double foot_radius_m = 0) {
  PlotDataBuilder builder(TimeBase::kUtime, foot_radius_m);
  testing::Feed(builder, log);
  return builder.Finish();
}

joint_state_t State(int8_t source, int64_t utime, double angle) {
  joint_state_t s{};
  s.utime = utime;
  s.source = source;
  for (int j = 0; j < 18; ++j) {
    s.position[j] = angle;
    s.valid[j] = 1;
  }
  return s;
}

TEST(PlotSeriesTest, TwinLogHasOneMeasuredLinePerSource) {
  // Simulator at 0.1 rad, hardware at 0.2 rad, their states interleaved on one channel.
  std::vector<testing::RawEvent> log;
  for (int64_t i = 0; i < 50; ++i) {
    const int64_t t = 1'000'000'000'000'000 + i * 20000;
    log.push_back(
        testing::Encode(t, channels::kJointState, State(joint_state_t::SOURCE_SIM, t, 0.1)));
    log.push_back(testing::Encode(t + 5, channels::kJointState,
                                  State(joint_state_t::SOURCE_HARDWARE, t + 5, 0.2)));
  }
  log.push_back(testing::Encode(1'000'000'000'000'000, channels::kJointState, State(0, 0, 0.3)));
  const PlotData d = Build(log);
  ASSERT_EQ(d.joint_state.size(), 3u);
  EXPECT_EQ(d.joint_state[0].source, "sim");
  EXPECT_EQ(d.joint_state[1].source, "hardware");
  EXPECT_EQ(d.joint_state[2].source, "source 0");  // an unknown source comes last
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(d.joint_state[k].samples.size(), 50u);
    for (const Sample& s : d.joint_state[k].samples) EXPECT_EQ(s.values[0], 0.1 * (k + 1));
  }
  std::vector<std::string> notes;
  const auto files = MakePlotFiles(d, TimeBase::kUtime, &notes);
  ASSERT_EQ(files.count("joint_state_sim.dat"), 1u);
  ASSERT_EQ(files.count("joint_state_hardware.dat"), 1u);
  const std::string& gp = files.at("joints.gp");
  EXPECT_NE(gp.find("'joint_state_sim.dat' using 1:2 with lines"), std::string::npos);
  EXPECT_NE(gp.find("'joint_state_hardware.dat' using 1:2 with lines"), std::string::npos);
  EXPECT_NE(gp.find("title 'measured (hardware)'"), std::string::npos);
}

TEST(PlotSeriesTest, FootHeightFromSimTruthIsTheSoleAboveTheGround) {
  std::vector<testing::RawEvent> log;
  for (int64_t tick = 0; tick < 10; ++tick) {
    sim_truth_t truth{};
    truth.utime = tick * 20000;
    for (int leg = 0; leg < 6; ++leg) truth.foot_position[3 * leg + 2] = 0.02;  // on the ground
    truth.foot_position[3 * 1 + 2] = 0.02 + 0.001 * static_cast<double>(tick);  // leg 2 rises
    log.push_back(testing::Encode(truth.utime, channels::kSimTruth, truth));
  }
  const PlotData d = Build(log, 0.02);
  EXPECT_EQ(d.foot_height_source, kFootHeightFromTruth);
  ASSERT_EQ(d.foot_height.size(), 10u);
  EXPECT_NEAR(d.foot_height[9].values[0], 0.0, 1e-12);
  EXPECT_NEAR(d.foot_height[9].values[1], 0.009, 1e-12);
}

TEST(PlotSeriesTest, FootHeightFromGaitStatusIsAboveTheLowestFoot) {
  // Standing up: the body rises by 3 cm, so every foot's z in the centre frame drops; leg 4
  // is 1.5 cm in the air throughout.
  std::vector<testing::RawEvent> log;
  for (int64_t tick = 0; tick < 10; ++tick) {
    gait_status_t status{};
    status.utime = tick * 20000;
    const double stance_z = -0.08 - 0.003 * static_cast<double>(tick);
    for (int leg = 0; leg < 6; ++leg) status.foot_position[3 * leg + 2] = stance_z;
    status.foot_position[3 * 3 + 2] = stance_z + 0.015;
    status.lifted[3] = 1;
    log.push_back(testing::Encode(status.utime, channels::kGaitStatus, status));
  }
  const PlotData d = Build(log);
  EXPECT_EQ(d.foot_height_source, kFootHeightFromStatus);
  ASSERT_EQ(d.foot_height.size(), 10u);
  for (const Sample& s : d.foot_height) {
    for (int leg = 0; leg < 6; ++leg) EXPECT_NEAR(s.values[leg], leg == 3 ? 0.015 : 0.0, 1e-12);
  }
  std::vector<std::string> notes;
  const auto files = MakePlotFiles(d, TimeBase::kUtime, &notes);
  EXPECT_NE(files.at("foot_height.gp").find("above the lowest foot"), std::string::npos);
}

TEST(PlotSeriesTest, PanelsHaveAMinimumRangeSoNoiseIsFlat) {
  // Leg 1's hip is float noise about 0, its knee noise about 0.5 rad, its ankle swings.
  std::vector<testing::RawEvent> log;
  for (int64_t tick = 0; tick < 20; ++tick) {
    joint_cmd_t cmd{};
    cmd.utime = tick * 20000;
    cmd.position[0] = (tick % 2 ? 2.5e-16 : -2.5e-16);
    cmd.position[1] = 0.5 + (tick % 2 ? 1e-16 : -1e-16);
    cmd.position[2] = 0.1 * static_cast<double>(tick);
    log.push_back(testing::Encode(cmd.utime, channels::kJointCmd, cmd));
    gait_status_t status{};
    status.utime = cmd.utime;
    log.push_back(testing::Encode(status.utime, channels::kGaitStatus, status));
  }
  std::vector<std::string> notes;
  const auto files = MakePlotFiles(Build(log), TimeBase::kUtime, &notes);
  const std::string& joints = files.at("joints.gp");
  const auto panel = [&](const std::string& title) {
    const size_t at = joints.find("set title '" + title + "'");
    EXPECT_NE(at, std::string::npos) << title;
    return joints.substr(at, joints.find("plot ", at) - at);
  };
  EXPECT_NE(panel("leg 1 hip").find("set yrange [-0.005:0.005]"), std::string::npos);
  EXPECT_NE(panel("leg 1 knee").find("set yrange [0.495:0.505]"), std::string::npos);
  // A real swing (0 .. 1.9 rad) is wider than the minimum: autoscaled.
  EXPECT_NE(panel("leg 1 ankle").find("set yrange [*:*]"), std::string::npos);
  // Feet that never move: flat over 5 mm.
  EXPECT_NE(files.at("foot_height.gp").find("set yrange [-0.0025:0.0025]"), std::string::npos);
}

}  // namespace
}  // namespace hexapod::logger
