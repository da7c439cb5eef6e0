// Tests servo_driver/driver.cpp against the emulated servos in memory (InMemoryBus):
// start-up, bumpless takeover, the cycle, and each safety rule. Deterministic: the test
// owns the clock, and the bus advances it by the wire time of every byte at 1 Mbps.

#include "servo_driver/driver.h"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "servo_driver/control_table.h"
#include "servo_driver/emulator/in_memory_bus.h"

namespace hexapod::servo {
namespace {

namespace xl = xl430;

const RobotDescription& Robot() {
  static const RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return robot;
}
const Calibration& Cal() {
  static const Calibration cal = LoadCalibration(DefaultCalibrationPath(), Robot());
  return cal;
}

PerJoint Home() { return UniformPose(Robot().home_rad); }

// Servos power up spread around their centres (as a robot lying on the floor would).
std::vector<int> StartTicks() {
  std::vector<int> t;
  for (int j = 0; j < kNumJoints; ++j) t.push_back(2048 + 40 * ((j % 5) - 2));
  return t;
}

class DriverTest : public ::testing::Test {
 protected:
  explicit DriverTest(DriverConfig config = {}, Calibration cal = Cal())
      : config_(config), cal_(std::move(cal)) {}

  void SetUp() override {
    emu_ =
        std::make_unique<emu::EmulatedServos>(Cal().Ids(), emu::ServoModel{}, now_, StartTicks());
    bus_ = std::make_unique<emu::InMemoryBus>(emu_.get(), &now_, 1000000);
    BusTiming timing;
    timing.margin_us = 2000;
    driver_ = std::make_unique<ServoDriver>(Robot(), cal_, config_, *bus_, timing);
  }

  // Advances to the next 10 ms cycle (100 Hz), optionally commanding `q` first.
  CycleOutput Step(const std::array<double, kNumJoints>* q = nullptr, bool torque = true) {
    now_ = next_;
    next_ += 10000;
    if (q) {
      JointCommand c;
      c.tick = ++tick_;
      c.position = *q;
      c.torque_enable = torque;
      driver_->OnCommand(c, now_);
    }
    CycleOutput out = driver_->Cycle(now_);
    for (auto& e : out.events) events_.push_back(e);
    return out;
  }
  CycleOutput Run(double seconds, const std::array<double, kNumJoints>* q = nullptr) {
    CycleOutput out;
    for (int i = 0; i < static_cast<int>(seconds * 100); ++i) out = Step(q);
    return out;
  }
  int64_t GoalTicks(int joint) {
    return emu_->Servo(Cal().joints[joint].id)->Get(xl::kGoalPosition);
  }
  int64_t Torque(int joint) { return emu_->Servo(Cal().joints[joint].id)->Get(xl::kTorqueEnable); }
  DriverState State() { return driver_->status().state; }
  bool HasEvent(const std::string& part) {
    for (auto& e : events_) {
      if (e.find(part) != std::string::npos) return true;
    }
    return false;
  }

