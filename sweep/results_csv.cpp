// The results table of a sweep (sweep/results_csv.h).
#include "sweep/results_csv.h"

#include <cmath>
#include <cstdio>

#include "sweep/metrics.h"

namespace hexapod::sweep {
namespace {

// RFC 4180: a field with a comma, a quote or a line break is quoted, quotes doubled.
std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string FormatMetric(double value) {
  if (std::isnan(value)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", value);
  return buf;
}

std::string ResultsCsv(const std::vector<Axis>& axes, const std::vector<PointResult>& results) {
  std::string out = "point";
  auto field = [&out](const std::string& text) {
    out += ',';
    out += text;
  };
  for (const Axis& a : axes) field(CsvField(a.key));
  for (const std::string& name : MetricNames()) field(name);
  out += '\n';
  for (const PointResult& r : results) {
    out += std::to_string(r.index);
    for (const auto& [key, literal] : r.settings) field(CsvField(DisplayValue(literal)));
    for (const auto& [name, value] : r.metrics) field(FormatMetric(value));
    out += '\n';
  }
  return out;
}

}  // namespace hexapod::sweep
