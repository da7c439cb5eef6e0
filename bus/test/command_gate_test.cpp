// Tests bus/command_gate.{h,cpp}: signatures first, then one controller at a time.

#include "bus/command_gate.h"

#include <gtest/gtest.h>

#include "tests/support/sample_messages.h"

namespace hexapod::bus {
namespace {

constexpr int64_t kWall = 1'800'000'000'000'000;  // µs
const std::string kChannel = "HEXAPOD_JOINT_CMD";

joint_cmd_t From(int64_t controller_id) {
  joint_cmd_t m = test::Sample<joint_cmd_t>();
  m.controller_id = controller_id;
  return m;
}

TEST(CommandGateTest, WithoutAKeyItFollowsTheFirstControllerAndCountsTheOther) {
  CommandGate gate(std::nullopt, 500'000, kChannel);
  EXPECT_TRUE(gate.Admit(From(7), kWall, 0));
  EXPECT_FALSE(gate.Admit(From(9), kWall, 10'000));
  EXPECT_FALSE(gate.Admit(From(0), kWall, 20'000));
  EXPECT_TRUE(gate.Admit(From(7), kWall, 30'000));
  EXPECT_EQ(gate.holder(), 7);
  EXPECT_EQ(gate.admitted(), 2);
  EXPECT_EQ(gate.rejects().at("other_controller"), 1);
  EXPECT_EQ(gate.rejects().at("no_controller_id"), 1);
  EXPECT_EQ(gate.reject_total(), 2);
}

TEST(CommandGateTest, AForgedCommandNeverTakesTheLock) {
  const AuthKey key = AuthKey::Generate();
  CommandGate gate(key, 500'000, kChannel);
  EXPECT_FALSE(gate.Admit(From(9), kWall, 0));  // unsigned, from a would-be controller 9
  EXPECT_EQ(gate.holder(), 0);
  Signer signer(key, kWall - 1);
  joint_cmd_t ok = From(7);
  signer.Sign(&ok, kChannel, kWall);
  EXPECT_TRUE(gate.Admit(ok, kWall, 1'000));
  EXPECT_EQ(gate.holder(), 7);
  joint_cmd_t flipped = ok;
  flipped.position[0] += 1e-6;
  EXPECT_FALSE(gate.Admit(flipped, kWall, 2'000));
  EXPECT_EQ(gate.rejects().at("auth_unsigned"), 1);
  EXPECT_EQ(gate.rejects().at("auth_bad_tag"), 1);
}

}  // namespace
}  // namespace hexapod::bus
