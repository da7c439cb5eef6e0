// Tests gait_controller/body_levelling.cpp: the PI levels a tilted body, leaves the
// operator's offset on top, stays inside the limits without winding up, and holds without
// a fresh IMU sample.

#include "gait_controller/body_levelling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>

namespace hexapod::gait {
namespace {

constexpr double kDt = 0.02;
const RollPitch kLimit = {0.25, 0.25};

LevellingConfig On() {
  LevellingConfig c;
  c.mode = LevelMode::kLevel;
  return c;
}

// The body on ground tilted by `ground`: the IMU reads the ground's tilt plus the body
// offset commanded two ticks before (the servos' lag).
struct TiltedGround {
  RollPitch ground{};
  std::deque<RollPitch> commanded = std::deque<RollPitch>(2, RollPitch{});
  RollPitch Imu() const {
    return {ground[0] + commanded.front()[0], ground[1] + commanded.front()[1]};
  }
  void Command(const RollPitch& total) {
    commanded.pop_front();
    commanded.push_back(total);
  }
};

// Runs `ticks` ticks with the operator's offset `op`; returns the last IMU reading.
RollPitch RunTicks(BodyLeveller* l, TiltedGround* g, int ticks, RollPitch op = {}) {
  for (int t = 0; t < ticks; ++t) {
    const RollPitch c = l->Step(g->Imu(), op);
    g->Command({op[0] + c[0], op[1] + c[1]});
  }
  return g->Imu();
}

TEST(BodyLevellingTest, LevelsABodyOnATiltedGround) {
  BodyLeveller l(On(), kDt, kLimit);
  TiltedGround g;
  g.ground = {0.10, -0.17};  // 10 degrees of pitch
  const RollPitch after_2s = RunTicks(&l, &g, 100);
  EXPECT_NEAR(after_2s[0], 0.0, 0.005);
  EXPECT_NEAR(after_2s[1], 0.0, 0.005);
  EXPECT_NEAR(l.correction()[0], -0.10, 0.005);
  EXPECT_NEAR(l.correction()[1], 0.17, 0.005);
}

TEST(BodyLevellingTest, TheOperatorsOffsetIsRelativeToLevel) {
  BodyLeveller l(On(), kDt, kLimit);
  TiltedGround g;
  g.ground = {0.05, 0.0};
  const RollPitch imu = RunTicks(&l, &g, 150, {0.0, 0.08});
  EXPECT_NEAR(imu[0], 0.0, 0.003);
  EXPECT_NEAR(imu[1], 0.08, 0.003);
}

TEST(BodyLevellingTest, StaysInsideTheLimitsAndDoesNotWindUp) {
  BodyLeveller l(On(), kDt, kLimit);
  TiltedGround g;
  g.ground = {0.40, 0.0};  // more than the body can turn
  RunTicks(&l, &g, 200, {0.1, 0.0});
  EXPECT_NEAR(l.correction()[0], -0.35, 1e-12);  // -limit - operator's 0.1: total -0.25
  // The ground levels out: the correction comes back at once, with no stored excess.
  g.ground = {0.0, 0.0};
  const RollPitch imu = RunTicks(&l, &g, 100, {0.1, 0.0});
  EXPECT_NEAR(imu[0], 0.1, 0.005);
}

TEST(BodyLevellingTest, HoldsWithoutAFreshSampleAndCountsIt) {
  BodyLeveller l(On(), kDt, kLimit);
  TiltedGround g;
  g.ground = {0.1, 0.0};
  RunTicks(&l, &g, 100);
  const RollPitch held = l.correction();
  for (int t = 0; t < 7; ++t) EXPECT_EQ(l.Step(std::nullopt, {}), held);
  EXPECT_EQ(l.held_ticks(), 7);
}

TEST(BodyLevellingTest, OffDoesNothing) {
  BodyLeveller l(LevellingConfig{}, kDt, kLimit);
  EXPECT_EQ(l.Step(RollPitch{0.2, 0.2}, {}), (RollPitch{0.0, 0.0}));
  EXPECT_EQ(l.Step(std::nullopt, {}), (RollPitch{0.0, 0.0}));
  EXPECT_EQ(l.held_ticks(), 0);
}

TEST(BodyLevellingTest, BadGainsAreRefusedByName) {
  LevellingConfig c = On();
  c.ki_per_s = NAN;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = On();
  c.imu_timeout_ticks = 0;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  EXPECT_NO_THROW(On().Validate());
}

}  // namespace
}  // namespace hexapod::gait
