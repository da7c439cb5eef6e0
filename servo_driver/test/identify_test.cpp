// Tests the pure part of hexapod-servo --identify (identify_plan.h, identify_fit.h): the
// plan's goals, the joint list, and the fitter recovering known parameters from responses
// generated with servo_model::Step itself.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "servo_driver/identify_fit.h"
#include "servo_driver/identify_plan.h"

namespace hexapod::servo::identify {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return robot;
}

const Calibration& Cal() {
  static const Calibration cal = LoadCalibration(DefaultCalibrationPath(), Robot());
  return cal;
}

// What the shell records from a servo that is `truth`: it follows the plan from `start_ticks`
// in `direction`, writes a goal when its tick changes and reads the position after it, one
// bus transaction every 150..350 us (a deterministic jitter).
Record Synthesise(const servo_model::Params& truth, const Plan& plan, int start_ticks,
                  int direction, double motor_side) {
  Record r;
  const double tpr = truth.TicksPerRad();
  servo_model::State s = servo_model::AtRest(start_ticks / tpr);
  s.motor_rad += motor_side * 0.5 * truth.backlash_rad;  // wherever the gear was left
  double goal = start_ticks / tpr;
  int64_t t = 1000000, last_goal = start_ticks;
  uint32_t lcg = 12345;
  const int64_t t0 = t;
  r.fit_from_us = t0 + std::llround(plan.fit_from_s * 1e6);
  auto advance = [&](int64_t dt) {
    servo_model::Step(truth, goal, 0, dt * 1e-6, &s);
    t += dt;
  };
  while (t - t0 < plan.duration_s * 1e6) {
    const int64_t ticks =
        start_ticks + direction * std::llround(GoalOffsetAt(plan, (t - t0) * 1e-6) * tpr);
    lcg = lcg * 1103515245u + 12345u;
    const int64_t gap = 150 + (lcg >> 16) % 200;
    if (ticks != last_goal) {
      last_goal = ticks;
      r.goals.push_back({t, ticks});
      goal = ticks / tpr;
      advance(gap / 2);
    }
    r.positions.push_back({t, std::llround(s.output_rad * tpr)});
    advance(gap);
  }
  return r;
}

servo_model::Params Truth(double speed, int p_gain, double backlash) {
  servo_model::Params p;  // the XL430 defaults: D 4000, 4 kHz
  p.no_load_speed_rad_s = speed;
  p.p_gain = p_gain;
  p.backlash_rad = backlash;
  return p;
}

void ExpectRecovered(const servo_model::Params& truth, int direction, double motor_side) {
  const Plan plan = MakePlan(PlanSettings{});
  const Record r = Synthesise(truth, plan, 2048, direction, motor_side);
  servo_model::Params start = truth;  // the table's gains, the description's rate
  start.no_load_speed_rad_s = 5.969;
  start.p_gain = 640;
  start.backlash_rad = 0.00436;
  const FitResult fit = Fit(r, start);
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.params.no_load_speed_rad_s, truth.no_load_speed_rad_s,
              0.02 * truth.no_load_speed_rad_s);
  EXPECT_NEAR(fit.params.p_gain, truth.p_gain, 0.02 * truth.p_gain);
  // The play is a few ticks: the factory 0.00436 rad is 2.8, found within 7 %.
  EXPECT_NEAR(fit.params.backlash_rad, truth.backlash_rad, 0.08 * truth.backlash_rad);
  // Within an encoder tick (rad) of the reads; a wrong start's guess is far worse.
  EXPECT_LT(fit.rms_rad, 1.0 / truth.TicksPerRad());
  if (start.p_gain != truth.p_gain) {
    EXPECT_GT(RmsError(r, start), 3 * fit.rms_rad);
  }
  EXPECT_GT(fit.samples, 10000);
}

TEST(IdentifyFitTest, RecoversTheEmulatorTestServo) {
  ExpectRecovered(Truth(5.0, 1200, 0.008), 1, 0);
}

