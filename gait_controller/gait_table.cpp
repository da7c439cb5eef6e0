#include "gait_controller/gait_table.h"

#include <algorithm>

namespace hexapod::gait {
namespace {

GaitTable MakeTable(std::string name,
                    std::initializer_list<std::initializer_list<int>> legs_1_based) {
  GaitTable t;
  t.name = std::move(name);
  for (auto phase : legs_1_based) {
    std::array<bool, kNumLegs> p{};
    for (int leg : phase) p[leg - 1] = true;
    t.phases.push_back(p);
  }
  return t;
}

}  // namespace

bool GaitTable::Absent(int leg) const {
  for (const auto& p : phases)
    if (p[leg]) return false;
  return true;
}

bool GaitTable::IsValid() const {
  if (phases.size() < 2) return false;
  int absent = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    int n = 0;
    for (const auto& p : phases) n += p[leg] ? 1 : 0;
    if (n > 1) return false;
    absent += n == 0 ? 1 : 0;
  }
  for (const auto& p : phases)
    if (std::none_of(p.begin(), p.end(), [](bool b) { return b; })) return false;
  return absent <= 1;
}

const GaitTable& PairGait() {
  static const GaitTable t = MakeTable("pair", {{1, 4}, {2, 5}, {3, 6}});
  return t;
}
const GaitTable& TripodGait() {
  static const GaitTable t = MakeTable("tripod", {{1, 3, 5}, {2, 4, 6}});
  return t;
}
const GaitTable& WaveGait() {
  static const GaitTable t = MakeTable("wave", {{1}, {2}, {3}, {4}, {5}, {6}});
  return t;
}

const GaitTable& FiveLegGait(int failed_leg) {
  static const std::array<GaitTable, kNumLegs> tables = [] {
    std::array<GaitTable, kNumLegs> t;
    for (int m = 0; m < kNumLegs; ++m) {
      auto leg = [m](int offset) { return (m + offset) % kNumLegs + 1; };  // 1-based
      t[m] = MakeTable("five-" + std::to_string(m + 1),
                       {{leg(2), leg(4)}, {leg(5)}, {leg(3)}, {leg(1)}});
    }
    return t;
  }();
  return tables[failed_leg];
}

const GaitTable* GaitByName(std::string_view name) {
  if (name == "pair") return &PairGait();
  if (name == "tripod") return &TripodGait();
  if (name == "wave") return &WaveGait();
  return nullptr;
}

double FootLiftDelta(int k, int k_max, double lift_mag) {
  return lift_mag * (0.5 - static_cast<double>(k) / k_max) / 1000.0;
}

double FootLiftCumulative(int k, int k_max) {
  if (k < 0 || k >= k_max) return 0.0;
  return static_cast<double>(k + 1) * static_cast<double>(k_max - k) / (2.0 * k_max);
}

double FootHeightAfter(int k, int k_max, double lift_mag) {
  return lift_mag / 1000.0 * FootLiftCumulative(k, k_max);
}

double DiscreteApexFactor(int k_max) {
  // C(k) is a downward parabola in k with its top at k = (k_max - 1) / 2.
  const int k_lo = (k_max - 1) / 2;
  return std::max(FootLiftCumulative(k_lo, k_max), FootLiftCumulative(k_lo + 1, k_max));
}

double LiftMagnitudeForHeight(double foot_height_m, int k_max) {
  return foot_height_m * 1000.0 / DiscreteApexFactor(k_max);
}

double ContinuousApex(int k_max, double lift_mag) { return lift_mag * k_max / 8.0 / 1000.0; }

double SwingFraction(int k, int k_max) { return k >= 1 ? 1.0 / k_max : 0.0; }

double PushFraction(int k, int k_max, int num_phases) {
  return k >= 1 ? -1.0 / (static_cast<double>(num_phases - 1) * k_max) : 0.0;
}

}  // namespace hexapod::gait
