// Tests servo_driver/emulator/emulated_servos.cpp: the fake servos answer Protocol 2.0 like
// XL430s (control table, access rules, dynamics, watchdog) and inject the faults asked for.

#include "servo_driver/emulator/emulated_servos.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hexapod::servo::emu {
namespace {

namespace xl = xl430;
using dxl::Bytes;
using dxl::StreamParser;

std::vector<dxl::Packet> Parse(const Bytes& bytes, int* crc_errors = nullptr) {
  StreamParser parser;
  parser.Feed(bytes);
  std::vector<dxl::Packet> out;
  while (auto e = parser.Next()) {
    if (e->type == StreamParser::EventType::kPacket) out.push_back(e->packet);
    if (e->type == StreamParser::EventType::kCrcError && crc_errors) ++*crc_errors;
  }
  return out;
}

std::vector<uint8_t> Ids18() {
  std::vector<uint8_t> ids;
  for (uint8_t i = 1; i <= 18; ++i) ids.push_back(i);
  return ids;
}

class EmulatedServosTest : public ::testing::Test {
 protected:
  EmulatedServos bus_{Ids18(), ServoModel{}, 0};
  int64_t now_ = 0;

  std::vector<dxl::Packet> Send(const Bytes& packet, int64_t advance_us = 100) {
    now_ += advance_us;
    return Parse(bus_.Receive(packet, now_));
  }
  uint8_t WriteError(uint8_t id, const xl::Field& f, int64_t value) {
    auto r = Send(dxl::Write(id, f.address, dxl::EncodeValue(value, f.size)));
    EXPECT_EQ(r.size(), 1u);
    return r.empty() ? 0xFF : r[0].Error();
  }
};

TEST_F(EmulatedServosTest, PingAnswersWithTheXl430ModelNumber) {
  auto r = Send(dxl::Ping(7));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].id, 7);
  EXPECT_EQ(r[0].Error(), 0);
  EXPECT_EQ(dxl::DecodeValue(r[0].Data(), 0, 2, false), 1060);
  EXPECT_TRUE(Send(dxl::Ping(30)).empty());
}

TEST_F(EmulatedServosTest, BroadcastPingAnswersInIdOrder) {
  auto r = Send(dxl::Ping(dxl::kBroadcastId));
  ASSERT_EQ(r.size(), 18u);
  for (int i = 0; i < 18; ++i) EXPECT_EQ(r[i].id, i + 1);
}

TEST_F(EmulatedServosTest, GoalPositionIsTrackedAtMostAtTheServoSpeed) {
  ASSERT_EQ(WriteError(3, xl::kGoalPosition, 3048), 0);  // 1000 ticks away
  ASSERT_EQ(WriteError(3, xl::kTorqueEnable, 1), 0);
  // After 0.1 s at most 5.969 rad/s * 0.1 s = 95 ticks.
  auto r = Send(dxl::Read(3, xl::kPresentPosition.address, 4), 100000);
  ASSERT_EQ(r.size(), 1u);
  const int64_t p = dxl::DecodeValue(r[0].Data(), 0, 4, true);
  const double max_ticks = 5.969 * 0.1 * 4096 / (2 * std::numbers::pi);
  EXPECT_GT(p, 2048 + 0.9 * max_ticks);
  EXPECT_LE(p, 2048 + max_ticks + 1);
  // Moving at full speed: Present Velocity ~ 5.969 rad/s in 0.229 rev/min units (~249).
  auto v = Send(dxl::Read(3, xl::kPresentVelocity.address, 4), 1000);
  EXPECT_NEAR(dxl::DecodeValue(v[0].Data(), 0, 4, true), 5.969 / xl::kVelocityUnitRadPerS, 2);
  // Long after: at the goal.
  auto done = Send(dxl::Read(3, xl::kPresentPosition.address, 4), 3000000);
  EXPECT_EQ(dxl::DecodeValue(done[0].Data(), 0, 4, true), 3048);
  // Others did not move (torque off).
  EXPECT_EQ(bus_.Servo(4)->Get(xl::kPresentPosition), 2048);
}

