// Running one point and its result file (sweep/point_result.h).
#include "sweep/point_result.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "sweep/grid.h"
#include "sweep/mission.h"

namespace hexapod::sweep {
namespace {

using Json = nlohmann::ordered_json;
constexpr const char* kFormat = "hexapod-sweep point 1";

}  // namespace

PointResult RunPoint(const SweepPlan& plan, size_t index) {
  PointResult r;
  r.index = index;
  r.settings = PointSettings(plan.axes, index);
  r.metrics = NamedMetrics(RunMission(PointMission(plan, index)));
  return r;
}

std::string PointResultJson(const PointResult& r, std::string_view plan_fingerprint) {
  Json settings = Json::array();
  for (const auto& [key, literal] : r.settings) settings.push_back({key, literal});
  Json metrics = Json::object();
  for (const auto& [name, value] : r.metrics)
    metrics[name] = std::isfinite(value) ? Json(value) : Json(nullptr);
  const Json j = {{"format", kFormat},
                  {"plan", std::string(plan_fingerprint)},
                  {"point", r.index},
                  {"settings", settings},
                  {"metrics", metrics}};
  return j.dump(2) + "\n";
}

std::optional<PointResult> ParsePointResult(std::string_view text,
                                            std::string_view plan_fingerprint, size_t index) {
  try {
    const Json j = Json::parse(text);
    if (j.at("format") != kFormat || j.at("plan") != plan_fingerprint ||
        j.at("point").get<size_t>() != index)
      return std::nullopt;
    PointResult r;
    r.index = index;
    for (const Json& s : j.at("settings"))
      r.settings.emplace_back(s.at(0).get<std::string>(), s.at(1).get<std::string>());
    for (const std::string& name : MetricNames()) {
      const Json& v = j.at("metrics").at(name);
      r.metrics.emplace_back(
          name, v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>());
    }
    return r;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace hexapod::sweep