TEST(IdentifyFitTest, RecoversAFactoryServoMovingDown) {
  ExpectRecovered(Truth(5.969, 640, 0.00436), -1, 1);
}

TEST(IdentifyFitTest, RecoversAStiffFastServoWithMuchPlay) {
  ExpectRecovered(Truth(7.5, 2000, 0.015), 1, -1);
}

TEST(IdentifyFitTest, SimulateReproducesTheTruthExactly) {
  const servo_model::Params truth = Truth(5.0, 1200, 0.008);
  const Record r = Synthesise(truth, MakePlan(PlanSettings{}), 2048, 1, -1);
  // Scored from fit_from on, after the first move set the gear's flank: within rounding.
  EXPECT_LT(RmsError(r, truth), 0.5 / truth.TicksPerRad());
}

TEST(IdentifyFitTest, TooFewSamplesIsNotAFit) {
  Record r;
  r.positions = {{0, 2048}, {1000, 2049}};
  const FitResult fit = Fit(r, servo_model::Params{});
  EXPECT_FALSE(fit.ok);
  EXPECT_EQ(fit.params.p_gain, servo_model::Params{}.p_gain);
  EXPECT_TRUE(Simulate(Record{}, servo_model::Params{}).empty());
}

TEST(IdentifyPlanTest, GoalsStayWithinTheSpanAndEndAtZero) {
  const PlanSettings s;
  ASSERT_EQ(CheckSettings(s), "");
  const Plan p = MakePlan(s);
  EXPECT_DOUBLE_EQ(p.span_rad, s.large_step_rad);
  EXPECT_GT(p.fit_from_s, 0.1);
  for (double t = -1; t < p.duration_s + 1; t += 0.001) {
    const double g = GoalOffsetAt(p, t);
    EXPECT_GE(g, 0);
    EXPECT_LE(g, p.span_rad);
  }
  EXPECT_EQ(GoalOffsetAt(p, p.duration_s + 1), 0);
  EXPECT_DOUBLE_EQ(GoalOffsetAt(p, 0.2), s.small_step_rad);  // the first step at 0.1 s
  EXPECT_LT(p.duration_s, 10);
}

TEST(IdentifyPlanTest, BadSettingsAreRefused) {
  PlanSettings s;
  s.hold_s = 0;
  EXPECT_NE(CheckSettings(s), "");
  s = PlanSettings{};
  s.large_step_rad = NAN;
  EXPECT_NE(CheckSettings(s), "");
  s = PlanSettings{};
  s.small_step_rad = 0.3;
  EXPECT_NE(CheckSettings(s), "");
}

TEST(IdentifyPlanTest, DirectionHasRoomOrIsZero) {
  EXPECT_EQ(ChooseDirection(0, 0.4, -0.7, 0.7), 1);
  EXPECT_EQ(ChooseDirection(0.5, 0.4, -0.7, 0.7), -1);
  EXPECT_EQ(ChooseDirection(0, 0.8, -0.7, 0.7), 0);
  EXPECT_EQ(ChooseDirection(0.8, 0.1, -0.7, 0.7), 0);  // outside its limits
  EXPECT_EQ(ChooseDirection(NAN, 0.1, -0.7, 0.7), 0);
}

TEST(IdentifyPlanTest, JointsByIdOrName) {
  std::string error;
  const auto j = ParseJoints("1, leg2.knee,leg6_ankle", Cal(), &error);
  ASSERT_TRUE(j) << error;
  EXPECT_EQ(*j, (std::vector<int>{0, 4, 17}));
  for (const char* bad : {"", "1,,2", "0", "19", "999999999999", "leg7.hip", "1,leg1.hip", "x"}) {
    error.clear();
    EXPECT_FALSE(ParseJoints(bad, Cal(), &error)) << bad;
    EXPECT_NE(error, "") << bad;
  }
}

}  // namespace
}  // namespace hexapod::servo::identify