TEST_F(EmulatedServosTest, StepResponseIsTheServoModels) {
  // The emulated servo is servo_model::Step on its own control table: the same step gives
  // the same trajectory, packet by packet; Present Load, Velocity and PWM are the model's.
  const servo_model::Params p;
  servo_model::State alone = servo_model::AtRest(2048 / p.TicksPerRad());
  ASSERT_EQ(WriteError(3, xl::kGoalPosition, 2348), 0);
  ASSERT_EQ(WriteError(3, xl::kTorqueEnable, 1), 0);
  for (int k = 0; k < 200; ++k) {
    auto r = Send(dxl::Read(3, xl::kPresentPwm.address, 12), 1000);
    ASSERT_EQ(r.size(), 1u);
    servo_model::Step(p, 2348 / p.TicksPerRad(), 0.0, 1e-3, &alone);
    EXPECT_EQ(dxl::DecodeValue(r[0].Data(), 8, 4, true),
              std::lround(alone.output_rad * p.TicksPerRad()));
    EXPECT_EQ(dxl::DecodeValue(r[0].Data(), 0, 2, true), std::lround(alone.pwm));
    EXPECT_EQ(dxl::DecodeValue(r[0].Data(), 2, 2, true),
              servo_model::PresentLoad(p, alone.torque_nm));
    EXPECT_EQ(dxl::DecodeValue(r[0].Data(), 4, 4, true),
              std::lround(alone.velocity_rad_s / xl::kVelocityUnitRadPerS));
  }
  // Under a load: the finite position gain's compliance, and Present Load reports it.
  bus_.Servo(3)->SetLoad(-0.7);
  auto r = Send(dxl::Read(3, xl::kPresentLoad.address, 2), 2000000);
  EXPECT_EQ(dxl::DecodeValue(r[0].Data(), 0, 2, true), 500);  // half the stall torque
  EXPECT_NEAR(bus_.Servo(3)->position_ticks(), 2348 - 885 * 0.5 / 5.0, 1.0);
}

TEST_F(EmulatedServosTest, SyncWriteAndSyncRead) {
  std::vector<dxl::SyncWriteEntry> entries;
  for (uint8_t id = 1; id <= 18; ++id) entries.push_back({id, dxl::EncodeValue(1000 + id, 4)});
  EXPECT_TRUE(Send(dxl::SyncWrite(xl::kGoalPosition.address, 4, entries)).empty());
  for (uint8_t id = 1; id <= 18; ++id) EXPECT_EQ(bus_.Servo(id)->Get(xl::kGoalPosition), 1000 + id);
  const std::vector<uint8_t> ids = {5, 2, 9};
  auto r = Send(dxl::SyncRead(xl::kGoalPosition.address, 4, ids));
  ASSERT_EQ(r.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(r[i].id, ids[i]);
    EXPECT_EQ(dxl::DecodeValue(r[i].Data(), 0, 4, true), 1000 + ids[i]);
  }
  const dxl::BulkReadEntry bulk[] = {{1, xl::kPresentInputVoltage.address, 2},
                                     {2, xl::kPresentTemperature.address, 1}};
  auto b = Send(dxl::BulkRead(bulk));
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(dxl::DecodeValue(b[0].Data(), 0, 2, false), 111);
  EXPECT_EQ(b[1].Data()[0], 35);
}

TEST_F(EmulatedServosTest, AccessRules) {
  EXPECT_EQ(WriteError(1, xl::kPresentPosition, 5), dxl::error::kAccess);  // read-only
  EXPECT_EQ(WriteError(1, xl::kReturnDelayTime, 0), 0);                    // EEPROM, torque off
  ASSERT_EQ(WriteError(1, xl::kTorqueEnable, 1), 0);
  EXPECT_EQ(WriteError(1, xl::kReturnDelayTime, 10), dxl::error::kAccess);  // locked by torque
  EXPECT_EQ(bus_.Servo(1)->Get(xl::kReturnDelayTime), 0);
  EXPECT_EQ(WriteError(1, xl::kGoalPosition, 5000), dxl::error::kDataLimit);
  auto half = Send(dxl::Write(1, xl::kGoalPosition.address, dxl::EncodeValue(7, 2)));
  EXPECT_EQ(half[0].Error(), dxl::error::kDataLength);
  auto unknown = Send(dxl::BuildPacket(1, dxl::instruction::kBulkWrite, {}));
  ASSERT_EQ(unknown.size(), 1u);
  EXPECT_EQ(unknown[0].Error(), dxl::error::kInstruction);
}

TEST_F(EmulatedServosTest, HardwareErrorSetsTheAlertCutsTorqueUntilReboot) {
  ASSERT_EQ(WriteError(6, xl::kTorqueEnable, 1), 0);
  bus_.Servo(6)->InjectHardwareError(xl::hw_error::kOverheating);
  EXPECT_EQ(bus_.Servo(6)->Get(xl::kTorqueEnable), 0);
  auto r = Send(dxl::Read(6, xl::kHardwareErrorStatus.address, 1));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].Error(), dxl::error::kAlert);
  EXPECT_EQ(r[0].Data()[0], xl::hw_error::kOverheating);
  EXPECT_EQ(WriteError(6, xl::kTorqueEnable, 1), dxl::error::kAlert | dxl::error::kResultFail);
  // Reboot: answers, is silent while booting, then comes back clean.
  auto rb = Send(dxl::Reboot(6));
  ASSERT_EQ(rb.size(), 1u);
  EXPECT_TRUE(Send(dxl::Ping(6), 1000).empty());
  auto back = Send(dxl::Read(6, xl::kHardwareErrorStatus.address, 1), 100000);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].Error(), 0);
  EXPECT_EQ(back[0].Data()[0], 0);
}

