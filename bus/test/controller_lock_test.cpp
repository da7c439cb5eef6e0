// Tests bus/controller_lock.h: one controller followed at a time.

#include "bus/controller_lock.h"

#include <gtest/gtest.h>

namespace hexapod::bus {
namespace {

using Offer = ControllerLock::Offer;

TEST(ControllerLockTest, TheFirstControllerHoldsItAndAnotherIsRefusedWhileItSpeaks) {
  ControllerLock lock(500'000);
  EXPECT_EQ(lock.Accept(7, 0), Offer::kHolder);
  for (int64_t t = 20'000; t < 5'000'000; t += 20'000) {  // both publish at 50 Hz
    EXPECT_EQ(lock.Accept(9, t), Offer::kOther) << t;
    EXPECT_EQ(lock.Accept(7, t + 1), Offer::kHolder) << t;
  }
  EXPECT_EQ(lock.holder(), 7);
  EXPECT_EQ(lock.takeovers(), 0);
}

TEST(ControllerLockTest, AnotherTakesOverOnlyAfterTheHolderFellSilent) {
  ControllerLock lock(500'000);
  lock.Accept(7, 1'000'000);
  EXPECT_EQ(lock.Accept(9, 1'500'000), Offer::kOther);     // 0.5 s: not yet
  EXPECT_EQ(lock.Accept(9, 1'500'001), Offer::kTookOver);  // a restarted controller
  EXPECT_EQ(lock.holder(), 9);
  EXPECT_EQ(lock.Accept(7, 1'500'002), Offer::kOther);  // the old one back: refused now
  EXPECT_EQ(lock.takeovers(), 1);
}

TEST(ControllerLockTest, AnIdOfZeroIsNotAController) {
  ControllerLock lock;
  EXPECT_EQ(lock.Accept(0, 0), Offer::kNoId);
  EXPECT_EQ(lock.holder(), 0);
}

}  // namespace
}  // namespace hexapod::bus
