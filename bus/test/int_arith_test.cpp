// Tests bus/int_arith.h and its users on forged extremes: exact distances, clamped
// differences, and a simulator clock that a state at INT64_MIN or INT64_MAX cannot move.
// (The sanitizer build also proves there is no overflow.)

#include "bus/int_arith.h"

#include <gtest/gtest.h>

#include <limits>

#include "bus/sim_clock.h"

namespace hexapod::bus {
namespace {

constexpr int64_t kMin = std::numeric_limits<int64_t>::min();
constexpr int64_t kMax = std::numeric_limits<int64_t>::max();

TEST(IntArithTest, DistanceIsExactOverTheWholeRange) {
  EXPECT_EQ(Distance(3, 10), 7u);
  EXPECT_EQ(Distance(kMin, kMax), std::numeric_limits<uint64_t>::max());
  EXPECT_EQ(Distance(kMin, 0), uint64_t{1} << 63);
}

TEST(IntArithTest, SaturatingSubClamps) {
  EXPECT_EQ(SaturatingSub(10, 3), 7);
  EXPECT_EQ(SaturatingSub(0, kMin), kMax);
  EXPECT_EQ(SaturatingSub(kMin, 1), kMin);
  EXPECT_EQ(SaturatingSub(kMax, -1), kMax);
}

TEST(IntArithTest, SaturatingAddAndMulClamp) {
  EXPECT_EQ(SaturatingAdd(kMax - 1, 5), kMax);
  EXPECT_EQ(SaturatingAdd(kMin + 1, -5), kMin);
  EXPECT_EQ(SaturatingAdd(2, 3), 5);
  EXPECT_EQ(SaturatingMul(3, kMax / 2), kMax);
  EXPECT_EQ(SaturatingMul(-3, kMax / 2), kMin);
  EXPECT_EQ(SaturatingMul(-4, -5), 20);
}

TEST(IntArithTest, ExtremeTicksAndTimesNeverFollowTheSimClock) {
  SimClock clock;
  const int8_t sim = joint_state_t::SOURCE_SIM;
  ASSERT_EQ(clock.Accept(sim, -1, -20000), SimClock::Offer::kAdvanced);
  // A tick or a time at the end of the range is far from the next one, not "after" it.
  EXPECT_EQ(clock.Accept(sim, kMax, 0), SimClock::Offer::kOutOfSequence);
  EXPECT_EQ(clock.Accept(sim, 0, kMax), SimClock::Offer::kOutOfSequence);
  EXPECT_EQ(clock.Accept(sim, kMin, kMin), SimClock::Offer::kOutOfSequence);
  EXPECT_EQ(clock.Accept(sim, 0, 0), SimClock::Offer::kAdvanced);
  EXPECT_EQ(clock.tick(), 0);
}

}  // namespace
}  // namespace hexapod::bus
