// Tests launch/twin_compare.cpp: states are paired by command tick, not by arrival, and the
// measured comparison finds the lag, the offset and the per-phase figures of known
// synthetic trajectories.

#include "launch/twin_compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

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

// A joint trajectory q(t) (radians, t seconds) for every joint, with joint j scaled so the
// joints differ.
using Trajectory = std::function<double(int joint, double t_s)>;

constexpr double kPeriodS = 0.02;

joint_state_t Sampled(int8_t source, int64_t cmd_tick, int64_t offset_us, const Trajectory& q) {
  joint_state_t s = State(source, cmd_tick, 0.0);
  s.sample_offset_us = offset_us;
  const double t = cmd_tick * kPeriodS + offset_us * 1e-6;
  s.utime = 1000000 + std::llround(t * 1e6);  // the source's clock: each command on time
  for (int j = 0; j < kNumJoints; ++j) s.position[j] = q(j, t);
  return s;
}

// The simulator at the end of each 20 ms period, the hardware at 3 ms and 13 ms into it
// (a 100 Hz driver), for `seconds`.
void Feed(TwinComparer* c, const Trajectory& sim, const Trajectory& hw, double seconds = 4) {
  for (int64_t k = 0; k < std::llround(seconds / kPeriodS); ++k) {
    c->Add(Sampled(joint_state_t::SOURCE_HARDWARE, k, 3000, hw));
    c->Add(Sampled(joint_state_t::SOURCE_HARDWARE, k, 13000, hw));
    c->Add(Sampled(joint_state_t::SOURCE_SIM, k, 20000, sim));
  }
}

double Sine(int j, double t) {
  return 0.3 * (1 + 0.1 * j) * std::sin(2 * std::numbers::pi * 1.0 * t + 0.2 * j);
}

// Linear interpolation of the simulator's 50 Hz samples of a 1 Hz sine of amplitude up to
// 0.81 rad (joint 17) errs by at most A w^2 h^2 / 8 = 0.81 * 39.5 * 0.02^2 / 8 = 1.6e-3 rad.
constexpr double kInterpolationRad = 1.6e-3;

TEST(TwinCompareTest, SameTrajectorySampledAtOtherInstantsMeasuresNearZero) {
  TwinComparer c;
  Feed(&c, Sine, Sine);
  const TwinStats s = c.Stats();
  // Pairing the first states of a tick compares instants 17 ms apart: a large figure.
  EXPECT_GT(s.rms_rad, 0.02);
  EXPECT_EQ(s.measured.samples, 396);  // ticks 0 and 1 have no two commands before them
  EXPECT_LT(s.measured.max_abs_rad, kInterpolationRad);
  EXPECT_NEAR(s.measured.lag_s, 0.0, 0.001);
}

TEST(TwinCompareTest, ASineDelayedBySevenMillisecondsIsALagOfSevenMilliseconds) {
  TwinComparer c;
  Feed(&c, Sine, [](int j, double t) { return Sine(j, t - 0.007); });
  const TwinMeasure m = c.Stats().measured;
  EXPECT_GT(m.rms_rad, 0.005);  // the delay itself: 0.3 * 2 pi * 0.007 / sqrt(2)
  EXPECT_NEAR(m.lag_s, 0.007, 0.001);
  EXPECT_LT(m.rms_after_lag_offset_rad, kInterpolationRad);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_NEAR(m.offset_per_joint_rad[j], 0, 1e-3) << j;
}

TEST(TwinCompareTest, AConstantDifferenceIsReportedAsOffset) {
  TwinComparer c;
  const int knee2 = JointIndex(1, 1);  // leg 2's knee
  Feed(&c, Sine, [&](int j, double t) { return Sine(j, t) + (j == knee2 ? -0.05 : 0); });
  const TwinMeasure m = c.Stats().measured;
  EXPECT_NEAR(m.lag_s, 0.0, 0.001);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR(m.offset_per_joint_rad[j], j == knee2 ? -0.05 : 0.0, 1e-4) << j;
  }
  EXPECT_NEAR(m.max_abs_per_joint_rad[knee2], 0.05, kInterpolationRad);
  EXPECT_LT(m.rms_after_lag_offset_rad, kInterpolationRad);
}