TEST_F(EmulatedServosTest, BusWatchdogStopsTheServoUntilCleared) {
  ASSERT_EQ(WriteError(2, xl::kTorqueEnable, 1), 0);
  ASSERT_EQ(WriteError(2, xl::kBusWatchdog, 5), 0);  // 100 ms
  ASSERT_EQ(WriteError(2, xl::kGoalPosition, 3000), 0);
  // Quiet for 0.2 s: tripped, holding where it was, goal writes refused.
  auto r = Send(dxl::Read(2, xl::kBusWatchdog.address, 1), 200000);
  EXPECT_EQ(dxl::DecodeValue(r[0].Data(), 0, 1, true), -1);
  const int64_t held = bus_.Servo(2)->Get(xl::kPresentPosition);
  EXPECT_LT(held, 3000);
  EXPECT_EQ(bus_.Servo(2)->Get(xl::kGoalPosition), held);
  EXPECT_EQ(WriteError(2, xl::kGoalPosition, 3000), dxl::error::kResultFail);
  ASSERT_EQ(WriteError(2, xl::kBusWatchdog, 0), 0);
  EXPECT_EQ(WriteError(2, xl::kGoalPosition, 3000), 0);
  // Traffic faster than the watchdog time keeps it from tripping.
  ASSERT_EQ(WriteError(2, xl::kBusWatchdog, 5), 0);
  for (int i = 0; i < 20; ++i) Send(dxl::Ping(dxl::kBroadcastId), 50000);
  EXPECT_EQ(bus_.Servo(2)->Get(xl::kBusWatchdog), 5);
}

TEST_F(EmulatedServosTest, InjectedFaults) {
  bus_.FaultsOf(4)->silent = true;
  EXPECT_TRUE(Send(dxl::Ping(4)).empty());
  bus_.FaultsOf(4)->silent = false;
  bus_.FaultsOf(4)->bad_crc = 1;
  now_ += 100;
  int crc = 0;
  EXPECT_TRUE(Parse(bus_.Receive(dxl::Ping(4), now_), &crc).empty());
  EXPECT_EQ(crc, 1);
  EXPECT_EQ(Send(dxl::Ping(4)).size(), 1u);  // only the next one was corrupted
  bus_.FaultsOf(4)->short_replies = 1;
  now_ += 100;
  const Bytes shortened = bus_.Receive(dxl::Ping(4), now_);
  EXPECT_EQ(shortened.size(), dxl::Ping(4).size() + 4 - 3);  // 14-byte ping status minus 3
  // A corrupted instruction addressed to a servo gets a CRC Error status.
  Bytes bad = dxl::Ping(5);
  bad.back() ^= 1;
  auto r = Send(bad);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].Error(), dxl::error::kCrc);
  // Garbage before the next reply does not hide it.
  bus_.InjectGarbage({0xFF, 0x00, 0xFF, 0xFF, 0x12});
  EXPECT_EQ(Send(dxl::Ping(5)).size(), 1u);
}

// A load model that asks for short steps gets them: the emulator recomputes its torques
// between runs of at most max_step_us, at the positions each run left.
class RecordingLoad : public LoadModel {
 public:
  explicit RecordingLoad(int64_t step_us) : step_us_(step_us) {
    for (int j = 0; j < kNumJoints; ++j) cal_.joints[j].id = static_cast<uint8_t>(j + 1);
  }
  std::array<double, kNumJoints> HornTorques(const std::array<double, kNumJoints>& ticks,
                                             int64_t now_us) override {
    calls.push_back(now_us);
    first_servo.push_back(ticks[0]);
    std::array<double, kNumJoints> tau{};
    tau.fill(0.1);
    return tau;
  }
  int64_t max_step_us() const override { return step_us_; }
  const Calibration& calibration() const override { return cal_; }
  std::vector<int64_t> calls;
  std::vector<double> first_servo;

 private:
  int64_t step_us_;
  Calibration cal_;
};

TEST(EmulatedServosLoad, AStiffLoadIsRecomputedEveryStep) {
  EmulatedServos bus(Ids18(), ServoModel{}, 0);
  auto load = std::make_shared<RecordingLoad>(250);
  bus.SetLoadModel(load);
  bus.Servo(1)->Set(xl::kGoalPosition, 2148);
  bus.Servo(1)->Set(xl::kTorqueEnable, 1);
  bus.Advance(1000);
  EXPECT_EQ(load->calls, (std::vector<int64_t>{0, 250, 500, 750}));
  // Each call sees where the last run left the servo (it moves towards its goal).
  for (size_t i = 1; i < load->first_servo.size(); ++i)
    EXPECT_GT(load->first_servo[i], load->first_servo[i - 1]) << i;
  bus.Advance(1100);  // shorter than a step: one call
  EXPECT_EQ(load->calls.back(), 1000);
  EXPECT_EQ(load->calls.size(), 5u);
  // A model without a step length is asked once per Advance.
  EmulatedServos other(Ids18(), ServoModel{}, 0);
  auto once = std::make_shared<RecordingLoad>(0);
  other.SetLoadModel(once);
  other.Advance(1000);
  EXPECT_EQ(once->calls, (std::vector<int64_t>{0}));
}

}  // namespace
}  // namespace hexapod::servo::emu