  DriverConfig config_;
  Calibration cal_;
  int64_t now_ = 0;
  int64_t next_ = 0;
  int64_t tick_ = 0;
  std::unique_ptr<emu::EmulatedServos> emu_;
  std::unique_ptr<emu::InMemoryBus> bus_;
  std::unique_ptr<ServoDriver> driver_;
  std::vector<std::string> events_;
};

TEST_F(DriverTest, StartUpEnablesTorqueAtThePresentPoseAndArmsTheWatchdog) {
  Step();
  EXPECT_TRUE(driver_->status().port_open);
  EXPECT_TRUE(driver_->status().torque_enabled);
  EXPECT_EQ(State(), DriverState::kHolding);  // no commands yet
  const auto start = StartTicks();
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_EQ(Torque(j), 1) << j;
    EXPECT_EQ(GoalTicks(j), start[j]) << j;  // bumpless: goal = where it was
    EXPECT_EQ(emu_->Servo(Cal().joints[j].id)->Get(xl::kBusWatchdog), 25);
    EXPECT_EQ(emu_->Servo(Cal().joints[j].id)->Get(xl::kReturnDelayTime), 0);
  }
  // The next cycle reads feedback: radians of the present ticks.
  const CycleOutput out = Step();
  for (int j = 0; j < kNumJoints; ++j) {
    ASSERT_TRUE(out.feedback.valid[j]) << j;
    EXPECT_DOUBLE_EQ(out.feedback.position[j], Cal().joints[j].TicksToRad(start[j]));
  }
}

TEST_F(DriverTest, BumplessRampThenTrackingReachesTheServosAsTheRightTicks) {
  Step();
  const auto home = Home();
  const auto start = StartTicks();
  std::vector<double> first_goal(kNumJoints);
  Step(&home);
  EXPECT_EQ(State(), DriverState::kRamping);
  Step(&home);
  // After one 10 ms cycle of a 2 s ramp, every goal moved at most the speed limit's step.
  const double max_step_ticks =
      Robot().servo.no_load_speed_rad_s * 0.010 * Cal().joints[0].ticks_per_rad;
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_LE(std::abs(GoalTicks(j) - start[j]), max_step_ticks + 1) << j;
  }
  Run(2.1, &home);
  EXPECT_EQ(State(), DriverState::kTracking);
  EXPECT_TRUE(HasEvent("ramp done"));
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_EQ(GoalTicks(j), Cal().joints[j].RadToTicks(home[j])) << j;
  }
  // A new command reaches the servos in the very next cycle's Sync Write.
  auto q = home;
  q[JointIndex(2, 1)] += 0.02;
  const CycleOutput out = Step(&q);
  EXPECT_EQ(GoalTicks(JointIndex(2, 1)),
            Cal().joints[JointIndex(2, 1)].RadToTicks(q[JointIndex(2, 1)]));
  EXPECT_EQ(out.feedback.cmd_tick, tick_);
  // Sampled after the Sync Write, within the same cycle: the Sync Read request's wire time
  // (about 40 bytes at 1 Mbaud, 0.4 ms) apart.
  EXPECT_GT(out.feedback.sample_offset_us, 0);
  EXPECT_LT(out.feedback.sample_offset_us, 1000);
  // Without a new command, the next sample is one 10 ms cycle later, less the Sync Write
  // that this cycle does not send (about 100 bytes, 1 ms).
  const CycleOutput later = Step();
  EXPECT_EQ(later.feedback.cmd_tick, tick_);
  EXPECT_NEAR(later.feedback.sample_offset_us - out.feedback.sample_offset_us, 10000, 1500);
  // Feedback converges to the command in radians (within one tick).
  const CycleOutput settled = Run(1.0, &q);
  for (int j = 0; j < kNumJoints; ++j) {
    ASSERT_TRUE(settled.feedback.valid[j]);
    EXPECT_NEAR(settled.feedback.position[j], q[j], 1.0 / Cal().joints[j].ticks_per_rad) << j;
    EXPECT_NEAR(settled.feedback.velocity[j], 0.0, 0.05) << j;
  }
}

TEST_F(DriverTest, SaysWhichCycleDoesTheSlowReadsAndWhenItSampled) {
  const auto home = Home();
  Run(2.5, &home);
  ASSERT_EQ(State(), DriverState::kTracking);
  events_.clear();
  int slow = 0;
  for (int i = 0; i < 30; ++i) {
    const bool predicted = driver_->NextCycleIsSlow();
    const int64_t cycle_start = next_;
    const CycleOutput out = Step(&home);
    // Without events a status is due exactly on the slow-read cycles.
    ASSERT_TRUE(out.events.empty());
    EXPECT_EQ(out.status_due, predicted) << i;
    slow += predicted;
    // Sampled on the bus clock within this cycle, the sample offset after the write.
    EXPECT_GT(out.feedback.sampled_us, cycle_start);
    EXPECT_LT(out.feedback.sampled_us, cycle_start + 10000);
    EXPECT_GE(out.feedback.sampled_us - out.feedback.sample_offset_us, cycle_start);
  }
  EXPECT_EQ(slow, 3);  // every 10th
}

