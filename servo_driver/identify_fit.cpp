#include "servo_driver/identify_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace hexapod::servo::identify {
namespace {

// The search variables, chosen to be nearly independent: the no-load speed (saturated
// moves), the log of the linear loop's gain no_load_speed x P (small moves), the backlash.
struct Bounds {
  double lo, hi;
  bool log;
};
constexpr std::array<Bounds, 3> kBounds{{
    {0.2, 40.0, true},   // no-load speed, rad/s
    {2.0, 2.0e5, true},  // no_load_speed x P, rad/s
    {0.0, 0.05, false},  // backlash, rad
}};
constexpr int kGridPoints = 25;
constexpr int kGoldenIterations = 30;
constexpr int kGridSweeps = 2;
constexpr int kRestarts = 3;
constexpr int kNelderMeadIterations = 120;
constexpr int kPolishRounds = 1;

servo_model::Params With(const servo_model::Params& start, const std::array<double, 3>& x) {
  servo_model::Params p = start;
  p.no_load_speed_rad_s = x[0];
  p.p_gain = static_cast<int>(std::clamp<long>(std::lround(x[1] / x[0]), 1, 16383));
  p.backlash_rad = x[2];
  return p;
}

// Golden-section search for the minimum of f on [a, b] (in the search's own coordinate u:
// log or linear); returns the best u seen.
double Golden(const std::function<double(double)>& f, double a, double b, double best_u,
              double best_f) {
  const double r = (std::sqrt(5.0) - 1) / 2;
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = f(c), fd = f(d);
  for (int i = 0; i < kGoldenIterations; ++i) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - r * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + r * (b - a);
      fd = f(d);
    }
  }
  if (fc < best_f) best_u = c, best_f = fc;
  if (fd < best_f) best_u = d;
  return best_u;
}

// Nelder-Mead (reflection 1, expansion 2, contraction and shrink 1/2) from `x0` with the
// simplex's edges `step`; returns the best vertex, its cost in *best.
std::array<double, 3> NelderMead(const std::function<double(const std::array<double, 3>&)>& f,
                                 const std::array<double, 3>& x0, const std::array<double, 3>& step,
                                 int iterations, double* best) {
  using Point = std::array<double, 3>;
  constexpr size_t n = 3;
  std::array<Point, n + 1> v;
  std::array<double, n + 1> c;
  v[0] = x0;
  c[0] = f(x0);
  for (size_t i = 0; i < n; ++i) {
    v[i + 1] = x0;
    v[i + 1][i] += step[i];
    c[i + 1] = f(v[i + 1]);
  }
  auto along = [](const Point& from, const Point& to, double t) {
    Point p;
    for (size_t i = 0; i < n; ++i) p[i] = from[i] + t * (to[i] - from[i]);
    return p;
  };
  for (int it = 0; it < iterations; ++it) {
    std::array<size_t, n + 1> order{0, 1, 2, 3};
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return c[a] < c[b]; });
    const size_t lo = order[0], hi = order[n], second = order[n - 1];
    Point centre{};
    for (size_t k = 0; k <= n; ++k) {
      if (k == hi) continue;
      for (size_t i = 0; i < n; ++i) centre[i] += v[k][i] / n;
    }
    const Point r = along(v[hi], centre, 2.0);
    const double cr = f(r);
    if (cr < c[lo]) {
      const Point e = along(v[hi], centre, 3.0);
      const double ce = f(e);
      if (ce < cr) {
        v[hi] = e, c[hi] = ce;
      } else {
        v[hi] = r, c[hi] = cr;
      }
    } else if (cr < c[second]) {
      v[hi] = r, c[hi] = cr;
    } else {
      const Point k = cr < c[hi] ? along(v[hi], centre, 1.5) : along(v[hi], centre, 0.5);
      const double ck = f(k);
      if (ck < std::min(cr, c[hi])) {
        v[hi] = k, c[hi] = ck;
      } else {
        for (size_t m = 0; m <= n; ++m) {
          if (m == lo) continue;
          v[m] = along(v[lo], v[m], 0.5);
          c[m] = f(v[m]);
        }
      }
    }
  }
  const size_t b = static_cast<size_t>(std::min_element(c.begin(), c.end()) - c.begin());
  *best = c[b];
  return v[b];
}

}  // namespace

std::vector<double> Simulate(const Record& record, const servo_model::Params& params) {
  std::vector<double> out;
  if (record.positions.empty()) return out;
  out.reserve(record.positions.size());
  const double tpr = params.TicksPerRad();
  servo_model::State s = servo_model::AtRest(record.positions.front().ticks / tpr);
  double goal = s.output_rad;
  int64_t t = record.positions.front().t_us;
  size_t g = 0;
  // Goals written before the first read: the last of them holds from the start.
  for (; g < record.goals.size() && record.goals[g].t_us <= t; ++g) {
    goal = record.goals[g].ticks / tpr;
  }
  for (const TimedTicks& pos : record.positions) {
    for (; g < record.goals.size() && record.goals[g].t_us <= pos.t_us; ++g) {
      servo_model::Step(params, goal, 0, (record.goals[g].t_us - t) * 1e-6, &s);
      t = std::max(t, record.goals[g].t_us);
      goal = record.goals[g].ticks / tpr;
    }
    if (pos.t_us > t) {
      servo_model::Step(params, goal, 0, (pos.t_us - t) * 1e-6, &s);
      t = pos.t_us;
    }
    out.push_back(s.output_rad);
  }
  return out;
}

