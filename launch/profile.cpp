#include "launch/profile.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace hexapod::launch {
namespace {

[[noreturn]] void Fail(std::string_view source, const std::string& key, const std::string& what) {
  std::ostringstream os;
  os << source << ": " << key << ": " << what;
  throw ProfileError(os.str());
}

// Replaces every {name} in `word` by its value; adds each name to *used.
std::string Substitute(std::string_view source, const std::string& key, const std::string& word,
                       const std::map<std::string, std::string>& vars,
                       std::set<std::string>* used) {
  std::string out;
  size_t i = 0;
  while (i < word.size()) {
    size_t open = word.find('{', i);
    if (open == std::string::npos) {
      out += word.substr(i);
      break;
    }
    size_t close = word.find('}', open);
    if (close == std::string::npos) Fail(source, key, "unclosed '{' in \"" + word + "\"");
    out += word.substr(i, open - i);
    std::string var = word.substr(open + 1, close - open - 1);
    used->insert(var);
    auto it = vars.find(var);
    if (it == vars.end())
      Fail(source, key, "undefined variable {" + var + "} (give --var " + var + "=...)");
    out += it->second;
    i = close + 1;
  }
  return out;
}

double NumberOr(const toml::table& t, std::string_view source, const std::string& key,
                const char* field, double fallback) {
  const toml::node* n = t.get(field);
  if (!n) return fallback;
  auto v = n->value<double>();
  if (!v || !std::isfinite(*v) || *v < 0) Fail(source, key + "." + field, "must be a number >= 0");
  return *v;
}

bool BoolOr(const toml::table& t, std::string_view source, const std::string& key,
            const char* field, bool fallback) {
  const toml::node* n = t.get(field);
  if (!n) return fallback;
  auto v = n->value<bool>();
  if (!v) Fail(source, key + "." + field, "must be true or false");
  return *v;
}

}  // namespace

Profile ParseProfile(std::string_view toml_text, std::string_view source,
                     const std::map<std::string, std::string>& overrides,
                     const std::map<std::string, std::string>& builtins) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << source << ":" << e.source().begin.line << ": TOML syntax error: " << e.description();
    throw ProfileError(os.str());
  }
  Profile p;
  p.description = root["description"].value_or(std::string());
  std::map<std::string, std::string> vars = builtins;
  std::set<std::string> known;          // the profile's [vars] and every {placeholder} it uses
  std::set<std::string> builtins_used;  // in [vars] defaults: not --var variables
  if (const toml::table* vt = root["vars"].as_table()) {
    for (const auto& [k, v] : *vt) {
      const std::string key = "vars." + std::string(k.str());
      auto s = v.value<std::string>();
      if (!s) Fail(source, key, "must be a string");
      vars[std::string(k.str())] = Substitute(source, key, *s, builtins, &builtins_used);
      known.insert(std::string(k.str()));
    }
  }
  for (const auto& [k, v] : overrides) vars[k] = v;

  const toml::array* procs = root["process"].as_array();
  if (!procs || procs->empty())
    Fail(source, "process", "missing: a profile needs at least one [[process]]");
  for (size_t i = 0; i < procs->size(); ++i) {
    const toml::table* t = procs->get(i)->as_table();
    const std::string key = "process[" + std::to_string(i) + "]";
    if (!t) Fail(source, key, "must be a table");
    ProcessSpec s;
    auto name = (*t)["name"].value<std::string>();
    if (!name || name->empty()) Fail(source, key + ".name", "missing");
    s.name = *name;
    for (const ProcessSpec& other : p.processes)
      if (other.name == s.name) Fail(source, key + ".name", "duplicate name \"" + s.name + "\"");
    const toml::array* cmd = (*t)["command"].as_array();
    if (!cmd || cmd->empty()) Fail(source, key + ".command", "missing: an array of strings");
    for (size_t j = 0; j < cmd->size(); ++j) {
      auto word = cmd->get(j)->value<std::string>();
      if (!word)
        Fail(source, key + ".command", "element " + std::to_string(j) + " must be a string");
      s.command.push_back(Substitute(source, key + ".command", *word, vars, &known));
    }
    std::string restart = (*t)["restart"].value_or(std::string("on-failure"));
    if (restart == "no")
      s.restart = RestartPolicy::kNo;
    else if (restart == "on-failure")
      s.restart = RestartPolicy::kOnFailure;
    else if (restart == "always")
      s.restart = RestartPolicy::kAlways;
    else
      Fail(source, key + ".restart",
           "must be \"no\", \"on-failure\" or \"always\", got \"" + restart + "\"");
    s.backoff_initial_s = NumberOr(*t, source, key, "backoff_initial", s.backoff_initial_s);
    s.backoff_max_s = NumberOr(*t, source, key, "backoff_max", s.backoff_max_s);
    s.stop_timeout_s = NumberOr(*t, source, key, "stop_timeout", s.stop_timeout_s);
    s.stop_last = BoolOr(*t, source, key, "stop_last", false);
    s.exit_stops_all = BoolOr(*t, source, key, "exit_stops_all", false);
    s.pass_lcm_url = BoolOr(*t, source, key, "lcm_url", true);
    s.pass_auth = BoolOr(*t, source, key, "auth", false);
    s.ready_when = (*t)["ready_when"].value_or(std::string());
    p.processes.push_back(std::move(s));
  }
  for (const auto& [k, v] : builtins) known.erase(k);
  // A mistyped --var must not be ignored (a robot would fall back to the default port).
  for (const auto& [k, v] : overrides) {
    if (known.count(k)) continue;
    std::string names;
    for (const std::string& n : known) names += (names.empty() ? "" : ", ") + n;
    Fail(source, "--var " + k,
         "the profile has no variable {" + k + "} (it has: " + (names.empty() ? "none" : names) +
             ")");
  }
  return p;
}

