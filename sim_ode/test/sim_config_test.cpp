// Tests sim_ode/sim_config.cpp: defaults, the shipped file, and clear errors for bad values.

#include "sim_ode/sim_config.h"

#include <gtest/gtest.h>

namespace hexapod::sim {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseSimConfig(text, "test.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SimConfigTest, EmptyFileGivesTheDefaults) {
  const SimConfig c = ParseSimConfig("", "empty");
  EXPECT_EQ(c.seed, SimConfig{}.seed);
  EXPECT_EQ(c.physics_rate_hz, SimConfig{}.physics_rate_hz);
  EXPECT_EQ(c.stepper, SimConfig{}.stepper);
}

TEST(SimConfigTest, ShippedFileHoldsTheDefaults) {
  // sim_ode/config/sim.toml documents the defaults: keep it and SimConfig in step.
  const SimConfig c = LoadSimConfig(DefaultSimConfigPath());
  const SimConfig d;
  EXPECT_EQ(c.seed, d.seed);
  EXPECT_EQ(c.physics_rate_hz, d.physics_rate_hz);
  EXPECT_EQ(c.stepper, d.stepper);
  EXPECT_EQ(c.quickstep_iterations, d.quickstep_iterations);
  EXPECT_EQ(c.quickstep_sor, d.quickstep_sor);
  EXPECT_EQ(c.erp, d.erp);
  EXPECT_EQ(c.cfm, d.cfm);
  EXPECT_EQ(c.contact_stiffness, d.contact_stiffness);
  EXPECT_EQ(c.contact_damping, d.contact_damping);
  EXPECT_EQ(c.max_contacts, d.max_contacts);
  EXPECT_EQ(c.accel.noise, d.accel.noise);
  EXPECT_EQ(c.gyro.noise, d.gyro.noise);
  EXPECT_EQ(c.gps_horizontal.noise, d.gps_horizontal.noise);
  EXPECT_EQ(c.gps_rate_hz, d.gps_rate_hz);
  EXPECT_EQ(c.origin_latitude_deg, d.origin_latitude_deg);
  EXPECT_EQ(c.magnetic_inclination_rad, d.magnetic_inclination_rad);
}

TEST(SimConfigTest, ReadsValues) {
  const SimConfig c = ParseSimConfig(R"(
[sim]
seed = 77
[sim.physics]
rate = 500.0
stepper = "quickstep"
quickstep_iterations = 30
[sim.sensors.gyro]
noise = 0.5
bias = -0.25
)",
                                     "t");
  EXPECT_EQ(c.seed, 77u);
  EXPECT_EQ(c.physics_rate_hz, 500.0);
  EXPECT_EQ(c.stepper, Stepper::kQuickStep);
  EXPECT_EQ(c.quickstep_iterations, 30);
  EXPECT_EQ(c.gyro.noise, 0.5);
  EXPECT_EQ(c.gyro.bias, -0.25);
}

TEST(SimConfigTest, BadValuesNameTheKeyAndTheValue) {
  EXPECT_NE(ErrorOf("[sim.physics]\nrate = -5.0\n").find("sim.physics.rate"), std::string::npos);
  EXPECT_NE(ErrorOf("[sim.physics]\nrate = -5.0\n").find("-5"), std::string::npos);
  EXPECT_NE(ErrorOf("[sim.physics]\nstepper = \"fast\"\n").find("fast"), std::string::npos);
  EXPECT_NE(ErrorOf("[sim]\nseed = \"x\"\n").find("sim.seed"), std::string::npos);
  EXPECT_NE(ErrorOf("[sim.sensors.accel]\nnoise = -1.0\n").find("sim.sensors.accel.noise"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[sim.contact]\nstifness = 5.0\n").find("unknown key"), std::string::npos);
  EXPECT_NE(ErrorOf("[sim.contact]\nmax_contacts = 0\n").find("sim.contact.max_contacts"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[sim\n").find("TOML syntax error"), std::string::npos);
  EXPECT_NE(ErrorOf("sim = 3\n").find("'sim'"), std::string::npos);
  EXPECT_THROW(LoadSimConfig("/nonexistent/sim.toml"), ConfigError);
}

TEST(SimConfigTest, StepsPerControlPeriod) {
  RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  SimConfig c;
  EXPECT_EQ(PhysicsStepsPerControlPeriod(robot, c), 2);  // the default 100 Hz / 50 Hz
  c.physics_rate_hz = 1000;
  EXPECT_EQ(PhysicsStepsPerControlPeriod(robot, c), 20);
  c.physics_rate_hz = 1010;
  EXPECT_EQ(PhysicsStepsPerControlPeriod(robot, c), 20);  // rounded
  c.physics_rate_hz = 10;
  EXPECT_EQ(PhysicsStepsPerControlPeriod(robot, c), 1);  // at least one
}

}  // namespace
}  // namespace hexapod::sim
