#include "teleop/command_script.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "robot_model/number_text.h"

namespace hexapod::teleop {
namespace internal {

std::vector<std::string_view> SplitWords(std::string_view s) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != '\r') ++j;
    if (j > i) words.push_back(s.substr(i, j - i));
    i = j;
  }
  return words;
}

}  // namespace internal

namespace {

using internal::SplitWords;

class LineParser {
 public:
  LineParser(std::string_view source, int line) : source_(source), line_(line) {}

  /// "<source>:<line>: ", the prefix of its errors and warnings.
  std::string Where() const { return std::string(source_) + ":" + std::to_string(line_) + ": "; }

  [[noreturn]] void Fail(std::string_view what) const {
    throw ScriptError(Where() + std::string(what));
  }

  double Number(std::string_view text, std::string_view what) const {
    double v = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || ptr != text.data() + text.size())
      Fail("bad number '" + std::string(text) + "' for " + std::string(what));
    if (!std::isfinite(v)) Fail("non-finite number for " + std::string(what));
    return v;
  }

 private:
  std::string_view source_;
  int line_;
};

}  // namespace

teleop_cmd_t NeutralCommand() {
  teleop_cmd_t c{};
  c.gait_name = "";
  c.sender = "";
  c.mode_request = teleop_cmd_t::MODE_NONE;
  return c;
}

CommandScript ParseCommandScript(std::string_view text, std::string_view source) {
  CommandScript script;
  teleop_cmd_t state = NeutralCommand();
  double last_t = 0;
  int line_no = 0;
  size_t pos = 0;
  while (pos <= text.size() && !script.has_end) {
    size_t nl = text.find('\n', pos);
    std::string_view line =
        text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = (nl == std::string_view::npos) ? text.size() + 1 : nl + 1;
    ++line_no;
    if (size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    auto words = SplitWords(line);
    if (words.empty()) continue;
    LineParser p(source, line_no);
    if (words.size() < 2) p.Fail("expected '<time> <command> ...'");
    const double t = p.Number(words[0], "the time");
    if (t < 0) p.Fail("negative time");
    if (t < last_t)
      p.Fail("time goes backwards (" + std::string(words[0]) + " after " + NumberText(last_t) +
             ")");
    last_t = t;
    const std::string_view verb = words[1];

    static constexpr std::string_view kVerbs[] = {"walk",    "turn",    "body",  "gait",
                                                  "stand",   "sit",     "estop", "reset",
                                                  "release", "neutral", "end"};
    if (std::find(std::begin(kVerbs), std::end(kVerbs), verb) == std::end(kVerbs)) {
      p.Fail("unknown command '" + std::string(verb) + "'");
    }

    auto keys = [&](std::initializer_list<std::string_view> allowed, auto&& apply) {
      if (words.size() < 3) p.Fail("'" + std::string(verb) + "' needs at least one key=value");
      std::vector<std::string_view> seen;
      for (size_t i = 2; i < words.size(); ++i) {
        size_t eq = words[i].find('=');
        if (eq == std::string_view::npos)
          p.Fail("expected key=value, got '" + std::string(words[i]) + "'");
        std::string_view key = words[i].substr(0, eq), value = words[i].substr(eq + 1);
        bool known = false;
        for (auto a : allowed) known |= (a == key);
        if (!known)
          p.Fail("unknown key '" + std::string(key) + "' for '" + std::string(verb) + "'");
        if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
          script.warnings.push_back(p.Where() + "key '" + std::string(key) +
                                    "' given twice; the last value (" + std::string(value) +
                                    ") holds");
        }
        seen.push_back(key);
        apply(key, value);
      }
    };

    if (verb == "walk") {
      keys({"vx", "vy"}, [&](std::string_view k, std::string_view v) {
        state.walk_m[k == "vx" ? 0 : 1] = p.Number(v, k);
      });
    } else if (verb == "turn") {
      keys({"rate"},
           [&](std::string_view k, std::string_view v) { state.yaw_rate = p.Number(v, k); });
    } else if (verb == "body") {
      keys({"x", "y", "z", "roll", "pitch", "yaw"}, [&](std::string_view k, std::string_view v) {
        const double n = p.Number(v, k);
        if (k == "x") state.body_velocity[0] = n;
        if (k == "y") state.body_velocity[1] = n;
        if (k == "z") state.body_velocity[2] = n;
        if (k == "roll") state.body_angular_rate[0] = n;
        if (k == "pitch") state.body_angular_rate[1] = n;
        if (k == "yaw") state.body_angular_rate[2] = n;
      });
    } else if (verb == "gait") {
      keys({"name", "stride", "foot_height", "k_max"}, [&](std::string_view k, std::string_view v) {
        if (k == "name") {
          if (v != "pair" && v != "tripod" && v != "wave")
            p.Fail("unknown gait '" + std::string(v) + "'");
          state.gait_name = std::string(v);
        } else if (k == "k_max") {
          const double n = p.Number(v, k);
          if (n != std::floor(n) || n < 1 || n > 10000)
            p.Fail("k_max must be an integer in 1..10000");
          state.k_max = static_cast<int32_t>(n);
        } else {
          const double n = p.Number(v, k);
          if (n <= 0) p.Fail(std::string(k) + " must be > 0");
          (k == "stride" ? state.stride_m : state.foot_height_m) = n;
        }
      });
    } else {
      if (words.size() != 2) p.Fail("'" + std::string(verb) + "' takes no arguments");
      if (verb == "stand")
        state.mode_request = teleop_cmd_t::MODE_STAND;
      else if (verb == "sit")
        state.mode_request = teleop_cmd_t::MODE_SIT;
      else if (verb == "estop")
        state.mode_request = teleop_cmd_t::MODE_ESTOP;
      else if (verb == "reset")
        state.mode_request = teleop_cmd_t::MODE_RESET;
      else if (verb == "release")
        state.mode_request = teleop_cmd_t::MODE_RELEASE;
      else if (verb == "neutral") {
        state.walk_m[0] = state.walk_m[1] = 0;
        state.yaw_rate = 0;
        for (int i = 0; i < 3; ++i) state.body_velocity[i] = state.body_angular_rate[i] = 0;
      } else if (verb == "end") {
        script.has_end = true;
        script.end_s = t;
        break;
      }
    }
    if (!script.steps.empty() && script.steps.back().t_s == t) {
      script.steps.back().command = state;  // several lines at one time: the last state wins
    } else {
      script.steps.push_back({t, line_no, state});
    }
  }
  if (!script.has_end) script.end_s = last_t;
  return script;
}

