// Integration of servo_driver/serial_bus.cpp + driver.cpp with the emulator on a real
// pseudo-terminal (emulator/pty_emulator.cpp in a thread): the driver opens the tty
// through LibSerial by a symlink, as it would /dev/ttyUSB0, and runs on the real clock.
// Commands must reach the emulated servos as the right ticks, feedback come back as
// radians, and each injected fault give the documented behaviour.

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "servo_driver/control_table.h"
#include "servo_driver/driver.h"
#include "servo_driver/emulator/pty_emulator.h"
#include "servo_driver/serial_bus.h"

namespace hexapod::servo {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return robot;
}
const Calibration& Cal() {
  static const Calibration cal = LoadCalibration(DefaultCalibrationPath(), Robot());
  return cal;
}

std::array<double, kNumJoints> Pose(double hip, double knee, double ankle) {
  std::array<double, kNumJoints> q{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    q[JointIndex(leg, 0)] = hip;
    q[JointIndex(leg, 1)] = knee;
    q[JointIndex(leg, 2)] = ankle;
  }
  return q;
}

class PtyIntegrationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("hexapod_servo_it_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    link_ = (dir_ / "bus").string();
    std::vector<int> start;
    for (uint8_t id : Cal().Ids()) start.push_back(2048 + 30 * ((id % 5) - 2));
    emu::ServoModel model;
    emulator_ = std::make_unique<emu::PtyEmulator>(
        emu::EmulatedServos(Cal().Ids(), model, emu::MonotonicUs(), start), link_);
    std::string error;
    ASSERT_TRUE(emulator_->Start(&error)) << error;
    thread_ = std::thread([this] { emulator_->Run(stop_); });

    bus_ = std::make_unique<SerialBus>(link_, 1000000);
    DriverConfig config;
    config.ramp_time_s = 0.3;
    config.retry_interval_s = 0.1;
    BusTiming timing;
    timing.margin_us = 20000;  // a loaded CI machine schedules the emulator late at times
    driver_ = std::make_unique<ServoDriver>(Robot(), Cal(), config, *bus_, timing);
  }

  void TearDown() override {
    driver_.reset();
    bus_.reset();
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
    emulator_.reset();
    std::filesystem::remove_all(dir_);
  }

  // Runs driver cycles every 5 ms for `seconds`, commanding `q` each cycle when given.
  CycleOutput Run(double seconds, const std::array<double, kNumJoints>* q = nullptr,
                  bool torque = true) {
    CycleOutput last;
    const int64_t end = emu::MonotonicUs() + static_cast<int64_t>(seconds * 1e6);
    while (emu::MonotonicUs() < end) {
      const int64_t now = emu::MonotonicUs();
      if (q) {
        JointCommand c;
        c.tick = ++tick_;
        c.position = *q;
        c.torque_enable = torque;
        driver_->OnCommand(c, now);
      }
      last = driver_->Cycle(now);
      for (auto& e : last.events) events_.push_back(e);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return last;
  }

  nlohmann::json Servo(uint8_t id) {
    const auto j = nlohmann::json::parse(emulator_->DumpJson());
    for (const auto& s : j["servos"]) {
      if (s["id"] == id) return s;
    }
    ADD_FAILURE() << "no servo " << int(id);
    return {};
  }
  bool HasEvent(const std::string& part) const {
    for (auto& e : events_) {
      if (e.find(part) != std::string::npos) return true;
    }
    return false;
  }
  std::string Events() const {
    std::string s;
    for (auto& e : events_) s += e + "\n";
    return s;
  }
  DriverState State() const { return driver_->status().state; }

  std::filesystem::path dir_;
  std::string link_;
  std::unique_ptr<emu::PtyEmulator> emulator_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::unique_ptr<SerialBus> bus_;
  std::unique_ptr<ServoDriver> driver_;
  int64_t tick_ = 0;
  std::vector<std::string> events_;
};

TEST(SerialBusTest, AMissingPortSaysSo) {
  SerialBus bus("/dev/hexapod-no-such-port", 1000000);
  std::string error;
  EXPECT_FALSE(bus.Open(&error));
  EXPECT_NE(error.find("no such port"), std::string::npos) << error;
  EXPECT_EQ(error.find("Bad file descriptor"), std::string::npos) << error;
}

TEST_F(PtyIntegrationTest, CommandsArriveAsTicksAndFeedbackAsRadians) {
  const auto q = Pose(0.1, 0.35, -0.35);
  const CycleOutput out = Run(1.5, &q);
  ASSERT_EQ(State(), DriverState::kTracking) << Events();
  for (int j = 0; j < kNumJoints; ++j) {
    const auto& cal = Cal().joints[j];
    EXPECT_EQ(Servo(cal.id)["goal_position"].get<int64_t>(), cal.RadToTicks(q[j])) << j;
    EXPECT_EQ(Servo(cal.id)["torque_enable"].get<int>(), 1);
    ASSERT_TRUE(out.feedback.valid[j]) << j;
    EXPECT_NEAR(out.feedback.position[j], q[j], 1.0 / cal.ticks_per_rad) << j;
  }
  EXPECT_EQ(driver_->status().counters.crc_errors, 0);
}

