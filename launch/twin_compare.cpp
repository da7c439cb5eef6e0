#include "launch/twin_compare.h"

#include <algorithm>
#include <cmath>
#include <span>

namespace hexapod::launch {
namespace {
constexpr size_t kKeepTicks = 64;

void Trim(std::map<int64_t, joint_state_t>& m) {
  while (m.size() > kKeepTicks) m.erase(m.begin());
}

// Sums of one joint's squared differences and their largest magnitude.
struct Spread {
  double sum_sq = 0, max_abs = 0;
  int64_t n = 0;
  void Add(double d) {
    sum_sq += d * d;
    max_abs = std::max(max_abs, std::abs(d));
    ++n;
  }
  double Rms() const { return n ? std::sqrt(sum_sq / n) : 0; }
};

template <class S>
bool Interpolate(const std::vector<S>& s, int64_t t_us, int j, int64_t max_gap_us, double* v) {
  auto hi =
      std::lower_bound(s.begin(), s.end(), t_us, [](const S& a, int64_t t) { return a.t_us < t; });
  if (hi == s.end()) return false;
  if (hi->t_us == t_us) {
    if (!hi->valid[j]) return false;
    *v = hi->position[j];
    return true;
  }
  if (hi == s.begin()) return false;
  const auto lo = hi - 1;
  if (!lo->valid[j] || !hi->valid[j] || hi->t_us - lo->t_us > max_gap_us) return false;
  const double a = static_cast<double>(t_us - lo->t_us) / static_cast<double>(hi->t_us - lo->t_us);
  *v = lo->position[j] + a * (hi->position[j] - lo->position[j]);
  return true;
}
}  // namespace

TwinComparer::TwinComparer(TwinConfig config) : config_(config) {}

void TwinComparer::Add(const joint_state_t& state) {
  if (state.cmd_tick < 0) return;
  const bool is_sim = state.source == joint_state_t::SOURCE_SIM;
  if (!is_sim && state.source != joint_state_t::SOURCE_HARDWARE) return;
  Keep(state, is_sim ? &sim_samples_ : &hw_samples_);
  auto& mine = is_sim ? sim_ : hw_;
  auto& other = is_sim ? hw_ : sim_;
  // Compare the first state of each source that reports a given command tick: by then
  // both have started executing that command.
  if (mine.count(state.cmd_tick)) return;
  mine[state.cmd_tick] = state;
  Trim(mine);
  auto it = other.find(state.cmd_tick);
  if (it != other.end()) Compare(is_sim ? state : it->second, is_sim ? it->second : state);
}

void TwinComparer::Keep(const joint_state_t& state, std::vector<Sample>* samples) {
  // A bad offset or tick would put the sample anywhere on the axis: leave it out.
  constexpr int64_t kMaxTick = int64_t{1} << 40;
  if (state.sample_offset_us < 0 || state.sample_offset_us > int64_t{3600} * 1000000 ||
      state.cmd_tick > kMaxTick || !std::isfinite(config_.command_period_s)) {
    return;
  }
  if (static_cast<int64_t>(samples->size()) >= config_.max_samples) {
    ++dropped_;
    return;
  }
  Sample s;
  s.cmd_tick = state.cmd_tick;
  s.offset_us = state.sample_offset_us;
  s.t_us = std::llround(config_.command_period_s * 1e6 * static_cast<double>(state.cmd_tick)) +
           state.sample_offset_us;
  for (int j = 0; j < kNumJoints; ++j) {
    s.valid[j] = state.valid[j] && std::isfinite(state.position[j]);
    s.position[j] = s.valid[j] ? state.position[j] : 0;
  }
  // In time order (states arrive almost in order: the search from the end is short), after
  // any of the same time, as they arrived.
  auto at = samples->end();
  while (at != samples->begin() && (at - 1)->t_us > s.t_us) --at;
  samples->insert(at, s);
  auto& applied = samples == &sim_samples_ ? sim_applied_us_ : hw_applied_us_;
  // A source time before its own offset is bad; such a command counts as not applied.
  if (state.utime >= state.sample_offset_us) {
    applied.emplace(s.cmd_tick, state.utime - state.sample_offset_us);
  }
  if (samples == &hw_samples_) newest_hw_us_ = std::max(newest_hw_us_, s.t_us);
}

void TwinComparer::AddPhase(int64_t tick, const std::array<bool, kNumLegs>& lifted) {
  if (static_cast<int64_t>(lifted_.size()) >= config_.max_samples) return;
  lifted_[tick] = lifted;
}

void TwinComparer::Compare(const joint_state_t& sim, const joint_state_t& hw) {
  ++pairs_;
  for (int j = 0; j < kNumJoints; ++j) {
    if (!sim.valid[j] || !hw.valid[j]) continue;
    const double d = sim.position[j] - hw.position[j];
    if (!std::isfinite(d)) continue;
    sum_sq_[j] += d * d;
    ++count_[j];
    max_abs_[j] = std::max(max_abs_[j], std::abs(d));
  }
}

TwinMeasure TwinComparer::Recent(double window_s) const {
  if (newest_hw_us_ < 0 || !std::isfinite(window_s)) return {};
  return Measure(newest_hw_us_ - std::llround(std::clamp(window_s, 0.0, 1e6) * 1e6));
}

TwinMeasure TwinComparer::WholeRunAtZeroLag() const { return Measure(INT64_MIN, false); }

TwinMeasure TwinComparer::Measure(int64_t from_us, bool with_lag) const {
  TwinMeasure m;
  const std::vector<Sample>& sim = sim_samples_;
  const std::span<const Sample> hw(
      std::lower_bound(hw_samples_.begin(), hw_samples_.end(), from_us,
                       [](const Sample& a, int64_t t) { return a.t_us < t; }),
      hw_samples_.end());
  // Neighbours more than one command period apart (and a half, for the jitter): a state is
  // missing between them, and a swinging joint turns too far in two periods (0.2 rad at
  // 5 rad/s) for a straight line across the gap to stand in for it.
  const int64_t max_gap_us = std::llround(1.5 * config_.command_period_s * 1e6);

  // Both executed the same commands at the same times before the sample (out_of_step).
  const int64_t period_us = std::llround(config_.command_period_s * 1e6);
  auto held_a_period = [&](const std::map<int64_t, int64_t>& applied, int64_t tick) {
    const auto from = applied.find(tick), to = applied.find(tick + 1);
    if (from == applied.end() || to == applied.end()) return false;
    const int64_t held = to->second - from->second;  // both >= 0: no overflow
    return held >= period_us - period_us / 4 && held <= period_us + period_us / 4;
  };
  auto in_step = [&](const Sample& h) {
    if (h.offset_us > period_us + period_us / 4) return false;
    for (const auto* applied : {&sim_applied_us_, &hw_applied_us_}) {
      if (!held_a_period(*applied, h.cmd_tick - 2) || !held_a_period(*applied, h.cmd_tick - 1)) {
        return false;
      }
    }
    return true;
  };

  // Zero lag: per joint and per phase.
  std::array<Spread, kNumJoints> all, stance, swing;
  for (const Sample& h : hw) {
    if (!in_step(h)) {
      ++m.out_of_step;
      continue;
    }
    const auto phase = lifted_.find(h.cmd_tick);
    bool counted = false;
    for (int j = 0; j < kNumJoints; ++j) {
      double s = 0;
      if (!h.valid[j] || !Interpolate(sim, h.t_us, j, max_gap_us, &s)) continue;
      const double d = h.position[j] - s;
      all[j].Add(d);
      counted = true;
      if (phase != lifted_.end()) (phase->second[j / kJointsPerLeg] ? swing : stance)[j].Add(d);
    }
    if (counted) ++m.samples;
  }
  double total_sq = 0;
  int64_t total_n = 0;
  for (int j = 0; j < kNumJoints; ++j) {
    m.rms_per_joint_rad[j] = all[j].Rms();
    m.max_abs_per_joint_rad[j] = all[j].max_abs;
    if (all[j].n > 0 && (m.worst_joint < 0 || all[j].max_abs > m.max_abs_rad)) {
      m.max_abs_rad = all[j].max_abs;
      m.worst_joint = j;
    }
    total_sq += all[j].sum_sq;
    total_n += all[j].n;
    m.stance_rms_per_joint_rad[j] = stance[j].Rms();
    m.stance_max_abs_per_joint_rad[j] = stance[j].max_abs;
    m.swing_rms_per_joint_rad[j] = swing[j].Rms();
    m.swing_max_abs_per_joint_rad[j] = swing[j].max_abs;
    m.stance_samples += stance[j].n;
    m.swing_samples += swing[j].n;
  }
  m.rms_rad = total_n ? std::sqrt(total_sq / total_n) : 0;
  if (total_n == 0 || !with_lag) return m;

  // Lag: the cross-correlation of hardware(t) and simulator(t - lag), on a grid, then a
  // parabola through the best point and its neighbours. Per joint, the covariance divided
  // by the interpolated simulator's standard deviation: linear interpolation shrinks a
  // curve between samples by an amount that depends on the lag, and would otherwise pull
  // the peak towards the simulator's sample instants. Summed over joints, weighted so by
  // the hardware's spread. Only hardware samples with the simulator around them at every
  // lag searched count, so that every lag is scored on the same samples. A long run is
  // scored on every k-th sample, at most kLagSamples of them, so the search stays cheap.
  constexpr size_t kLagSamples = 4000;
  const size_t stride = hw.size() / kLagSamples + 1;
  const int64_t step_us = std::max<int64_t>(1, std::llround(config_.lag_step_s * 1e6));
  const int64_t steps = std::max<int64_t>(0, std::llround(config_.max_lag_s * 1e6) / step_us);
  const int64_t reach_us = steps * step_us;
  std::array<std::vector<const Sample*>, kNumJoints> usable;
  for (size_t k = 0; k < hw.size(); k += stride) {
    const Sample& h = hw[k];
    if (!in_step(h)) continue;
    for (int j = 0; j < kNumJoints; ++j) {
      double s = 0;
      if (h.valid[j] && Interpolate(sim, h.t_us - reach_us, j, max_gap_us, &s) &&
          Interpolate(sim, h.t_us + reach_us, j, max_gap_us, &s)) {
        usable[j].push_back(&h);
      }
    }
  }
  auto correlation = [&](int64_t lag_us) {
    double score = 0;
    for (int j = 0; j < kNumJoints; ++j) {
      double sx = 0, sy = 0, sxy = 0, syy = 0;
      int64_t n = 0;
      for (const Sample* h : usable[j]) {
        double s = 0;
        if (!Interpolate(sim, h->t_us - lag_us, j, max_gap_us, &s)) continue;
        sx += h->position[j];
        sy += s;
        sxy += h->position[j] * s;
        syy += s * s;
        ++n;
      }
      if (n < 2) continue;
      const double var_y = syy / n - (sy / n) * (sy / n);
      if (var_y <= 1e-18) continue;  // a still joint says nothing about the lag
      score += (sxy / n - (sx / n) * (sy / n)) / std::sqrt(var_y);
    }
    return score;
  };
  std::vector<double> score(2 * steps + 1);
  for (int64_t k = -steps; k <= steps; ++k) score[k + steps] = correlation(k * step_us);
  // Zero unless another lag correlates strictly better (a still trajectory has no lag).
  int64_t best = steps;
  for (int64_t k = 0; k < static_cast<int64_t>(score.size()); ++k) {
    if (score[k] > score[best]) best = k;
  }
  double lag_us = static_cast<double>((best - steps) * step_us);
  if (best > 0 && best + 1 < static_cast<int64_t>(score.size())) {
    const double a = score[best - 1], b = score[best], c = score[best + 1];
    const double curvature = a - 2 * b + c;
    if (curvature < 0) lag_us += 0.5 * (a - c) / curvature * static_cast<double>(step_us);
  }
  m.lag_s = lag_us * 1e-6;

  // Offset and the rest, at that lag.
  const int64_t lag_i = std::llround(lag_us);
  std::array<double, kNumJoints> sum{};
  std::array<std::vector<double>, kNumJoints> diffs;
  for (const Sample& h : hw) {
    if (!in_step(h)) continue;
    for (int j = 0; j < kNumJoints; ++j) {
      double s = 0;
      if (!h.valid[j] || !Interpolate(sim, h.t_us - lag_i, j, max_gap_us, &s)) continue;
      diffs[j].push_back(h.position[j] - s);
      sum[j] += diffs[j].back();
    }
  }
  double rest_sq = 0;
  int64_t rest_n = 0;
  for (int j = 0; j < kNumJoints; ++j) {
    if (diffs[j].empty()) continue;
    m.offset_per_joint_rad[j] = sum[j] / static_cast<double>(diffs[j].size());
    Spread rest;
    for (double d : diffs[j]) rest.Add(d - m.offset_per_joint_rad[j]);
    m.rms_after_lag_offset_per_joint_rad[j] = rest.Rms();
    rest_sq += rest.sum_sq;
    rest_n += rest.n;
  }
  m.rms_after_lag_offset_rad = rest_n ? std::sqrt(rest_sq / rest_n) : 0;
  return m;
}

TwinStats TwinComparer::Stats() const {
  TwinStats s;
  s.pairs = pairs_;
  double total_sq = 0;
  int64_t total_n = 0;
  for (int j = 0; j < kNumJoints; ++j) {
    s.max_abs_per_joint_rad[j] = max_abs_[j];
    s.rms_per_joint_rad[j] = count_[j] ? std::sqrt(sum_sq_[j] / count_[j]) : 0;
    s.max_abs_rad = std::max(s.max_abs_rad, max_abs_[j]);
    total_sq += sum_sq_[j];
    total_n += count_[j];
  }
  s.rms_rad = total_n ? std::sqrt(total_sq / total_n) : 0;
  s.measured = Measure(INT64_MIN);
  return s;
}

}  // namespace hexapod::launch