CommandScript LoadCommandScript(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScriptError(path + ": cannot open the command script");
  std::stringstream s;
  s << in.rdbuf();
  return ParseCommandScript(s.str(), path);
}

teleop_cmd_t CommandAt(const CommandScript& script, double t_s) {
  const ScriptStep* found = nullptr;
  for (const ScriptStep& step : script.steps) {
    if (step.t_s > t_s) break;
    found = &step;
  }
  return found ? found->command : NeutralCommand();
}

namespace {
bool HasMotion(const teleop_cmd_t& c) {
  bool any = c.walk_m[0] != 0 || c.walk_m[1] != 0 || c.yaw_rate != 0;
  for (int i = 0; i < 3; ++i) any |= c.body_velocity[i] != 0 || c.body_angular_rate[i] != 0;
  return any;
}
}  // namespace

std::vector<std::string> ScriptWarnings(const CommandScript& script, std::string_view source,
                                        double default_stride_m, bool stand_needed) {
  std::vector<std::string> out = script.warnings;
  auto where = [&](const ScriptStep& s) {
    return std::string(source) + ":" + std::to_string(s.line) + ": ";
  };
  bool stands = false;
  // The controller moves only after a neutral command from its sender; before the first
  // step the player sends neutral ones.
  bool armed = !script.steps.empty() && script.steps.front().t_s > 0;
  bool warned_unarmed = false;
  for (const ScriptStep& step : script.steps) {
    const teleop_cmd_t& c = step.command;
    stands |= c.mode_request == teleop_cmd_t::MODE_STAND;
    if (!HasMotion(c)) {
      armed = true;
    } else if (!armed && !warned_unarmed) {
      out.push_back(where(step) +
                    "motion before any neutral command: the controller ignores it "
                    "until it sees one (start with e.g. '0 stand' or '0 neutral')");
      warned_unarmed = true;
    }
    const double stride = c.stride_m > 0 ? c.stride_m : default_stride_m;
    const double walk = std::hypot(c.walk_m[0], c.walk_m[1]);
    if (walk > stride + 1e-12) {
      std::ostringstream os;
      os << where(step) << "walk vector " << walk << " m is longer than the stride " << stride
         << " m: the controller scales it down to the stride";
      out.push_back(os.str());
    }
  }
  if (stand_needed && !stands && !script.steps.empty()) {
    out.push_back(std::string(source) +
                  ": the script never stands ('<t> stand'): the robot stays at rest");
  }
  return out;
}

double NextStepTime(const CommandScript& script, double t_s) {
  for (const ScriptStep& step : script.steps)
    if (step.t_s > t_s) return step.t_s;
  return std::numeric_limits<double>::infinity();
}

}  // namespace hexapod::teleop