double RmsError(const Record& record, const servo_model::Params& params, int* samples) {
  const std::vector<double> sim = Simulate(record, params);
  const double tpr = params.TicksPerRad();
  double sum = 0;
  int n = 0;
  for (size_t i = 0; i < sim.size(); ++i) {
    if (record.positions[i].t_us < record.fit_from_us) continue;
    const double e = sim[i] - record.positions[i].ticks / tpr;
    sum += e * e;
    ++n;
  }
  if (samples) *samples = n;
  return n > 0 ? std::sqrt(sum / n) : 0;
}

FitResult Fit(const Record& record, const servo_model::Params& start) {
  FitResult result;
  result.params = start;
  int n = 0;
  RmsError(record, start, &n);
  result.samples = n;
  if (n < 20) return result;

  std::array<double, 3> x{start.no_load_speed_rad_s,
                          start.no_load_speed_rad_s * std::max(start.p_gain, 1),
                          start.backlash_rad};
  for (size_t i = 0; i < x.size(); ++i) {
    x[i] = std::clamp(std::isfinite(x[i]) ? x[i] : kBounds[i].lo, kBounds[i].lo, kBounds[i].hi);
  }
  auto to_u = [](size_t i, double v) { return kBounds[i].log ? std::log(v) : v; };
  auto from_u = [](size_t i, double u) { return kBounds[i].log ? std::exp(u) : u; };
  double best = RmsError(record, With(start, x));
  int evaluations = 1;
  auto cost_along = [&](size_t i) {
    return [&, i](double u) {
      std::array<double, 3> y = x;
      y[i] = from_u(i, u);
      ++evaluations;
      return RmsError(record, With(start, y));
    };
  };

  // A coarse grid over each variable's whole range, then golden-section searches in the
  // cells around the best point, shrinking round by round.
  std::array<double, 3> cell{};
  for (int sweep = 0; sweep < kGridSweeps; ++sweep) {
    for (size_t i = 0; i < x.size(); ++i) {
      const double lo = to_u(i, kBounds[i].lo), hi = to_u(i, kBounds[i].hi);
      cell[i] = (hi - lo) / (kGridPoints - 1);
      const auto f = cost_along(i);
      for (int k = 0; k < kGridPoints; ++k) {
        const double u = lo + k * cell[i];
        const double c = f(u);
        if (c < best) best = c, x[i] = from_u(i, u);
      }
    }
  }
  // The variables are coupled (a valley along no_load_speed x P at constant saturated
  // speed...): Nelder-Mead from the grid's best, restarted, then a golden-section polish.
  using Point = std::array<double, 3>;
  auto cost_u = [&](const Point& u) {
    Point y;
    for (size_t i = 0; i < y.size(); ++i) {
      const double lo = to_u(i, kBounds[i].lo), hi = to_u(i, kBounds[i].hi);
      y[i] = from_u(i, std::clamp(u[i], lo, hi));
    }
    ++evaluations;
    return RmsError(record, With(start, y));
  };
  // Several starts along the backlash (its dead time trades against the loop's lag).
  Point u_best{};
  double best_all = HUGE_VAL;
  for (double play : {-1.0, 0.002, 0.006, 0.012, 0.024}) {
    Point u;
    for (size_t i = 0; i < x.size(); ++i) u[i] = to_u(i, x[i]);
    if (play >= 0) u[2] = play;
    double c = cost_u(u);
    for (int restart = 0; restart < kRestarts; ++restart) {
      Point step = cell;
      for (double& v : step) v *= std::pow(0.25, restart);
      u = NelderMead(cost_u, u, step, kNelderMeadIterations, &c);
    }
    if (c < best_all) best_all = c, u_best = u;
  }
  best = best_all;
  for (size_t i = 0; i < x.size(); ++i) {
    const double lo = to_u(i, kBounds[i].lo), hi = to_u(i, kBounds[i].hi);
    x[i] = from_u(i, std::clamp(u_best[i], lo, hi));
  }
  for (int round = 0; round < kPolishRounds; ++round) {
    for (size_t i = 0; i < x.size(); ++i) {
      const double lo = to_u(i, kBounds[i].lo), hi = to_u(i, kBounds[i].hi);
      const double u0 = to_u(i, x[i]), half = 0.05 * cell[i];
      const double u =
          Golden(cost_along(i), std::max(lo, u0 - half), std::min(hi, u0 + half), u0, best);
      x[i] = from_u(i, u);
      best = RmsError(record, With(start, x));
      ++evaluations;
    }
  }
  result.params = With(start, x);
  result.rms_rad = RmsError(record, result.params, &result.samples);
  result.evaluations = evaluations;
  result.ok = true;
  return result;
}

}  // namespace hexapod::servo::identify