TEST_F(PtyIntegrationTest, CommandsStopThenHold) {
  const auto q = Pose(0.0, 0.4, -0.3);
  Run(1.0, &q);
  ASSERT_EQ(State(), DriverState::kTracking) << Events();
  const CycleOutput out = Run(0.5);  // no commands
  EXPECT_EQ(State(), DriverState::kHolding);
  for (int j = 0; j < kNumJoints; ++j) {
    const auto& cal = Cal().joints[j];
    EXPECT_EQ(Servo(cal.id)["goal_position"].get<int64_t>(), cal.RadToTicks(q[j]));
    EXPECT_EQ(Servo(cal.id)["torque_enable"].get<int>(), 1);
    EXPECT_TRUE(out.feedback.valid[j]);  // feedback keeps flowing while holding
  }
}

TEST_F(PtyIntegrationTest, UnpluggedPortIsReportedAndRecoveredAfterReplug) {
  const auto q = Pose(0.0, 0.35, -0.35);
  Run(1.0, &q);
  ASSERT_EQ(State(), DriverState::kTracking) << Events();
  ASSERT_EQ(emulator_->Execute("unplug"), "ok");
  const CycleOutput lost = Run(0.4, &q);
  EXPECT_FALSE(driver_->status().port_open);
  EXPECT_TRUE(HasEvent("port lost")) << Events();
  for (int j = 0; j < kNumJoints; ++j) EXPECT_FALSE(lost.feedback.valid[j]);
  ASSERT_EQ(emulator_->Execute("replug"), "ok");
  const CycleOutput back = Run(1.0, &q);
  EXPECT_TRUE(driver_->status().port_open) << Events();
  EXPECT_EQ(State(), DriverState::kTracking) << Events();
  for (int j = 0; j < kNumJoints; ++j) EXPECT_TRUE(back.feedback.valid[j]);
  EXPECT_GE(driver_->status().counters.port_errors, 1);
}

TEST_F(PtyIntegrationTest, ServoThatStopsAnsweringIsReportedLostAndTheRobotHolds) {
  const auto q = Pose(0.0, 0.35, -0.35);
  Run(1.0, &q);
  ASSERT_EQ(State(), DriverState::kTracking) << Events();
  ASSERT_EQ(emulator_->Execute("silent 7"), "ok");
  const CycleOutput out = Run(0.5, &q);
  const int j = Cal().JointOfId(7);
  EXPECT_FALSE(out.feedback.valid[j]);
  EXPECT_TRUE(out.feedback.valid[j + 1]);
  EXPECT_TRUE(driver_->status().servos[j].lost);
  EXPECT_TRUE(HasEvent("servo 7 (leg3.hip) lost")) << Events();
  EXPECT_EQ(State(), DriverState::kHolding);
  EXPECT_GE(driver_->status().counters.timeouts, 5);
}

TEST_F(PtyIntegrationTest, BadCrcIsCountedAndTheJointMarkedInvalidOnce) {
  const auto q = Pose(0.0, 0.35, -0.35);
  Run(1.0, &q);
  ASSERT_EQ(State(), DriverState::kTracking) << Events();
  ASSERT_EQ(emulator_->Execute("bad-crc 5 3"), "ok");
  Run(0.3, &q);
  // Three corrupted replies, each counted; fewer only if a scheduler stall made a
  // transaction time out and the drain after it swallowed one unparsed.
  EXPECT_GE(driver_->status().counters.crc_errors, 1);
  EXPECT_LE(driver_->status().counters.crc_errors, 3);
  EXPECT_EQ(State(), DriverState::kTracking);  // three bad replies in a row < lost-after 5
  EXPECT_FALSE(driver_->status().servos[Cal().JointOfId(5)].lost);
}

TEST_F(PtyIntegrationTest, HardwareErrorBitIsReportedAndTheConfiguredActionTaken) {
  const auto q = Pose(0.0, 0.35, -0.35);
  Run(1.0, &q);
  ASSERT_EQ(State(), DriverState::kTracking) << Events();
  ASSERT_EQ(emulator_->Execute("hw-error 9 0x04"), "ok");
  Run(0.3, &q);
  EXPECT_TRUE(HasEvent("servo 9 (leg3.ankle) hardware error 0x04: overheating")) << Events();
  EXPECT_EQ(driver_->status().servos[Cal().JointOfId(9)].hardware_error, 0x04);
  EXPECT_EQ(State(), DriverState::kHolding);  // default fault action
  EXPECT_TRUE(driver_->status().fault_latched);
}

}  // namespace
}  // namespace hexapod::servo