TEST(TwinCompareTest, SplitsFiguresByTheLegsPhase) {
  TwinComparer c;
  // Leg 1 swings on odd ticks; its hip differs by 0.1 rad exactly then.
  const int hip1 = JointIndex(0, 0);  // leg 1's hip
  for (int64_t k = 0; k < 200; ++k) {
    std::array<bool, kNumLegs> lifted{};
    lifted[0] = k % 2 == 1;
    c.AddPhase(k, lifted);
  }
  for (int64_t k = 0; k < 200; ++k) {
    auto q = [&](int, double) { return 0.0; };
    auto hw = [&](int j, double) { return j == hip1 && k % 2 == 1 ? 0.1 : 0.0; };
    c.Add(Sampled(joint_state_t::SOURCE_SIM, k, 20000, q));
    c.Add(Sampled(joint_state_t::SOURCE_HARDWARE, k, 10000, hw));
  }
  const TwinMeasure m = c.Stats().measured;
  EXPECT_EQ(m.stance_rms_per_joint_rad[hip1], 0.0);
  EXPECT_NEAR(m.swing_rms_per_joint_rad[hip1], 0.1, 1e-12);
  EXPECT_NEAR(m.swing_max_abs_per_joint_rad[hip1], 0.1, 1e-12);
  EXPECT_EQ(m.swing_rms_per_joint_rad[JointIndex(1, 0)], 0.0);
  EXPECT_EQ(m.lag_s, 0.0);  // the simulator does not move: no lag to find
  EXPECT_GT(m.stance_samples, 0);
  EXPECT_GT(m.swing_samples, 0);
}

TEST(TwinCompareTest, StatesWithoutASampleOffsetOrWithGapsAreNotMeasured) {
  TwinComparer c;
  // No offset: left out of the measured figures (still paired by tick).
  c.Add(State(joint_state_t::SOURCE_SIM, 1, 0.0));
  joint_state_t hw = State(joint_state_t::SOURCE_HARDWARE, 1, 1.0);
  hw.sample_offset_us = -1;
  c.Add(hw);
  EXPECT_EQ(c.Stats().pairs, 1);
  EXPECT_EQ(c.Stats().measured.samples, 0);
  // Simulator states 10 periods apart: the hardware sample between them is not bridged.
  TwinComparer gap;
  auto q = [](int, double) { return 0.0; };
  gap.Add(Sampled(joint_state_t::SOURCE_SIM, 0, 20000, q));
  gap.Add(Sampled(joint_state_t::SOURCE_SIM, 10, 20000, q));
  gap.Add(Sampled(joint_state_t::SOURCE_HARDWARE, 5, 3000, q));
  EXPECT_EQ(gap.Stats().measured.samples, 0);
  // An absurd offset or tick is not a crash.
  joint_state_t bad = State(joint_state_t::SOURCE_HARDWARE, INT64_MAX, 0.0);
  bad.sample_offset_us = INT64_MAX;
  gap.Add(bad);
  EXPECT_EQ(gap.Stats().measured.samples, 0);
}

TEST(TwinCompareTest, RecentCoversOnlyTheLastWindowAndNamesTheWorstJoint) {
  TwinComparer c;
  // Joint 7 is 0.1 rad off for the first 2 s, then the twin agrees exactly.
  auto sim = [](int j, double t) { return 0.3 * std::sin(2 * t) + 0.01 * j; };
  auto hw = [&](int j, double t) { return sim(j, t) + (j == 7 && t < 2.0 ? 0.1 : 0.0); };
  Feed(&c, sim, hw, 4);
  EXPECT_EQ(c.newest_hardware_us(), std::llround((199 * kPeriodS + 0.013) * 1e6));
  const TwinMeasure run = c.Stats().measured;
  EXPECT_NEAR(run.max_abs_rad, 0.1, 1e-3);
  EXPECT_EQ(run.worst_joint, 7);
  // The live figure's whole-run part: the same zero-lag figures, without the lag search.
  EXPECT_EQ(c.WholeRunAtZeroLag().rms_rad, run.rms_rad);
  EXPECT_EQ(c.WholeRunAtZeroLag().max_abs_rad, run.max_abs_rad);
  EXPECT_EQ(c.WholeRunAtZeroLag().lag_s, 0.0);
  const TwinMeasure recent = c.Recent(1.0);
  EXPECT_LT(recent.max_abs_rad, 1e-3);  // interpolation only
  EXPECT_NEAR(recent.samples, 100, 2);  // 1 s of 100 Hz hardware states
  EXPECT_NEAR(c.Recent(3.0).max_abs_rad, 0.1, 1e-3);
  EXPECT_EQ(TwinComparer().Recent(1.0).worst_joint, -1);
}

}  // namespace
}  // namespace hexapod::launch

