// The gait controller walks the simulator across the courses of missions/terrain, in
// lockstep, in one process (the messages of hexapod-sim --lockstep and hexapod-gait): up the
// 3 cm step, up the 10 deg slope, over the rough ground. Each run is bit-identical when
// repeated: a terrain run replays exactly.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

#include "gait_controller/controller_lcm.h"
#include "robot_model/attitude.h"
#include "sim_ode/lockstep_walk.h"
#include "sim_ode/sim_lcm.h"
#include "sim_ode/simulator.h"

namespace hexapod::sim {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return d;
}

Terrain Course(const std::string& name) {
  return LoadTerrain(std::string(HEXAPOD_SOURCE_DIR) + "/missions/terrain/" + name + ".toml");
}

struct Walk {
  std::vector<Truth> truth;  // every tick
  int64_t link_contact_steps = 0;
  int64_t rejected = 0;
  double max_tilt_rad = 0;
};

// Stands (home start), then walks forward at the stride for `seconds` with swing apex
// `foot_height_m`.
Walk WalkForward(const Terrain& terrain, double foot_height_m, double seconds,
                 gait::LevelMode level = gait::LevelMode::kOff) {
  const RobotDescription& robot = Robot();
  Simulator sim(robot, LoadSimConfig(DefaultSimConfigPath()), StartPose::kHome, terrain);
  gait::ControllerConfig config = gait::ControllerConfig::FromDescription(robot);
  config.levelling.mode = level;
  gait::ControllerLcm controller(robot, config);
  Walk w;
  const int64_t end = std::llround(seconds * robot.gait.control_rate_hz);
  for (int64_t n = 0; n < end; ++n) {
    teleop_cmd_t t{};
    t.sender = "terrain-walk";
    t.walk_m[0] = n >= 10 ? robot.gait.stride_m : 0;  // neutral first: arms the driver
    t.foot_height_m = foot_height_m;
    LockstepTick(sim, controller, n, t, &w.rejected);
    w.truth.push_back(sim.observation().truth);
  }
  w.link_contact_steps = sim.statistics().non_foot_contact_steps;
  w.max_tilt_rad = sim.statistics().max_tilt_rad;
  return w;
}

bool SameTruth(const Walk& a, const Walk& b) {
  if (a.truth.size() != b.truth.size()) return false;
  for (size_t i = 0; i < a.truth.size(); ++i) {
    const Truth &x = a.truth[i], &y = b.truth[i];
    if (x.body.position != y.body.position || x.foot_position != y.foot_position ||
        x.foot_contact != y.foot_contact ||
        x.body.orientation.coeffs() != y.body.orientation.coeffs())
      return false;
  }
  return true;
}

TEST(TerrainWalkingTest, ClimbsTheStep) {
  // step.toml: the platform's edge at x = 0.45 m, 3 cm up. With a 4.5 cm swing apex the robot
  // walks onto it: its feet then touch 3 cm higher and the body rides 3 cm higher.
  const Walk w = WalkForward(Course("step"), 0.045, 16.0);
  const Truth& end = w.truth.back();
  const double r = Robot().foot_radius_m;
  int on_platform = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!end.foot_contact[leg]) continue;
    EXPECT_GT(end.foot_position[leg].x(), 0.47) << leg;
    EXPECT_NEAR(end.foot_position[leg].z(), 0.03 + r, 0.003) << leg;
    ++on_platform;
  }
  std::cout << "step: body at x " << end.body.position.x() << " z " << end.body.position.z() << ", "
            << on_platform << " feet on the platform, max tilt " << w.max_tilt_rad
            << " rad, link contact steps " << w.link_contact_steps << "\n";
  EXPECT_GE(on_platform, 4);
  EXPECT_GT(end.body.position.x(), 0.75);
  EXPECT_NEAR(end.body.position.z() - w.truth.front().body.position.z(), 0.03, 0.006);
  EXPECT_EQ(w.rejected, 0);
  EXPECT_TRUE(SameTruth(w, WalkForward(Course("step"), 0.045, 16.0)));
}

TEST(TerrainWalkingTest, WalksUpTheSlope) {
  // slope.toml, 10 deg: walking uphill along +x the body rises by x tan(10 deg).
  const Walk w = WalkForward(Course("slope"), 0, 12.0);
  const Truth& end = w.truth.back();
  std::cout << "slope: body at x " << end.body.position.x() << " z " << end.body.position.z()
            << ", max tilt " << w.max_tilt_rad << " rad\n";
  EXPECT_GT(end.body.position.x(), 0.6);
  const double start_z = w.truth.front().body.position.z();
  EXPECT_NEAR(end.body.position.z() - start_z,
              (end.body.position.x() - w.truth.front().body.position.x()) *
                  std::tan(10 * std::numbers::pi / 180),
              0.01);
  EXPECT_LT(w.max_tilt_rad, 0.19);  // the slope's 0.175 rad, and little more
  EXPECT_EQ(w.link_contact_steps, 0);
}

TEST(TerrainWalkingTest, LevellingHoldsTheBodyLevelOnTheSlope) {
  // The same walk with hexapod-gait --level level: the body's pitch, the slope's -0.175 rad
  // without levelling, stays within 0.02 rad of level once it has settled (from 6 s on).
  const Walk w = WalkForward(Course("slope"), 0, 12.0, gait::LevelMode::kLevel);
  double worst = 0;
  for (size_t n = 300; n < w.truth.size(); ++n) {
    const std::array<double, 3> rpy = RollPitchYaw(w.truth[n].body.orientation);
    worst = std::max({worst, std::abs(rpy[0]), std::abs(rpy[1])});
  }
  std::cout << "slope, levelled: worst roll or pitch from 6 s on " << worst << " rad, body at x "
            << w.truth.back().body.position.x() << "\n";
  EXPECT_LT(worst, 0.02);
  EXPECT_GT(w.truth.back().body.position.x(), 0.4);
  EXPECT_EQ(w.rejected, 0);
}

TEST(TerrainWalkingTest, CrossesRoughGround) {
  // rough.toml: +-1.5 cm from x = 0.4 m on, swing apex 3.5 cm; the robot gets well onto the
  // patch, its feet on the bumps and in the dips, without falling over.
  const Walk w = WalkForward(Course("rough"), 0.035, 14.0);
  const Truth& end = w.truth.back();
  double lowest = 1, highest = -1;
  for (const Truth& t : w.truth)
    for (int leg = 0; leg < kNumLegs; ++leg)
      if (t.foot_contact[leg] && t.foot_position[leg].x() > 0.45) {
        lowest = std::min(lowest, t.foot_position[leg].z());
        highest = std::max(highest, t.foot_position[leg].z());
      }
  std::cout << "rough: body at x " << end.body.position.x() << ", foot contacts at z " << lowest
            << " .. " << highest << ", max tilt " << w.max_tilt_rad << " rad, link contact steps "
            << w.link_contact_steps << "\n";
  EXPECT_GT(end.body.position.x(), 0.7);
  EXPECT_LT(lowest, Robot().foot_radius_m - 0.005);   // in a dip
  EXPECT_GT(highest, Robot().foot_radius_m + 0.005);  // on a bump
  EXPECT_LT(w.max_tilt_rad, 0.2);
  EXPECT_TRUE(SameTruth(w, WalkForward(Course("rough"), 0.035, 14.0)));
}

}  // namespace
}  // namespace hexapod::sim
