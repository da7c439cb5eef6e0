// bus::HandleUntil: dispatches until the deadline, returns early when `done` says so, and
// still dispatches a message already waiting when the deadline has passed. In one process,
// on LCM's in-memory provider (no socket).

#include "bus/lcm_shell.h"

#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>
#include <string>

namespace hexapod::bus {
namespace {

class LcmShellTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(lcm_.good());
    lcm_.subscribeFunction("PING", &LcmShellTest::OnPing, this);
  }
  static void OnPing(const lcm::ReceiveBuffer*, const std::string&, LcmShellTest* self) {
    ++self->received_;
  }
  void Ping() {
    const char byte = 1;
    lcm_.publish("PING", &byte, 1);
  }
  lcm::LCM lcm_{"memq://"};
  int received_ = 0;
};

TEST_F(LcmShellTest, DispatchesEverythingUntilTheDeadline) {
  Ping();
  Ping();
  Ping();
  const int64_t t0 = MonotonicMicros();
  HandleUntil(lcm_, t0 + 30000);
  EXPECT_EQ(received_, 3);
  EXPECT_GE(MonotonicMicros() - t0, 30000);  // and waited for the deadline
}

TEST_F(LcmShellTest, ReturnsAsSoonAsDoneSaysSo) {
  Ping();
  Ping();
  const int64_t t0 = MonotonicMicros();
  HandleUntil(lcm_, t0 + 2000000, [&] { return received_ >= 1; });
  EXPECT_EQ(received_, 1);
  EXPECT_LT(MonotonicMicros() - t0, 1000000);
}

TEST_F(LcmShellTest, APassedDeadlineStillDispatchesOneWaitingMessage) {
  Ping();
  Ping();
  HandleUntil(lcm_, MonotonicMicros() - 1000);
  EXPECT_EQ(received_, 1);
  HandleUntil(lcm_, 0);
  EXPECT_EQ(received_, 2);
  HandleUntil(lcm_, 0);  // nothing waiting: returns at once
  EXPECT_EQ(received_, 2);
}

}  // namespace
}  // namespace hexapod::bus