namespace hexapod::launch {
namespace {

// Each source's states on its own clock: a command applied at `applied_us`, sampled
// `offset_us` later.
joint_state_t Stamped(int8_t source, int64_t tick, double value, int64_t applied_us,
                      int64_t offset_us) {
  joint_state_t s = State(source, tick, value);
  s.sample_offset_us = offset_us;
  s.utime = applied_us + offset_us;
  return s;
}

TEST(TwinCompareTest, LeavesOutWhatFollowsACommandTheSimulatorSkipped) {
  // The simulator's state at the end of each period, the hardware's 5 ms into it; the
  // simulator never executed command 6 (it held 5 for two periods, then took 7), so the two
  // ran different commands around ticks 6 to 8: those hardware samples are not compared.
  TwinComparer c;
  for (int64_t tick = 1; tick <= 12; ++tick) {
    if (tick != 6) {
      c.Add(Stamped(joint_state_t::SOURCE_SIM, tick, 0.1 * tick, 20000 * tick, 20000));
    }
    // 0.001 rad off the simulator's line through its states at the period ends.
    const double hw = tick >= 6 && tick <= 8 ? 5.0 : 0.1 * (tick - 1) + 0.026;
    c.Add(Stamped(joint_state_t::SOURCE_HARDWARE, tick, hw, 20000 * tick, 5000));
  }
  const TwinMeasure m = c.Stats().measured;
  // Ticks 1 and 2 have no two commands before them; ticks 6 to 8 follow the skipped one.
  EXPECT_EQ(m.out_of_step, 5);
  EXPECT_EQ(m.samples, 7);
  EXPECT_NEAR(m.max_abs_rad, 0.001, 1e-9);  // the 5.0 rad samples are not in it
}

TEST(TwinCompareTest, LeavesOutWhatFollowsACommandTheHardwareHeldLonger) {
  // Command 6 reached the driver 12 ms late (a stall on the bus) and 7 on time: the
  // hardware held 5 for 32 ms and 6 for 8 ms, while the simulator ran every command a
  // period. The hardware's states then differ by what the timing did, not by the model:
  // 5's sample 30 ms after it, and those of 6, 7 and 8, are not compared.
  TwinComparer c;
  auto applied = [](int64_t tick) { return 20000 * tick + (tick == 6 ? 12000 : 0); };
  for (int64_t tick = 1; tick <= 12; ++tick) {
    c.Add(Stamped(joint_state_t::SOURCE_SIM, tick, 0.1 * tick, 20000 * tick, 20000));
    const bool timing = tick >= 6 && tick <= 8;
    c.Add(Stamped(joint_state_t::SOURCE_HARDWARE, tick, timing ? 5.0 : 0.1 * (tick - 1) + 0.026,
                  applied(tick), 5000));
    if (tick == 5) c.Add(Stamped(joint_state_t::SOURCE_HARDWARE, 5, 5.0, applied(5), 30000));
  }
  const TwinMeasure m = c.Stats().measured;
  EXPECT_EQ(m.out_of_step, 2 + 1 + 3);  // ticks 1 and 2; 5's late sample; 6, 7 and 8
  EXPECT_EQ(m.samples, 7);
  EXPECT_NEAR(m.max_abs_rad, 0.001, 1e-9);
}

// The hardware applies command 6 `late_us` after its time and the others on time, so it holds
// 5 for a period + late_us and 6 for a period - late_us. Each tick has a second hardware state
// 15 ms in; tick 3's is stamped 8 ms late: only a tick's first state dates the command.
TwinMeasure HardwareLate(int64_t late_us) {
  TwinComparer c;
  auto applied = [&](int64_t tick) { return 20000 * tick + (tick == 6 ? late_us : 0); };
  for (int64_t tick = 1; tick <= 12; ++tick) {
    c.Add(Stamped(joint_state_t::SOURCE_SIM, tick, 0.1 * tick, 20000 * tick, 20000));
    const double hw = 0.1 * (tick - 1) + 0.026;
    c.Add(Stamped(joint_state_t::SOURCE_HARDWARE, tick, hw, applied(tick), 5000));
    joint_state_t later =
        Stamped(joint_state_t::SOURCE_HARDWARE, tick, hw + 0.05, applied(tick), 15000);
    if (tick == 3) later.utime += 8000;
    c.Add(later);
  }
  return c.Stats().measured;
}

TEST(TwinCompareTest, AHoldWithinAQuarterPeriodIsInStepBeyondItNot) {
  const TwinMeasure inside = HardwareLate(4900);  // held 24.9 ms and 15.1 ms
  const TwinMeasure outside = HardwareLate(5100);
  EXPECT_EQ(inside.out_of_step, 2 * 2);           // ticks 1 and 2, both states
  EXPECT_EQ(outside.out_of_step, 2 * 2 + 3 * 2);  // and ticks 6, 7 and 8
  EXPECT_EQ(inside.samples, 20);
  EXPECT_EQ(outside.samples, 14);
}

}  // namespace
}  // namespace hexapod::launch
