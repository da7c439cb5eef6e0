#include "servo_driver/identify_plan.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace hexapod::servo::identify {
namespace {

// Appends a hold of `hold_s` at the present offset, then a step to `to`.
void HoldThenStep(Plan* p, double hold_s, double to) {
  const double t = p->knots.back().t_s + hold_s;
  p->knots.push_back({t, p->knots.back().offset_rad});
  p->knots.push_back({t, to});
}

void RampTo(Plan* p, double to, double speed) {
  const Knot& last = p->knots.back();
  p->knots.push_back({last.t_s + std::abs(to - last.offset_rad) / speed, to});
}

std::string Trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return std::string(s);
}

}  // namespace

std::string CheckSettings(const PlanSettings& s) {
  for (double v :
       {s.small_step_rad, s.large_step_rad, s.ramp_speed_rad_s, s.ramp_span_rad, s.hold_s}) {
    if (!std::isfinite(v) || v <= 0) return "every identification setting must be > 0";
  }
  if (s.small_step_rad * 2 > s.large_step_rad) return "the large step must be >= 2 small steps";
  if (s.ramp_span_rad > s.large_step_rad) return "the ramp span must be <= the large step";
  return {};
}

Plan MakePlan(const PlanSettings& s) {
  Plan p;
  const double a = s.small_step_rad;
  p.knots.push_back({0, 0});
  HoldThenStep(&p, 0.1, a);  // the first move: the gear on the rising flank
  p.fit_from_s = p.knots.back().t_s + 0.5 * s.hold_s;
  HoldThenStep(&p, s.hold_s, 2 * a);  // small steps (P gain), one reversal (backlash)
  HoldThenStep(&p, s.hold_s, a);
  HoldThenStep(&p, s.hold_s, 0);
  HoldThenStep(&p, s.hold_s, 0);
  for (int k = 0; k < 2; ++k) {  // ramps up and down: the reversals' dead time is the play
    RampTo(&p, s.ramp_span_rad, s.ramp_speed_rad_s);
    HoldThenStep(&p, 0.1, s.ramp_span_rad);
    RampTo(&p, 0, s.ramp_speed_rad_s);
    HoldThenStep(&p, 0.1, 0);
  }
  HoldThenStep(&p, s.hold_s, s.large_step_rad);  // the loop saturates: the no-load speed
  HoldThenStep(&p, s.hold_s, 0);
  HoldThenStep(&p, s.hold_s, 0);
  p.duration_s = p.knots.back().t_s;
  for (const Knot& k : p.knots) p.span_rad = std::max(p.span_rad, k.offset_rad);
  return p;
}

double GoalOffsetAt(const Plan& plan, double t_s) {
  if (plan.knots.empty() || !(t_s >= plan.knots.front().t_s)) return 0;
  // The last knot at or before t (the later of a step's two).
  const auto after = std::upper_bound(plan.knots.begin(), plan.knots.end(), t_s,
                                      [](double t, const Knot& k) { return t < k.t_s; });
  const Knot& k0 = *(after - 1);
  if (after == plan.knots.end()) return k0.offset_rad;
  const Knot& k1 = *after;
  const double f = (t_s - k0.t_s) / (k1.t_s - k0.t_s);
  return k0.offset_rad + f * (k1.offset_rad - k0.offset_rad);
}

int ChooseDirection(double start_rad, double span_rad, double min_rad, double max_rad) {
  if (!std::isfinite(start_rad) || start_rad < min_rad || start_rad > max_rad) return 0;
  if (start_rad + span_rad <= max_rad) return 1;
  if (start_rad - span_rad >= min_rad) return -1;
  return 0;
}

std::optional<std::vector<int>> ParseJoints(std::string_view text, const Calibration& cal,
                                            std::string* error) {
  std::vector<int> joints;
  size_t begin = 0;
  while (begin <= text.size()) {
    const size_t comma = std::min(text.find(',', begin), text.size());
    std::string item = Trim(text.substr(begin, comma - begin));
    begin = comma + 1;
    if (item.empty()) {
      *error = "empty joint in '" + std::string(text) + "'";
      return std::nullopt;
    }
    int joint = -1;
    if (std::all_of(item.begin(), item.end(), [](char c) { return std::isdigit(c); })) {
      const int id = item.size() <= 3 ? std::stoi(item) : 0;
      if (id >= 1 && id <= 252) joint = cal.JointOfId(static_cast<uint8_t>(id));
      if (joint < 0) {
        *error = "no joint is driven by servo id " + item + " (" + cal.source + ")";
        return std::nullopt;
      }
    } else {
      std::replace(item.begin(), item.end(), '_', '.');
      for (int j = 0; j < kNumJoints; ++j) {
        if (JointName(j) == item) joint = j;
      }
      if (joint < 0) {
        *error = "unknown joint '" + item + "' (leg1.hip .. leg6.ankle, or a servo id)";
        return std::nullopt;
      }
    }
    if (std::find(joints.begin(), joints.end(), joint) != joints.end()) {
      *error = "joint " + JointName(joint) + " named twice";
      return std::nullopt;
    }
    joints.push_back(joint);
  }
  return joints;
}

}  // namespace hexapod::servo::identify
