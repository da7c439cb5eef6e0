#include "launch/twin_compare_lcm.h"

#include <array>

namespace hexapod::launch {

void AddPhase(const gait_status_t& status, TwinComparer* comparer) {
  std::array<bool, kNumLegs> lifted{};
  for (int leg = 0; leg < kNumLegs; ++leg) lifted[leg] = status.lifted[leg];
  comparer->AddPhase(status.tick, lifted);
}

twin_divergence_t ToDivergence(const TwinComparer& comparer, double window_s, int64_t rejected) {
  const TwinMeasure run = comparer.WholeRunAtZeroLag();
  const TwinMeasure recent = comparer.Recent(window_s);
  twin_divergence_t m{};
  m.utime = comparer.newest_hardware_us();
  m.window_s = window_s;
  m.samples = recent.samples;
  m.rms_rad = recent.rms_rad;
  m.max_abs_rad = recent.max_abs_rad;
  m.worst_joint = static_cast<int8_t>(recent.worst_joint);
  m.lag_s = recent.lag_s;
  for (int j = 0; j < kNumJoints; ++j) m.rms_per_joint_rad[j] = recent.rms_per_joint_rad[j];
  m.run_rms_rad = run.rms_rad;
  m.run_max_abs_rad = run.max_abs_rad;
  m.rejected = rejected;
  return m;
}

}  // namespace hexapod::launch