TEST_F(DriverTest, CommandsStopThenHoldThenResumeWithARamp) {
  const auto home = Home();
  Run(3.0, &home);
  ASSERT_EQ(State(), DriverState::kTracking);
  std::vector<int64_t> held;
  for (int j = 0; j < kNumJoints; ++j) held.push_back(GoalTicks(j));
  Run(0.5);  // no commands: 0.25 s timeout
  EXPECT_EQ(State(), DriverState::kHolding);
  EXPECT_TRUE(HasEvent("holding the last goal"));
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_EQ(GoalTicks(j), held[j]);
    EXPECT_EQ(Torque(j), 1);
  }
  auto q = home;
  q[0] = 0.3;
  Step(&q);
  EXPECT_EQ(State(), DriverState::kRamping);
  Run(2.2, &q);
  EXPECT_EQ(State(), DriverState::kTracking);
  EXPECT_EQ(GoalTicks(0), Cal().joints[0].RadToTicks(0.3));
}

class DriverTorqueOffTimeoutTest : public DriverTest {
 protected:
  static DriverConfig Config() {
    DriverConfig c;
    c.timeout_action = TimeoutAction::kTorqueOff;
    return c;
  }
  DriverTorqueOffTimeoutTest() : DriverTest(Config()) {}
};

TEST_F(DriverTorqueOffTimeoutTest, TimeoutCutsTorqueAndResumeRestartsBumplessly) {
  const auto home = Home();
  Run(3.0, &home);
  Run(0.5);
  EXPECT_EQ(State(), DriverState::kTorqueOff);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(Torque(j), 0);
  Run(0.6, &home);  // start-up again, then ramp
  EXPECT_TRUE(HasEvent("commands resumed after a timeout"));
  EXPECT_EQ(State(), DriverState::kRamping);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(Torque(j), 1);
}

TEST_F(DriverTest, EstopCutsTorqueAndReleaseRestarts) {
  const auto home = Home();
  Run(3.0, &home);
  Step(&home, /*torque=*/false);
  EXPECT_EQ(State(), DriverState::kEstop);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(Torque(j), 0);
  // Even a NaN command with torque_enable = false is an e-stop, never rejected.
  auto nan = home;
  nan[3] = std::nan("");
  Step(&nan, false);
  EXPECT_EQ(State(), DriverState::kEstop);
  Step(&home);  // release
  EXPECT_TRUE(HasEvent("e-stop released"));
  Run(0.1, &home);
  EXPECT_EQ(State(), DriverState::kRamping);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(Torque(j), 1);
}

TEST_F(DriverTest, BadCommandsNeverReachTheServos) {
  const auto home = Home();
  Run(3.0, &home);
  auto q = home;
  q[5] = std::numeric_limits<double>::infinity();
  const int64_t before = GoalTicks(5);
  Step(&q);
  EXPECT_EQ(driver_->status().commands_rejected, 1);
  EXPECT_EQ(GoalTicks(5), before);
  q[5] = 50.0;  // far beyond the ankle's limit: not the controller's command, refused whole
  q[0] = 0.1;
  Step(&q);
  EXPECT_EQ(driver_->status().commands_rejected, 2);
  EXPECT_EQ(driver_->status().commands_clamped, 0);
  Run(1.0);
  EXPECT_EQ(GoalTicks(5), before);
  EXPECT_EQ(GoalTicks(0), Cal().joints[0].RadToTicks(home[0]));
  // The first rejection is reported with its reason, then every 100th.
  EXPECT_TRUE(HasEvent("leg2.ankle is not finite (1 rejected so far)"));
}

// A robot whose leg 2 ankle is calibrated short of the description's limit (1.2 rad).
class DriverNarrowCalibrationTest : public DriverTest {
 protected:
  static Calibration Narrow() {
    Calibration c = Cal();
    c.joints[5].max_rad = 1.0;
    return c;
  }
  DriverNarrowCalibrationTest() : DriverTest(DriverConfig{}, Narrow()) {}
};

TEST_F(DriverNarrowCalibrationTest, ACommandWithinTheDescriptionButBeyondTheCalibrationIsClamped) {
  const auto home = Home();
  Run(3.0, &home);
  auto q = home;
  q[5] = 1.15;  // within the description's 1.2, beyond this servo's calibrated 1.0
  Run(2.0, &q);
  EXPECT_EQ(driver_->status().commands_rejected, 0);
  EXPECT_GE(driver_->status().commands_clamped, 1);
  EXPECT_EQ(GoalTicks(5), cal_.joints[5].RadToTicks(1.0));
}

