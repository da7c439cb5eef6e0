// Tests bus/sim_clock.h: the one rule for following the simulator's clock.

#include "bus/sim_clock.h"

#include <gtest/gtest.h>

namespace hexapod::bus {
namespace {

constexpr int8_t kSim = joint_state_t::SOURCE_SIM;
constexpr int8_t kHardware = joint_state_t::SOURCE_HARDWARE;
using Offer = SimClock::Offer;

TEST(SimClockTest, FollowsTheNextSimStateOnly) {
  SimClock c;
  EXPECT_FALSE(c.started());
  EXPECT_EQ(c.Accept(kHardware, 0, 5), Offer::kNotSim);
  EXPECT_FALSE(c.started());
  EXPECT_EQ(c.Accept(kSim, 100, 2'000'000), Offer::kAdvanced);
  EXPECT_EQ(c.ElapsedS(), 0.0);
  EXPECT_EQ(c.Accept(kSim, 101, 2'250'000), Offer::kAdvanced);
  EXPECT_EQ(c.ElapsedS(), 0.25);  // exactly the double a script's "0.25" parses to
  EXPECT_EQ(c.Accept(kSim, 101, 2'250'000), Offer::kRepeat);
  EXPECT_EQ(c.Accept(kSim, 103, 2'505'000), Offer::kAdvanced);  // one state lost on the bus
  EXPECT_EQ(c.ElapsedS(), 0.505);
  EXPECT_EQ(c.UtimeAt(1.0), 3'000'000);
}

TEST(SimClockTest, AStateThatIsNotTheNextIsIgnored) {
  // Each offered to a clock at tick 10, 0.2 s.
  auto offer = [](int64_t tick, int64_t utime) {
    SimClock c;
    c.Accept(kSim, 10, 200'000);
    const Offer o = c.Accept(kSim, tick, utime);
    EXPECT_EQ(c.tick(), o == Offer::kAdvanced ? tick : 10);
    return o;
  };
  EXPECT_EQ(offer(9, 180'000), Offer::kOutOfSequence);               // from the past
  EXPECT_EQ(offer(11, 190'000), Offer::kOutOfSequence);              // time going back
  EXPECT_EQ(offer(10 + 6, 320'000), Offer::kOutOfSequence);          // too many ticks ahead
  EXPECT_EQ(offer(11, 200'000 + 1'000'001), Offer::kOutOfSequence);  // a time jump
  EXPECT_EQ(offer(INT64_MAX, INT64_MAX), Offer::kOutOfSequence);     // a forgery
  EXPECT_EQ(offer(10 + 5, 200'000 + 1'000'000), Offer::kAdvanced);   // the widest step
}

TEST(SimClockTest, FollowsARestartedSimulatorAfterThreeStatesAndTimeGoesOn) {
  SimClock c;
  c.Accept(kSim, 500, 10'000'000);
  c.Accept(kSim, 501, 10'020'000);  // 0.02 s elapsed
  EXPECT_EQ(c.Accept(kSim, 0, 0), Offer::kOutOfSequence);
  EXPECT_EQ(c.Accept(kSim, 1, 20'000), Offer::kOutOfSequence);
  EXPECT_EQ(c.Accept(kSim, 2, 40'000), Offer::kAdvanced);
  EXPECT_EQ(c.resyncs(), 1);
  EXPECT_EQ(c.tick(), 2);
  EXPECT_DOUBLE_EQ(c.ElapsedS(), 0.02);  // script time never runs backwards
  EXPECT_EQ(c.Accept(kSim, 3, 60'000), Offer::kAdvanced);
  EXPECT_DOUBLE_EQ(c.ElapsedS(), 0.04);
}

TEST(SimClockTest, InterleavedForgeriesNeverMakeARunOfTheirOwn) {
  // Real states every tick from tick 100, each followed by a forged one (a fuzzer's sample,
  // tick 0 and time 0, with a window set to an int32 boundary): the forgeries never resync
  // the clock, which follows the real simulator throughout. (A forgery that looks like the
  // next state is followed: without signed states, plausibility is all a follower has.)
  const int64_t forged[][2] = {{0, 0}, {INT32_MIN, 0}, {0, -1}, {INT32_MAX, 0}, {0, 1 << 30}};
  SimClock c;
  for (int64_t t = 100; t < 1100; ++t) {
    EXPECT_EQ(c.Accept(kSim, t, t * 20'000), Offer::kAdvanced);
    const auto& f = forged[t % 5];
    EXPECT_EQ(c.Accept(kSim, f[0], f[1]), Offer::kOutOfSequence);
  }
  EXPECT_EQ(c.resyncs(), 0);
  EXPECT_EQ(c.tick(), 1099);
}

}  // namespace
}  // namespace hexapod::bus