Profile LoadProfile(const std::string& path, const std::map<std::string, std::string>& vars,
                    const std::map<std::string, std::string>& builtins) {
  std::ifstream in(path);
  if (!in) throw ProfileError(path + ": cannot open the profile");
  std::stringstream text;
  text << in.rdbuf();
  Profile p = ParseProfile(text.str(), path, vars, builtins);
  std::string base = path.substr(path.find_last_of('/') + 1);
  p.name = base.substr(0, base.rfind(".toml"));
  return p;
}

std::map<std::string, std::string> ProfileDescriptions(const std::string& dir) {
  std::map<std::string, std::string> out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() != ".toml") continue;
    std::string description;
    try {
      description = toml::parse_file(entry.path().string())["description"].value_or(std::string());
    } catch (const toml::parse_error&) {
    }
    out[entry.path().stem().string()] = description;
  }
  return out;
}

void ChooseTeleop(const std::string& choice, Profile* profile) {
  ProcessSpec* teleop = nullptr;
  for (ProcessSpec& p : profile->processes)
    if (p.name == "teleop") teleop = &p;
  if (!teleop) throw ProfileError("--teleop: profile " + profile->name + " runs no teleop");
  // The profile's own input flags give way to the choice.
  std::vector<std::string> cmd;
  for (size_t i = 0; i < teleop->command.size(); ++i) {
    const std::string& a = teleop->command[i];
    if (a == "--keyboard" || a == "--sim-clock") continue;
    if (a == "--script" || a == "--virtual-gamepad") {
      ++i;
      continue;
    }
    cmd.push_back(a);
  }
  if (choice == "keyboard") {
    cmd.push_back("--keyboard");
  } else if (choice.rfind("script=", 0) == 0 && choice.size() > 7) {
    cmd.push_back("--script");
    cmd.push_back(choice.substr(7));
    const bool lockstep =
        std::any_of(profile->processes.begin(), profile->processes.end(), [](const ProcessSpec& p) {
          return std::find(p.command.begin(), p.command.end(), "--lockstep") != p.command.end();
        });
    if (lockstep) cmd.push_back("--sim-clock");  // a script follows a lockstep simulator
  } else if (choice != "gamepad") {
    throw ProfileError("--teleop: '" + choice + "' is none of gamepad, keyboard, script=FILE");
  }
  teleop->command = std::move(cmd);
}

std::vector<size_t> StopOrder(const Profile& profile) {
  std::vector<size_t> order;
  for (size_t i = profile.processes.size(); i-- > 0;)
    if (!profile.processes[i].stop_last) order.push_back(i);
  for (size_t i = profile.processes.size(); i-- > 0;)
    if (profile.processes[i].stop_last) order.push_back(i);
  return order;
}

double RestartDelay(const ProcessSpec& spec, bool failed, int crashes) {
  if (spec.restart == RestartPolicy::kNo) return -1;
  if (spec.restart == RestartPolicy::kOnFailure && !failed) return -1;
  const int doublings = std::clamp(crashes - 1, 0, 30);
  return std::min(spec.backoff_max_s, spec.backoff_initial_s * std::pow(2.0, doublings));
}

std::vector<std::string> BusArgsFor(const ProcessSpec& spec, const LaunchBus& bus) {
  std::vector<std::string> args;
  auto add = [&](const char* flag, const std::string& value) {
    if (value.empty()) return;
    args.push_back(flag);
    args.push_back(value);
  };
  if (spec.pass_lcm_url) {
    add("--lcm-url", bus.lcm_url);
    add("--robot", bus.robot);
  }
  if (spec.pass_auth) {
    add("--key", bus.key_path);
    add("--auth", bus.auth);
  }
  return args;
}

}  // namespace hexapod::launch
