// Tests servo_driver/identify_run.cpp on emulated servos in memory (InMemoryBus at 1 Mbps
// wire time): one joint's experiment moves that servo only, within its limits, leaves it as
// found, reads but never writes the gains, and its record fits the emulated parameters;
// servos that cannot be identified are refused before anything moves.

#include "servo_driver/identify_run.h"

#include <gtest/gtest.h>

#include <cmath>

#include "servo_driver/emulator/in_memory_bus.h"

namespace hexapod::servo::identify {
namespace {

namespace xl = hexapod::xl430;

const RobotDescription& Robot() {
  static const RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return robot;
}

const Calibration& Cal() {
  static const Calibration cal = LoadCalibration(DefaultCalibrationPath(), Robot());
  return cal;
}

emu::ServoModel Known() {
  emu::ServoModel m;
  m.servo.no_load_speed_rad_s = 5.0;
  m.servo.p_gain = 1200;
  m.servo.backlash_rad = 0.008;
  m.servo_gains_at_power_up = true;
  return m;
}

struct Bench {
  explicit Bench(const emu::ServoModel& model, int start_ticks = 2048)
      : servos(Cal().Ids(), model, now, std::vector<int>(Cal().Ids().size(), start_ticks)),
        bus(&servos, &now, 1000000),
        client(bus, BusTiming{}) {
    bus.Open(nullptr);
  }
  int64_t now = 1000000;
  emu::EmulatedServos servos;
  emu::InMemoryBus bus;
  BusClient client;
};

TEST(IdentifyRunTest, MovesOneServoAndItsRecordFitsTheServo) {
  Bench b(Known());
  const Plan plan = MakePlan(PlanSettings{});
  JointRun run;
  std::string error;
  const JointCalibration& knee = Cal().joints[1];
  ASSERT_TRUE(RunJoint(b.client, b.bus, knee, plan, &run, &error)) << error;
  EXPECT_EQ(run.table.p, 1200);
  EXPECT_EQ(run.table.d, 4000);
  EXPECT_EQ(run.table.pwm_limit, 885);
  EXPECT_EQ(run.failed, 0);
  EXPECT_GT(run.record.positions.size(), 10000u);
  for (const auto& g : run.record.goals) {
    const double rad = knee.TicksToRad(g.ticks);
    EXPECT_GE(rad, knee.min_rad);
    EXPECT_LE(rad, knee.max_rad);
    EXPECT_LE(std::abs(rad - run.start_rad), plan.span_rad + 1e-3);
  }
  for (const auto& s : b.servos.servos()) {
    if (s.id() == knee.id) continue;  // every other servo untouched: limp where it was
    EXPECT_EQ(s.Get(xl::kTorqueEnable), 0) << int(s.id());
    EXPECT_NEAR(s.position_ticks(), 2048, 0.5) << int(s.id());
  }
  const emu::EmulatedServo& moved = *b.servos.Servo(knee.id);
  EXPECT_EQ(moved.Get(xl::kTorqueEnable), 0);  // as found
  EXPECT_EQ(moved.Get(xl::kPositionPGain), 1200);
  EXPECT_NEAR(moved.position_ticks(), 2048, 3);  // back to the start (within the play)

  const FitResult fit = Fit(run.record, StartParams(Robot(), 1, run.table));
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.params.no_load_speed_rad_s, 5.0, 0.05 * 5.0);
  EXPECT_NEAR(fit.params.p_gain, 1200, 0.05 * 1200);
  EXPECT_NEAR(fit.params.backlash_rad, 0.008, 0.05 * 0.008);
}

TEST(IdentifyRunTest, NoRoomInsideTheLimitsMovesNothing) {
  Bench b(Known());
  PlanSettings s;
  s.large_step_rad = 1.0;  // the hip's limits are +-0.70 rad, it stands at 0
  JointRun run;
  std::string error;
  EXPECT_FALSE(RunJoint(b.client, b.bus, Cal().joints[0], MakePlan(s), &run, &error));
  EXPECT_NE(error.find("no room"), std::string::npos) << error;
  EXPECT_EQ(b.servos.Servo(Cal().joints[0].id)->Get(xl::kTorqueEnable), 0);
}

TEST(IdentifyRunTest, SilentOrFaultyServosAreRefused) {
  Bench b(Known());
  b.servos.FaultsOf(1)->silent = true;
  b.servos.Servo(2)->InjectHardwareError(xl::hw_error::kOverload);
  JointRun run;
  std::string error;
  const Plan plan = MakePlan(PlanSettings{});
  EXPECT_FALSE(RunJoint(b.client, b.bus, Cal().joints[0], plan, &run, &error));
  EXPECT_NE(error.find("does not answer"), std::string::npos) << error;
  EXPECT_FALSE(RunJoint(b.client, b.bus, Cal().joints[1], plan, &run, &error));
  EXPECT_NE(error.find("hardware error"), std::string::npos) << error;
  EXPECT_EQ(b.servos.Servo(2)->Get(xl::kTorqueEnable), 0);
}

}  // namespace
}  // namespace hexapod::servo::identify
