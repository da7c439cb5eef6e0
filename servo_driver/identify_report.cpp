#include "servo_driver/identify_report.h"

#include <algorithm>
#include <cstdio>

namespace hexapod::servo::identify {
namespace {

template <typename Get>
double Median(const std::vector<JointResult>& rs, Get get) {
  std::vector<double> v;
  for (const auto& r : rs) v.push_back(get(r));
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string Format(const char* format, auto... args) {
  char text[512];
  std::snprintf(text, sizeof text, format, args...);
  return text;
}

}  // namespace

std::string SummaryLine(const JointResult& r) {
  const double s = r.run.elapsed_us * 1e-6;
  return Format(
      "%-10s id %3d: no_load_speed %.4f rad/s, position_p_gain %d (table %d), backlash %.5f "
      "rad, rms %.5f rad over %d reads (%.0f/s), %.1f s on the bus + %.1f s fitting",
      r.name.c_str(), r.run.id, r.fit.params.no_load_speed_rad_s, r.fit.params.p_gain,
      r.run.table.p, r.fit.params.backlash_rad, r.fit.rms_rad,
      static_cast<int>(r.run.record.positions.size()),
      s > 0 ? r.run.record.positions.size() / s : 0.0, s, r.fit_s);
}

std::string ReportToml(const std::vector<JointResult>& results) {
  std::string t =
      "# hexapod-servo --identify: the servo model's parameters fitted to the position\n"
      "# responses of unloaded joints (servo_driver/README.md, \"Identification\"). Merge the\n"
      "# [servo] keys below into the robot description's [servo] (config/tigerbug.toml).\n"
      "# joint      id  no_load_speed  position_p_gain  backlash   rms_rad   table P/I/D    "
      "reads\n";
  for (const auto& r : results) {
    t += Format("#   %-10s %3d  %-13.4f  %-15d  %-9.5f  %-8.5f  %d/%d/%d  %d\n", r.name.c_str(),
                r.run.id, r.fit.params.no_load_speed_rad_s, r.fit.params.p_gain,
                r.fit.params.backlash_rad, r.fit.rms_rad, r.run.table.p, r.run.table.i,
                r.run.table.d, static_cast<int>(r.run.record.positions.size()));
  }
  const int n = static_cast<int>(results.size());
  const double p = Median(results, [](const JointResult& r) { return r.fit.params.p_gain; });
  const double table_p = Median(results, [](const JointResult& r) { return r.run.table.p; });
  t += "# Not identified here: stall_torque (needs a load), the D gain apart from P (the\n"
       "# model's loop is first order: D trades against P; the tables' D is kept),\n"
       "# position_i_gain and the feedforward (the tables'), control_rate.\n";
  t += "[servo]\n";
  t += Format(
      "no_load_speed = %.4f     # rad/s, median of %d joint(s)\n",
      Median(results, [](const JointResult& r) { return r.fit.params.no_load_speed_rad_s; }), n);
  t += Format("position_p_gain = %.0f     # from the response; the control tables hold %.0f\n", p,
              table_p);
  t += Format("backlash = %.5f       # rad\n",
              Median(results, [](const JointResult& r) { return r.fit.params.backlash_rad; }));
  return t;
}

}  // namespace hexapod::servo::identify
