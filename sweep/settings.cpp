// A point's configuration: the sweep's settings applied over the base files (sweep/settings.h).
#include "sweep/settings.h"

#include <toml++/toml.h>

#include <sstream>

#include "robot_model/toml_reader.h"

namespace hexapod::sweep {
namespace {

toml::table ParseToml(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw ConfigError(source + ":" + std::to_string(e.source().begin.line) +
                      ": TOML syntax error: " + std::string(e.description()));
  }
}

// Sets `key` (dotted) to the TOML literal in `root`, creating the tables on the way.
void SetKey(toml::table& root, const std::string& key, const std::string& literal,
            const std::string& source) {
  toml::table value_doc = ParseToml("v = " + literal, source + " (value of " + key + ")");
  toml::table* table = &root;
  size_t start = 0;
  for (size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
    const std::string part = key.substr(start, dot - start);
    toml::node* node = table->get(part);
    if (!node) node = &table->insert(part, toml::table{}).first->second;
    table = node->as_table();
    if (!table)
      throw ConfigError(source + ": key '" + key + "': " + key.substr(0, dot) + " is not a table");
    start = dot + 1;
  }
  table->insert_or_assign(key.substr(start), std::move(*value_doc.get("v")));
}

std::string ToText(const toml::table& t) {
  std::ostringstream os;
  os << t;  // doubles with 17 digits: every value reads back exactly
  return os.str();
}

void ApplyController(const Settings& controller, gait::ControllerConfig* config) {
  std::string text = "[controller]\n";
  for (const auto& [key, literal] : controller)
    text += key.substr(std::string("controller.").size()) + " = " + literal + "\n";
  const TomlDocument doc = TomlDocument::Parse(text, "hexapod-sweep");
  TomlReader r = doc.Root().Table("controller");
  config->SetTouchdownTimeout(
      r.InRangeOr("touchdown_timeout", 0, 10, gait::kDefaultTouchdownTimeoutS));
  config->core.touchdown_tolerance_m =
      r.InRangeOr("touchdown_tolerance", 1e-5, 0.05, config->core.touchdown_tolerance_m);
  config->core.recentre = r.BoolOr("recentre", config->core.recentre);
  static constexpr std::array<std::string_view, 2> kIkModes = {"closed", "open"};
  const bool open = r.ChoiceOr("ik_mode", kIkModes, 0) == 1;
  config->core.ik_mode = open ? gait::IkMode::kOpenLoop : gait::IkMode::kClosedLoop;
  r.RejectUnknownKeys();
}

}  // namespace

PointConfig ApplySettings(const ConfigTexts& base, const Settings& settings) {
  Settings robot_settings, sim_settings, controller_settings;
  for (const auto& s : settings) {
    if (s.first.starts_with("sim.")) {
      sim_settings.push_back(s);
    } else if (s.first.starts_with("controller.")) {
      controller_settings.push_back(s);
    } else {
      robot_settings.push_back(s);
    }
  }
  std::string robot_text = base.robot_toml, sim_text = base.sim_toml;
  if (!robot_settings.empty()) {
    toml::table t = ParseToml(robot_text, base.robot_source);
    for (const auto& [key, literal] : robot_settings) SetKey(t, key, literal, base.robot_source);
    robot_text = ToText(t);
  }
  if (!sim_settings.empty()) {
    toml::table t = ParseToml(sim_text, base.sim_source);
    for (const auto& [key, literal] : sim_settings) SetKey(t, key, literal, base.sim_source);
    sim_text = ToText(t);
  }
  PointConfig c{ParseRobotDescription(robot_text, base.robot_source),
                sim::ParseSimConfig(sim_text, base.sim_source),
                {}};
  c.controller = gait::ControllerConfig::FromDescription(c.robot);
  ApplyController(controller_settings, &c.controller);
  try {
    c.controller.Validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("controller settings: ") + e.what());
  }
  return c;
}

}  // namespace hexapod::sweep