RC_GTEST_PROP(DriverProperty, GoalsStayInsideTheLimitsWhateverIsCommanded, ()) {
  int64_t now = 0;
  emu::EmulatedServos servos(Cal().Ids(), emu::ServoModel{}, now);
  emu::InMemoryBus bus(&servos, &now, 1000000);
  ServoDriver driver(Robot(), Cal(), DriverConfig{}, bus, BusTiming{});
  const int steps = *rc::gen::inRange(1, 60);
  for (int i = 0; i < steps; ++i) {
    now += *rc::gen::inRange(0, 200000);
    if (*rc::gen::arbitrary<bool>()) {
      JointCommand c;
      c.tick = i;
      c.torque_enable = *rc::gen::weightedElement<bool>({{9, true}, {1, false}});
      for (auto& p : c.position) {
        p = *rc::gen::oneOf(
            rc::gen::just(std::nan("")), rc::gen::just(1e300),
            rc::gen::map(rc::gen::inRange(-4000, 4000), [](int v) { return v / 1000.0; }));
      }
      driver.OnCommand(c, now);
    }
    driver.Cycle(now);
    for (int j = 0; j < kNumJoints; ++j) {
      const auto& cal = Cal().joints[j];
      const int64_t goal = servos.Servo(cal.id)->Get(xl::kGoalPosition);
      const int64_t a = cal.RadToTicks(cal.min_rad), b = cal.RadToTicks(cal.max_rad);
      RC_ASSERT(goal >= std::min(a, b));
      RC_ASSERT(goal <= std::max(a, b));
    }
  }
}

TEST_F(DriverTest, ServoThatStopsAnsweringIsInvalidThenLostThenHolds) {
  const auto home = Home();
  Run(3.0, &home);
  const int j = JointIndex(3, 2);  // leg 4 ankle, id 12
  emu_->FaultsOf(12)->silent = true;
  const CycleOutput out = Step(&home);
  EXPECT_FALSE(out.feedback.valid[j]);
  for (int k = 0; k < kNumJoints; ++k) {
    if (k != j) {
      EXPECT_TRUE(out.feedback.valid[k]) << k;
    }
  }
  EXPECT_GE(driver_->status().counters.timeouts, 1);
  Run(0.1, &home);
  EXPECT_TRUE(driver_->status().servos[j].lost);
  EXPECT_TRUE(HasEvent("servo 12 (leg4.ankle) lost"));
  EXPECT_EQ(State(), DriverState::kHolding);  // fault action: hold
  EXPECT_TRUE(driver_->status().fault_latched);
  // Back on the bus: answers again, but the fault stays latched until an e-stop cycle.
  emu_->FaultsOf(12)->silent = false;
  Run(0.3, &home);
  EXPECT_TRUE(HasEvent("answers again"));
  EXPECT_EQ(State(), DriverState::kHolding);
  Step(&home, false);
  Run(0.1, &home);
  Run(2.5, &home);
  EXPECT_EQ(State(), DriverState::kTracking);
  EXPECT_FALSE(driver_->status().fault_latched);
}

TEST_F(DriverTest, BadCrcReplyIsCountedAndThatJointInvalidForOneCycle) {
  const auto home = Home();
  Run(3.0, &home);
  const int64_t crc_before = driver_->status().counters.crc_errors;
  emu_->FaultsOf(5)->bad_crc = 1;
  const CycleOutput bad = Step(&home);
  EXPECT_FALSE(bad.feedback.valid[4]);
  EXPECT_EQ(driver_->status().counters.crc_errors, crc_before + 1);
  const CycleOutput good = Step(&home);
  EXPECT_TRUE(good.feedback.valid[4]);
  EXPECT_EQ(State(), DriverState::kTracking);
  // A short reply likewise.
  emu_->FaultsOf(5)->short_replies = 1;
  EXPECT_FALSE(Step(&home).feedback.valid[4]);
  EXPECT_TRUE(Step(&home).feedback.valid[4]);
  // Garbage on the line before the replies does not hide them.
  emu_->InjectGarbage({0x00, 0xFF, 0xFF, 0xFD, 0x00, 0x07, 0xFF, 0xFF});
  const CycleOutput after_noise = Step(&home);
  for (int k = 0; k < kNumJoints; ++k) EXPECT_TRUE(after_noise.feedback.valid[k]) << k;
}

