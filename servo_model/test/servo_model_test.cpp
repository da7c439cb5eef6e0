#include "servo_model/servo_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hexapod::servo_model {
namespace {

// The XL430-W250 with its factory gains (Params' defaults).
Params Xl430() { return Params{}; }

State RunFor(const Params& p, double goal, double load, double t, State s) {
  Step(p, goal, load, t, &s);
  return s;
}

TEST(ServoModel, ParamsComeFromTheDescription) {
  const RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  const Params p = Params::FromDescription(robot, 1);
  EXPECT_EQ(p.p_gain, robot.servo.position_p_gain);
  EXPECT_EQ(p.d_gain, robot.servo.position_d_gain);
  EXPECT_EQ(p.pwm_limit, 885);
  EXPECT_DOUBLE_EQ(p.stall_torque_nm, 1.4);
  EXPECT_DOUBLE_EQ(p.min_rad, robot.joint_min_rad[1]);
  // Params' defaults are the factory's.
  EXPECT_EQ(Xl430().p_gain, 640);
  EXPECT_EQ(Xl430().i_gain, 0);
  EXPECT_EQ(Xl430().d_gain, 4000);
}

// Compliance: at rest under a load, duty = load / stall, so with KPP = 640 / 128 = 5 PWM
// units per pulse the error is 885 * 0.5 / (1.4 * 5) = 63.2 pulses.
TEST(ServoModel, SteadyErrorUnderALoadIsTheFinitePositionGainsCompliance) {
  const Params p = Xl430();
  const State s = RunFor(p, 0.0, -0.5, 2.0, AtRest(0.0));
  const double expected_pulses = 885 * 0.5 / (1.4 * 5.0);
  EXPECT_NEAR(-s.output_rad * p.TicksPerRad(), expected_pulses, 1.0);
  EXPECT_NEAR(s.torque_nm, 0.5, 1e-12);
  EXPECT_EQ(PresentLoad(p, s.torque_nm), 357);  // 1000 * 0.5 / 1.4
  EXPECT_NEAR(LoadToNm(p, 357), 0.4998, 1e-12);
}

TEST(ServoModel, FarGoalRunsAtTheNoLoadSpeed) {
  const Params p = Xl430();
  const State s = RunFor(p, 2.0, 0.0, 0.1, AtRest(0.0));
  EXPECT_DOUBLE_EQ(s.pwm, 885);
  EXPECT_NEAR(s.velocity_rad_s, 5.969, 1e-9);
  EXPECT_NEAR(s.output_rad, 5.969 * 0.1, 0.01);  // less the backlash and the first samples
}

TEST(ServoModel, PwmLimitAndLoadSlowItOnTheTorqueSpeedLine) {
  Params p = Xl430();
  p.pwm_limit = 442;  // 50 % duty: half the no-load speed
  EXPECT_NEAR(RunFor(p, 2.0, 0.0, 0.1, AtRest(0.0)).velocity_rad_s, 5.969 * 442 / 885, 1e-9);
  p.pwm_limit = 885;  // full duty against half the stall torque: half speed
  const State s = RunFor(p, 2.0, -0.7, 0.1, AtRest(0.0));
  EXPECT_NEAR(s.velocity_rad_s, 5.969 * 0.5, 1e-9);
  // A load beyond the stall torque back-drives it; the motor's torque stays at stall.
  const State over = RunFor(p, 0.0, -2.0, 0.1, AtRest(0.0));
  EXPECT_LT(over.velocity_rad_s, 0.0);
  EXPECT_DOUBLE_EQ(over.torque_nm, 1.4);
  EXPECT_EQ(PresentLoad(p, over.torque_nm), 1000);
  EXPECT_EQ(PresentLoad(p, -5.0), -1000);
}

TEST(ServoModel, ReversalCrossesTheBacklashBeforeTheOutputMoves) {
  const Params p = Xl430();
  // Driven up to 0.1 rad, unloaded: the motor side leads, within half the backlash.
  State s = RunFor(p, 0.1, 0.0, 1.0, AtRest(0.0));
  EXPECT_GT(s.motor_rad - s.output_rad, 0.0);
  EXPECT_LE(s.motor_rad - s.output_rad, 0.5 * p.backlash_rad + 1e-12);
  const double held = s.output_rad;
  // Back to 0: for the first millisecond (5.969 rad/s * 1 ms = 0.006 > 0.00436 rad of gap,
  // less at the start) only the motor moves.
  s = RunFor(p, 0.0, 0.0, 0.0005, s);
  EXPECT_DOUBLE_EQ(s.output_rad, held);
  EXPECT_LT(s.motor_rad, held + 0.5 * p.backlash_rad);
  s = RunFor(p, 0.0, 0.0, 1.0, s);
  EXPECT_NEAR(s.output_rad, 0.0, p.ResolutionRad());
  // Under a load the output rests on the loaded flank.
  s = RunFor(p, 0.0, -0.3, 0.5, s);
  EXPECT_NEAR(s.output_rad - s.motor_rad, 0.5 * p.backlash_rad, 1e-9);
}

TEST(ServoModel, StepsOfAnyLengthGiveTheSameResponse) {
  const Params p = Xl430();
  State a = AtRest(0.0), b = AtRest(0.0);
  for (int i = 0; i < 100; ++i) Step(p, 0.3, -0.2, 0.01, &a);      // the simulator's 100 Hz
  for (int i = 0; i < 10000; ++i) Step(p, 0.3, -0.2, 0.0001, &b);  // 100 us bus packets
  EXPECT_NEAR(a.output_rad, b.output_rad, 1e-12);
  EXPECT_NEAR(a.output_rad, 0.3 - 885 * 0.2 / (1.4 * 5.0) / p.TicksPerRad(), 2 * p.ResolutionRad());
}

TEST(ServoModel, GoalIsClampedAndQuantised) {
  const Params p = Xl430();
  bool clamped = false;
  EXPECT_LE(Goal(10.0, p, &clamped), p.max_rad);
  EXPECT_TRUE(clamped);
  const double g = Goal(0.3001, p, &clamped);
  EXPECT_FALSE(clamped);
  EXPECT_NEAR(g * p.TicksPerRad(), std::round(g * p.TicksPerRad()), 1e-9);
  EXPECT_DOUBLE_EQ(QuantiseToTicks(0.6 * p.ResolutionRad(), p.ResolutionRad()), p.ResolutionRad());
}

TEST(ServoModel, NonFiniteInputsChangeNothing) {
  const Params p = Xl430();
  State s = AtRest(0.2);
  Step(p, std::nan(""), 0.0, 0.01, &s);
  EXPECT_DOUBLE_EQ(s.output_rad, 0.2);
  Step(p, 0.2, std::nan(""), 0.01, &s);
  EXPECT_TRUE(std::isfinite(s.output_rad));
}

}  // namespace
}  // namespace hexapod::servo_model
