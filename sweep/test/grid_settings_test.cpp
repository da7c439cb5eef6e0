// Tests sweep/grid.cpp and sweep/settings.cpp: the grid numbers every combination exactly once
// with the last axis fastest, and a point's settings reach the robot description, the
// simulator config and the controller exactly as the same values in the files would, with
// bad keys and values refused by name.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <functional>
#include <set>

#include "robot_model/toml_reader.h"
#include "sim_ode/sim_config.h"
#include "sweep/grid.h"
#include "sweep/settings.h"
#include "sweep/sweep_error.h"

namespace hexapod::sweep {
namespace {

using ::testing::HasSubstr;

ConfigTexts Base() {
  return {ReadConfigFile(DefaultConfigPath(), "robot"), "tigerbug.toml",
          ReadConfigFile(sim::DefaultSimConfigPath(), "sim"), "sim.toml"};
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(GridTest, LastAxisVariesFastest) {
  const std::vector<Axis> axes = {{"a.x", {"1", "2"}}, {"b.y", {"10", "20", "30"}}};
  EXPECT_EQ(PointCount(axes), 6u);
  EXPECT_EQ(PointSettings(axes, 0), (Settings{{"a.x", "1"}, {"b.y", "10"}}));
  EXPECT_EQ(PointSettings(axes, 1), (Settings{{"a.x", "1"}, {"b.y", "20"}}));
  EXPECT_EQ(PointSettings(axes, 5), (Settings{{"a.x", "2"}, {"b.y", "30"}}));
  EXPECT_THROW(PointSettings(axes, 6), std::out_of_range);
  EXPECT_EQ(PointCount({}), 1u);  // no axis: one run of the base
}

TEST(GridTest, RefusesEmptyAndHugeGrids) {
  EXPECT_THAT(ErrorOf([] { PointCount({{"a.x", {}}}); }), HasSubstr("'a.x' has no values"));
  const Axis thousand{"a.x", std::vector<std::string>(1000, "1")};
  EXPECT_THAT(ErrorOf([&] {
                PointCount({thousand, {"b.y", thousand.values}, {"c.z", {"1", "2"}}});
              }),
              HasSubstr("more than"));
}

RC_GTEST_PROP(GridProperty, EveryCombinationExactlyOnce, ()) {
  const int n_axes = *rc::gen::inRange(0, 4);
  std::vector<Axis> axes;
  for (int a = 0; a < n_axes; ++a) {
    Axis axis{"s.k" + std::to_string(a), {}};
    const int n = *rc::gen::inRange(1, 5);
    for (int v = 0; v < n; ++v) axis.values.push_back(std::to_string(v));
    axes.push_back(axis);
  }
  std::set<Settings> seen;
  for (size_t i = 0; i < PointCount(axes); ++i) seen.insert(PointSettings(axes, i));
  RC_ASSERT(seen.size() == PointCount(axes));
}

TEST(SettingsTest, NoSettingsGiveTheFilesExactly) {
  const PointConfig c = ApplySettings(Base(), {});
  const RobotDescription d = LoadRobotDescription(DefaultConfigPath());
  EXPECT_EQ(c.robot.link_m, d.link_m);
  EXPECT_EQ(c.robot.gait.stride_m, d.gait.stride_m);
  EXPECT_EQ(c.sim.physics_rate_hz, sim::LoadSimConfig(sim::DefaultSimConfigPath()).physics_rate_hz);
}

TEST(SettingsTest, EditedTomlReadsBackEveryValueExactly) {
  // An edit rewrites the whole file (toml++ prints 17 digits): nothing else may move.
  const RobotDescription d = LoadRobotDescription(DefaultConfigPath());
  const PointConfig c = ApplySettings(Base(), {{"gait.k_max", "12"}, {"sim.seed", "7"}});
  EXPECT_EQ(c.robot.gait.k_max, 12);
  EXPECT_EQ(c.robot.link_m, d.link_m);
  EXPECT_EQ(c.robot.foot_radius_m, d.foot_radius_m);
  EXPECT_EQ(c.robot.body_inertia_kg_m2, d.body_inertia_kg_m2);
  EXPECT_EQ(c.robot.home_rad, d.home_rad);
  EXPECT_EQ(c.robot.servo.no_load_speed_rad_s, d.servo.no_load_speed_rad_s);
  EXPECT_EQ(c.robot.gait.foot_height_m, d.gait.foot_height_m);
  const sim::SimConfig s = sim::LoadSimConfig(sim::DefaultSimConfigPath());
  EXPECT_EQ(c.sim.seed, 7u);
  EXPECT_EQ(c.sim.cfm, s.cfm);
  EXPECT_EQ(c.sim.contact_stiffness, s.contact_stiffness);
  EXPECT_EQ(c.sim.origin_latitude_deg, s.origin_latitude_deg);
}

TEST(SettingsTest, EachKeyGoesWhereItsNameSays) {
  const PointConfig c = ApplySettings(Base(), {{"gait.stride", "0.03"},
                                               {"gait.foot_height", "0.0125"},
                                               {"gait.name", "\"tripod\""},
                                               {"sim.physics.rate", "250"},
                                               {"servo.position_p_gain", "800"},
                                               {"controller.touchdown_timeout", "0"},
                                               {"controller.recentre", "false"},
                                               {"controller.ik_mode", "\"open\""}});
  EXPECT_EQ(c.robot.gait.stride_m, 0.03);
  EXPECT_EQ(c.robot.gait.foot_height_m, 0.0125);
  EXPECT_EQ(c.robot.gait.name, "tripod");
  EXPECT_EQ(c.robot.servo.position_p_gain, 800);
  EXPECT_EQ(c.sim.physics_rate_hz, 250.0);
  EXPECT_EQ(c.controller.core.gait.stride_m, 0.03);  // the controller is built from the robot
  EXPECT_EQ(c.controller.core.touchdown_timeout_ticks, 0);
  EXPECT_FALSE(c.controller.core.recentre);
  EXPECT_EQ(c.controller.core.ik_mode, gait::IkMode::kOpenLoop);
}

TEST(SettingsTest, AnAbsentSimKeyIsAdded) {
  ConfigTexts base = Base();
  base.sim_toml = "";  // every sim key optional: the defaults
  const PointConfig c = ApplySettings(base, {{"sim.contact.damping", "300"}});
  EXPECT_EQ(c.sim.contact_damping, 300.0);
}

TEST(SettingsTest, BadKeysAndValuesAreRefusedByName) {
  EXPECT_THAT(ErrorOf([] {
                ApplySettings(Base(), {{"gait.strid", "0.03"}});
              }),
              HasSubstr("gait.strid"));
  EXPECT_THAT(ErrorOf([] {
                ApplySettings(Base(), {{"gait.stride", "-0.03"}});
              }),
              HasSubstr("gait.stride"));
  EXPECT_THAT(ErrorOf([] {
                ApplySettings(Base(), {{"gait.k_max", "2.5"}});
              }),
              HasSubstr("gait.k_max"));
  EXPECT_THAT(ErrorOf([] {
                ApplySettings(Base(), {{"gait.name", "\"hop\""}});
              }),
              HasSubstr("gait.name"));
  EXPECT_THAT(ErrorOf([] {
                ApplySettings(Base(), {{"sim.physics.rat", "100"}});
              }),
              HasSubstr("sim.physics.rat"));
  EXPECT_THAT(ErrorOf([] {
                ApplySettings(Base(), {{"sim.physics.rate", "1"}});
              }),
              HasSubstr("sim.physics.rate"));
  EXPECT_THAT(ErrorOf([] {
                ApplySettings(Base(), {{"gait.stride.x", "1"}});
              }),
              HasSubstr("gait.stride is not a table"));
  EXPECT_THAT(ErrorOf([] {
                ApplySettings(Base(), {{"controller.deadband", "1"}});
              }),
              HasSubstr("controller.deadband"));
  EXPECT_THAT(ErrorOf([] {
                ApplySettings(Base(), {{"controller.recentre", "1"}});
              }),
              HasSubstr("controller.recentre"));
  EXPECT_THAT(ErrorOf([] {
                ApplySettings(Base(), {{"controller.touchdown_timeout", "nan"}});
              }),
              HasSubstr("controller.touchdown_timeout"));
}

}  // namespace
}  // namespace hexapod::sweep
