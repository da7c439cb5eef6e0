#pragma once

// Translator between LCM messages and the twin comparer: the gait status's phase in, the
// live divergence figure out. Used alike by the live comparer and by --log.

#include <cstdint>

#include "hexapod/gait_status_t.hpp"
#include "hexapod/twin_divergence_t.hpp"
#include "launch/twin_compare.h"

namespace hexapod::launch {

/// Hands the legs' phase of `status` (its `lifted` flags, at its tick) to `comparer`.
void AddPhase(const gait_status_t& status, TwinComparer* comparer);

/// The live divergence message (seq left 0 for the publisher): the figures over the last
/// `window_s` of command time, and the whole run's rms and max.
twin_divergence_t ToDivergence(const TwinComparer& comparer, double window_s, int64_t rejected);

}  // namespace hexapod::launch