TEST_F(DriverTest, HardwareErrorIsReportedHeldAndClearedByRebootAfterEstop) {
  const auto home = Home();
  Run(3.0, &home);
  emu_->Servo(9)->InjectHardwareError(xl::hw_error::kOverload);
  Run(0.2, &home);
  const int j = Cal().JointOfId(9);
  EXPECT_EQ(driver_->status().servos[j].hardware_error, xl::hw_error::kOverload);
  EXPECT_TRUE(HasEvent("servo 9 (leg3.ankle) hardware error 0x20: overload"));
  EXPECT_EQ(State(), DriverState::kHolding);
  EXPECT_EQ(Torque(j), 0);  // the servo's own shutdown
  Step(&home, false);
  Run(1.5, &home);  // release: reboot, boot time, start-up, ramp
  EXPECT_TRUE(HasEvent("rebooting servo 9"));
  EXPECT_EQ(emu_->Servo(9)->Get(xl::kHardwareErrorStatus), 0);
  EXPECT_EQ(Torque(j), 1);
  Run(2.5, &home);
  EXPECT_EQ(State(), DriverState::kTracking);
}

TEST_F(DriverTest, PortLostIsReportedRetriedAndRecovered) {
  const auto home = Home();
  Run(3.0, &home);
  bus_->set_unplugged(true);
  CycleOutput out = Step(&home);
  out = Step(&home);
  EXPECT_FALSE(driver_->status().port_open);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_FALSE(out.feedback.valid[j]);
  EXPECT_TRUE(HasEvent("port lost"));
  Run(1.0, &home);
  const int64_t errors = driver_->status().counters.port_errors;
  EXPECT_GE(errors, 2);  // the loss and the failed reopen attempts
  bus_->set_unplugged(false);
  Run(0.6, &home);
  EXPECT_TRUE(driver_->status().port_open);
  EXPECT_EQ(State(), DriverState::kRamping);
  Run(2.1, &home);
  EXPECT_EQ(State(), DriverState::kTracking);
}

TEST_F(DriverTest, WatchdogTripAfterADriverStallRestartsBumplessly) {
  const auto home = Home();
  Run(3.0, &home);
  next_ += 1000000;  // the driver stalls for 1 s: the servos' 0.5 s watchdog trips
  Run(0.3, &home);
  EXPECT_TRUE(HasEvent("bus watchdog tripped"));
  Run(2.5, &home);
  EXPECT_EQ(State(), DriverState::kTracking);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_EQ(emu_->Servo(Cal().joints[j].id)->Get(xl::kBusWatchdog), 25);
    EXPECT_EQ(GoalTicks(j), Cal().joints[j].RadToTicks(home[j]));
  }
}

TEST_F(DriverTest, EstopDuringAStartUpThatWaitsForServosCutsTorque) {
  const auto home = Home();
  Run(3.0, &home);
  // The port drops and comes back while servo 17 is off the bus: start-up waits for it,
  // and the other servos still have torque on from before.
  bus_->set_unplugged(true);
  emu_->FaultsOf(17)->silent = true;
  Run(0.2, &home);
  bus_->set_unplugged(false);
  Run(0.6, &home);
  ASSERT_EQ(State(), DriverState::kStarting);
  ASSERT_EQ(Torque(0), 1);
  Step(&home, false);
  EXPECT_EQ(State(), DriverState::kEstop);
  for (int j = 0; j < kNumJoints; ++j) {
    // Servo 17 hears nothing (it keeps whatever it had: the bus watchdog stops it).
    if (Cal().joints[j].id != 17) {
      EXPECT_EQ(Torque(j), 0) << j;
    }
  }
}

TEST_F(DriverTest, MissingServoAtStartUpIsReportedAndWaitedFor) {
  emu_->FaultsOf(17)->silent = true;
  Run(0.1);
  EXPECT_EQ(State(), DriverState::kStarting);
  EXPECT_TRUE(HasEvent("servos not answering: 17 (leg6.knee)"));
  EXPECT_EQ(Torque(0), 0);
  emu_->FaultsOf(17)->silent = false;
  Run(0.6);
  EXPECT_EQ(State(), DriverState::kHolding);
  EXPECT_EQ(Torque(0), 1);
}

}  // namespace
}  // namespace hexapod::servo
