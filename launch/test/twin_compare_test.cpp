// Tests launch/twin_compare.cpp: states are paired by command tick, not by arrival.

#include "launch/twin_compare.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hexapod::launch {
namespace {

joint_state_t State(int8_t source, int64_t cmd_tick, double value) {
  joint_state_t s{};
  s.source = source;
  s.cmd_tick = cmd_tick;
  for (int j = 0; j < kNumJoints; ++j) {
    s.position[j] = value;
    s.valid[j] = true;
  }
  return s;
}

TEST(TwinCompareTest, PairsByCommandTick) {
  TwinComparer c;
  c.Add(State(joint_state_t::SOURCE_SIM, 10, 0.0));
  c.Add(State(joint_state_t::SOURCE_SIM, 11, 0.5));
  c.Add(State(joint_state_t::SOURCE_HARDWARE, 11, 0.49));  // pairs with sim tick 11, not 10
  c.Add(State(joint_state_t::SOURCE_HARDWARE, 12, 9.0));   // no sim state for tick 12 yet
  TwinStats s = c.Stats();
  EXPECT_EQ(s.pairs, 1);
  EXPECT_NEAR(s.max_abs_rad, 0.01, 1e-12);
  EXPECT_NEAR(s.rms_rad, 0.01, 1e-12);
  c.Add(State(joint_state_t::SOURCE_SIM, 12, 8.0));
  EXPECT_EQ(c.Stats().pairs, 2);
  EXPECT_NEAR(c.Stats().max_abs_rad, 1.0, 1e-12);
}

TEST(TwinCompareTest, SkipsInvalidAndNonFiniteJoints) {
  TwinComparer c;
  joint_state_t hw = State(joint_state_t::SOURCE_HARDWARE, 5, 0.0);
  hw.valid[3] = false;
  hw.position[3] = 100;
  hw.position[4] = NAN;
  c.Add(State(joint_state_t::SOURCE_SIM, 5, 0.0));
  c.Add(hw);
  EXPECT_EQ(c.Stats().pairs, 1);
  EXPECT_EQ(c.Stats().max_abs_rad, 0.0);
  // A state that executed no command yet is not compared.
  c.Add(State(joint_state_t::SOURCE_SIM, -1, 0.0));
  EXPECT_EQ(c.Stats().pairs, 1);
}

}  // namespace
}  // namespace hexapod::launch
