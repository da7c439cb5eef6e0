// Tests tests/fuzz/mutator.cpp and command_check.cpp: the fuzzer's variants are the damage
// they claim to be, reproducibly, and its verdict on a joint command is right.

#include "tests/fuzz/mutator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "tests/fuzz/command_check.h"
#include "tests/support/sample_messages.h"

namespace hexapod::fuzz {
namespace {

const std::vector<uint8_t> kValid = test::Encode(test::Sample<teleop_cmd_t>());

TEST(MutatorTest, TheSweepIsEveryWindowAtEveryBoundaryThenEveryTruncation) {
  const auto sweep = BoundarySweep(kValid);
  const size_t windows = kValid.size() - 3;
  ASSERT_EQ(sweep.size(), windows * 5 + kValid.size());
  // Window 24 (the sender's length, after hash, utime and seq) set to INT_MIN.
  const auto& m = sweep[24 * 5];
  EXPECT_EQ(m.size(), kValid.size());
  EXPECT_EQ(m[24], 0x80);
  EXPECT_EQ(m[25] | m[26] | m[27], 0);
  EXPECT_EQ(sweep[windows * 5].size(), 0u);
  EXPECT_EQ(sweep.back().size(), kValid.size() - 1);
}

TEST(MutatorTest, EachKindDamagesTheMessageAsItSays) {
  Mutator mutator(kValid, 7);
  std::map<Mutation, int> seen;
  for (int i = 0; i < 7000; ++i) {
    Mutation kind;
    const std::vector<uint8_t> m = mutator.Next(&kind);
    ++seen[kind];
    switch (kind) {
      case Mutation::kTruncate:
        EXPECT_LT(m.size(), kValid.size());
        EXPECT_TRUE(std::equal(m.begin(), m.end(), kValid.begin()));
        break;
      case Mutation::kTrailing:
        EXPECT_GT(m.size(), kValid.size());
        EXPECT_TRUE(std::equal(kValid.begin(), kValid.end(), m.begin()));
        break;
      case Mutation::kRandom:
        EXPECT_LE(m.size(), 2 * kValid.size());
        break;
      case Mutation::kFingerprint:
        EXPECT_TRUE(std::equal(kValid.begin() + 8, kValid.end(), m.begin() + 8));
        break;
      default:  // same size, some bytes changed (a double flip may cancel: allowed)
        EXPECT_EQ(m.size(), kValid.size());
        break;
    }
  }
  ASSERT_EQ(seen.size(), static_cast<size_t>(kNumMutations));
  for (const auto& [kind, n] : seen) EXPECT_GT(n, 800) << MutationName(kind);  // ~1000 each
}

TEST(MutatorTest, TheSameSeedGivesTheSameMessages) {
  Mutator a(kValid, 3), b(kValid, 3), c(kValid, 4);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    Mutation ka, kb, kc;
    const auto ma = a.Next(&ka);
    EXPECT_EQ(ma, b.Next(&kb));
    differs |= ma != c.Next(&kc);
  }
  EXPECT_TRUE(differs);
}

TEST(CommandCheckTest, CountsNonFiniteAndOutOfLimitCommands) {
  RobotDescription robot;
  robot.joint_min_rad = {-1, -1, -1};
  robot.joint_max_rad = {1, 1, 1};
  CommandTally t;
  joint_cmd_t cmd{};
  CheckJointCommand(cmd, robot, &t);
  cmd.position[4] = 1.5;
  CheckJointCommand(cmd, robot, &t);
  cmd.position[4] = 0;
  cmd.position[17] = NAN;
  CheckJointCommand(cmd, robot, &t);
  EXPECT_EQ(t.commands, 3);
  EXPECT_EQ(t.outside_limits, 1);
  EXPECT_EQ(t.non_finite, 1);
  EXPECT_EQ(t.bad(), 2);
}

}  // namespace
}  // namespace hexapod::fuzz
