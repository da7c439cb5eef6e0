// The sweep plan and its JSON form (sweep/sweep_plan.h).
#include "sweep/sweep_plan.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "robot_model/fnv1a.h"
#include "sweep/grid.h"
#include "sweep/sweep_error.h"

namespace hexapod::sweep {
namespace {

using Json = nlohmann::ordered_json;
constexpr const char* kFormat = "hexapod-sweep plan 1";

}  // namespace

std::string PlanJson(const SweepPlan& p) {
  Json axes = Json::array();
  for (const Axis& a : p.axes) axes.push_back({{"key", a.key}, {"values", a.values}});
  const Json j = {
      {"format", kFormat},
      {"script", {{"source", p.script_source}, {"text", p.script_text}}},
      {"robot", {{"source", p.configs.robot_source}, {"text", p.configs.robot_toml}}},
      {"sim", {{"source", p.configs.sim_source}, {"text", p.configs.sim_toml}}},
      {"duration_s", p.duration_s},
      {"start", p.start},
      {"axes", axes},
  };
  return j.dump(2) + "\n";
}

SweepPlan ParsePlanJson(std::string_view text, std::string_view source) {
  try {
    const Json j = Json::parse(text);
    if (j.at("format") != kFormat)
      throw SweepError(std::string(source) + ": not a hexapod-sweep plan (format " +
                       j.at("format").dump() + ")");
    SweepPlan p;
    p.script_source = j.at("script").at("source").get<std::string>();
    p.script_text = j.at("script").at("text").get<std::string>();
    p.configs.robot_source = j.at("robot").at("source").get<std::string>();
    p.configs.robot_toml = j.at("robot").at("text").get<std::string>();
    p.configs.sim_source = j.at("sim").at("source").get<std::string>();
    p.configs.sim_toml = j.at("sim").at("text").get<std::string>();
    p.duration_s = j.at("duration_s").get<double>();
    p.start = j.at("start").get<std::string>();
    for (const Json& a : j.at("axes"))
      p.axes.push_back(
          {a.at("key").get<std::string>(), a.at("values").get<std::vector<std::string>>()});
    return p;
  } catch (const nlohmann::json::exception& e) {
    throw SweepError(std::string(source) + ": not a valid sweep plan: " + e.what());
  }
}

std::string PlanFingerprint(const SweepPlan& plan) {
  const uint64_t h = Fnv1a(kFnv1aOffset, PlanJson(plan));
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

MissionSetup PointMission(const SweepPlan& plan, size_t index) {
  PointConfig c = ApplySettings(plan.configs, PointSettings(plan.axes, index));
  MissionSetup m;
  m.robot = std::move(c.robot);
  m.sim = c.sim;
  m.controller = c.controller;
  try {
    m.script = teleop::ParseCommandScript(plan.script_text, plan.script_source);
  } catch (const teleop::ScriptError& e) {
    throw SweepError(e.what());
  }
  m.duration_s = plan.duration_s;
  try {
    m.start = sim::ParseStartPose(plan.start);
  } catch (const ConfigError& e) {
    throw SweepError(std::string("--start: ") + e.what());
  }
  return m;
}

void CheckPlan(const SweepPlan& plan) {
  CheckDistinctKeys(plan.axes);
  if (!std::isfinite(plan.duration_s) || plan.duration_s < 0)
    throw SweepError("--duration must be a finite number >= 0");
  PointCount(plan.axes);  // throws for an empty axis or too many points
  const MissionSetup first = PointMission(plan, 0);
  if (first.duration_s <= 0 && first.script.end_s <= 0)
    throw SweepError(plan.script_source + ": the script has no length; give --duration");
  // Every value of every axis, with the other axes at their first values: a bad value is
  // found before any point runs, at the cost of one configuration per value.
  Settings settings = PointSettings(plan.axes, 0);
  for (size_t a = 0; a < plan.axes.size(); ++a) {
    for (const std::string& v : plan.axes[a].values) {
      Settings s = settings;
      s[a].second = v;
      ApplySettings(plan.configs, s);
    }
  }
}

}  // namespace hexapod::sweep
