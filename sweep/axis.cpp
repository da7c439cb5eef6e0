// Sweep axes from --axis flags and axis files (sweep/axis.h).
#include "sweep/axis.h"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <set>
#include <sstream>

#include "sweep/sweep_error.h"

namespace hexapod::sweep {
namespace {

// section.key[.key...]: lower-case words of letters, digits and '_', at least two.
bool ValidKey(std::string_view key) {
  if (key.empty() || key.front() == '.' || key.back() == '.' || key.find('.') == key.npos)
    return false;
  if (key.find("..") != key.npos) return false;
  return std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.';
  });
}

std::string Quoted(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// The shortest text that reads back as the same double, and still reads as a float.
std::string FloatLiteral(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // "nan", "inf" have an n
  return s;
}

// A TOML value as a literal: numbers shortest, strings double-quoted, arrays element-wise.
std::string Literal(const toml::node& node) {
  if (const auto* f = node.as_floating_point()) return FloatLiteral(f->get());
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* s = node.as_string()) return Quoted(s->get());
  if (const auto* a = node.as_array()) {
    std::string out = "[";
    for (size_t i = 0; i < a->size(); ++i) out += (i ? ", " : "") + Literal(*a->get(i));
    return out + "]";
  }
  std::ostringstream os;
  node.visit([&](const auto& v) { os << v; });
  return os.str();
}

// A value given on the command line: a TOML scalar as written (0.02, 10, true, "x"), or else
// a bare word, taken as a string.
std::string FlagLiteral(std::string_view text) {
  try {
    const toml::table t = toml::parse("v = " + std::string(text));
    const toml::node* v = t.get("v");
    if (v && (v->is_number() || v->is_boolean() || v->is_string())) return std::string(text);
  } catch (const toml::parse_error&) {
  }
  return Quoted(text);
}

void Walk(const toml::table& table, const std::string& prefix, std::string_view source,
          std::vector<std::pair<int, Axis>>* out) {
  for (const auto& [name, node] : table) {
    const std::string key =
        prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    if (const auto* sub = node.as_table()) {
      Walk(*sub, key, source, out);
      continue;
    }
    const auto* values = node.as_array();
    if (!values)
      throw SweepError(std::string(source) + ": key '" + key +
                       "': must be an array of the values to sweep");
    if (!ValidKey(key))
      throw SweepError(std::string(source) + ": key '" + key + "': not a section.key name");
    if (values->empty())
      throw SweepError(std::string(source) + ": key '" + key + "': has no values");
    Axis axis{key, {}};
    for (const toml::node& v : *values) axis.values.push_back(Literal(v));
    out->push_back({static_cast<int>(node.source().begin.line), std::move(axis)});
  }
}

}  // namespace

Axis ParseAxisFlag(std::string_view text) {
  const auto fail = [&](const std::string& what) -> SweepError {
    return SweepError("--axis '" + std::string(text) + "': " + what);
  };
  const size_t eq = text.find('=');
  if (eq == text.npos) throw fail("expected key=value,value,...");
  Axis axis{std::string(text.substr(0, eq)), {}};
  if (!ValidKey(axis.key)) throw fail("'" + axis.key + "' is not a section.key name");
  std::string_view rest = text.substr(eq + 1);
  while (true) {
    const size_t comma = rest.find(',');
    const std::string_view v = rest.substr(0, comma);
    if (v.empty()) throw fail("an empty value");
    axis.values.push_back(FlagLiteral(v));
    if (comma == rest.npos) break;
    rest = rest.substr(comma + 1);
  }
  return axis;
}

std::vector<Axis> ParseAxisFile(std::string_view toml_text, std::string_view source) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    throw SweepError(std::string(source) + ":" + std::to_string(e.source().begin.line) + ": " +
                     std::string(e.description()));
  }
  std::vector<std::pair<int, Axis>> found;
  Walk(root, "", source, &found);
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Axis> axes;
  for (auto& [line, axis] : found) axes.push_back(std::move(axis));
  if (axes.empty()) throw SweepError(std::string(source) + ": no axis (no array of values)");
  return axes;
}

std::vector<Axis> LoadAxisFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SweepError(path + ": cannot open the axis file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseAxisFile(text.str(), path);
}

void CheckDistinctKeys(const std::vector<Axis>& axes) {
  std::set<std::string> seen;
  for (const Axis& a : axes)
    if (!seen.insert(a.key).second) throw SweepError("axis '" + a.key + "' is given twice");
}

std::string DisplayValue(std::string_view literal) {
  if (literal.size() >= 2 && literal.front() == '"' && literal.back() == '"') {
    std::string out;
    for (size_t i = 1; i + 1 < literal.size(); ++i) {
      if (literal[i] == '\\' && i + 2 < literal.size()) ++i;
      out += literal[i];
    }
    return out;
  }
  return std::string(literal);
}

}  // namespace hexapod::sweep
