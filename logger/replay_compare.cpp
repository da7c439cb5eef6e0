#include "logger/replay_compare.h"

#include <charconv>
#include <cmath>
#include <vector>

#include "logger/message_fields.h"

namespace hexapod::logger {

std::string Text(double v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : "?";
}

namespace {

// Every field of a joint command as (name[_element], exact text, numeric value).
struct FlatField {
  std::string name;
  std::string text;
  double value = 0;
  int joint = -1;
};

class FlatVisitor {
 public:
  template <class T>
  void Field(const char* name, const T& value, Labels labels = {}) {
    Add(name, value, labels.elements);
  }
  template <class T>
  void Bool(const char* name, const T& value, Labels labels = {}) {
    Add(name, value, labels.elements);
  }
  std::vector<FlatField> fields;

 private:
  template <class T>
  void Add(const std::string& name, const T& v, Elements elements) {
    if constexpr (std::is_same_v<T, std::string>) {
      fields.push_back({name, "\"" + v + "\"", 0, -1});
    } else if constexpr (std::is_arithmetic_v<T>) {
      fields.push_back({name, std::is_floating_point_v<T> ? Text(v) : std::to_string(v),
                        static_cast<double>(v), -1});
    } else {
      for (size_t i = 0; i < std::size(v); ++i) {
        Add(name + "_" + ElementName(elements, i), v[i], Elements::kIndex);
        if (name == "position") fields.back().joint = static_cast<int>(i);
      }
    }
  }
};

}  // namespace

std::optional<Divergence> Compare(const joint_cmd_t& logged, const joint_cmd_t& recomputed,
                                  double tolerance) {
  FlatVisitor a, b;
  VisitFields(logged, a);
  VisitFields(recomputed, b);
  for (size_t i = 0; i < a.fields.size() && i < b.fields.size(); ++i) {
    const FlatField& x = a.fields[i];
    const FlatField& y = b.fields[i];
    bool same = x.text == y.text;
    if (!same && x.joint >= 0 && tolerance > 0) same = std::abs(x.value - y.value) <= tolerance;
    if (same) continue;
    Divergence d;
    d.tick = logged.tick;
    d.field = x.name;
    d.joint = x.joint;
    d.logged = x.text;
    d.recomputed = y.text;
    d.what = "tick " + std::to_string(logged.tick) + ": " + x.name;
    d.what += ": logged " + x.text + ", recomputed " + y.text;
    if (x.joint >= 0) d.what += " (difference " + Text(y.value - x.value) + " rad)";
    return d;
  }
  return std::nullopt;
}

}  // namespace hexapod::logger
