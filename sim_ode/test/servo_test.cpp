// Tests sim_ode/servo.cpp: goal clamping and quantisation, and the rate the position loop
// asks for, the same response at every physics step.

#include "sim_ode/servo.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>

namespace hexapod::sim {
namespace {

ServoParams Knee() {
  const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return ServoParams::FromDescription(d, 1);
}

TEST(ServoTest, ParamsComeFromTheDescription) {
  const ServoParams s = Knee();
  EXPECT_DOUBLE_EQ(s.stall_torque_nm, 1.4);
  EXPECT_DOUBLE_EQ(s.max_speed_rad_s, 5.969);
  EXPECT_DOUBLE_EQ(s.resolution_rad, 2 * std::numbers::pi / 4096);
  EXPECT_DOUBLE_EQ(s.min_rad, -1.20);
  EXPECT_DOUBLE_EQ(s.max_rad, 1.55);
}

TEST(ServoTest, QuantisesToTheNearestTick) {
  const double r = Knee().resolution_rad;
  EXPECT_DOUBLE_EQ(QuantiseToTicks(0.0, r), 0.0);
  EXPECT_DOUBLE_EQ(QuantiseToTicks(0.4 * r, r), 0.0);
  EXPECT_DOUBLE_EQ(QuantiseToTicks(0.6 * r, r), r);
  EXPECT_DOUBLE_EQ(QuantiseToTicks(-100.4 * r, r), -100 * r);
}

RC_GTEST_PROP(ServoTest, GoalIsATickInsideTheLimitsAndNearTheCommand, (int milli)) {
  const ServoParams s = Knee();
  const double cmd = static_cast<double>(milli % 10000) * 1e-3;  // -10 .. 10 rad
  bool clamped = false;
  const double goal = ServoGoal(cmd, s, &clamped);
  RC_ASSERT(goal >= s.min_rad);
  RC_ASSERT(goal <= s.max_rad);
  RC_ASSERT(std::abs(std::remainder(goal, s.resolution_rad)) < 1e-12);
  RC_ASSERT(clamped == (cmd < s.min_rad || cmd > s.max_rad));
  if (!clamped) RC_ASSERT(std::abs(goal - cmd) <= s.resolution_rad / 2 + 1e-15);
  if (clamped) RC_ASSERT(std::abs(goal - std::clamp(cmd, s.min_rad, s.max_rad)) < s.resolution_rad);
}

TEST(ServoTest, VelocityIsProportionalThenSaturates) {
  const ServoParams s = Knee();
  EXPECT_DOUBLE_EQ(ServoVelocity(0.1, 0.0, s), s.gain_per_s * 0.1);
  EXPECT_DOUBLE_EQ(ServoVelocity(0.0, 0.1, s), -s.gain_per_s * 0.1);
  EXPECT_DOUBLE_EQ(ServoVelocity(1.0, 0.0, s), s.max_speed_rad_s);
  EXPECT_DOUBLE_EQ(ServoVelocity(-1.0, 0.0, s), -s.max_speed_rad_s);
  EXPECT_DOUBLE_EQ(ServoVelocity(0.3, 0.3, s), 0.0);
}

TEST(ServoTest, OverAStepTheErrorDecaysAsTheContinuousLoopsWhateverTheStep) {
  // Unsaturated, a step of dt at the commanded rate leaves the error the continuous loop
  // leaves after dt, exp(-gain dt): ten steps of 1 ms end where one step of 10 ms ends.
  const ServoParams s = Knee();
  for (double dt : {0.0005, 0.001, 0.005, 0.01, 0.02}) {
    const double error = 0.01;
    const double after = error - ServoVelocity(error, 0.0, s, dt) * dt;
    EXPECT_NEAR(after, error * std::exp(-s.gain_per_s * dt), 1e-15) << "dt " << dt;
  }
  double angle = 0;
  for (int i = 0; i < 10; ++i) angle += ServoVelocity(0.01, angle, s, 0.001) * 0.001;
  const double one_step = ServoVelocity(0.01, 0.0, s, 0.01) * 0.01;
  EXPECT_NEAR(angle, one_step, 1e-15);
  // The speed limit still holds.
  EXPECT_DOUBLE_EQ(ServoVelocity(1.0, 0.0, s, 0.01), s.max_speed_rad_s);
}

}  // namespace
}  // namespace hexapod::sim
