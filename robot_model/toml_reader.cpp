#include "robot_model/toml_reader.h"

#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>

// toml_reader.h declares toml::v3::node and toml::v3::table itself.
static_assert(TOML_LIB_MAJOR == 3, "robot_model/toml_reader.h forward-declares toml++ 3.x");

namespace hexapod {
namespace {

double CheckNumber(const TomlReader& r, std::string_view key, const toml::node& node) {
  const auto v = node.value<double>();  // an integer converts, a boolean or string does not
  if (!v) r.Fail(key, "must be a number");
  if (!std::isfinite(*v)) r.Fail(key, "must be finite, got " + FormatConfigNumber(*v));
  return *v;
}

double CheckInRange(const TomlReader& r, std::string_view key, const toml::node& node, double lo,
                    double hi, TomlReader::Interval interval) {
  const double v = CheckNumber(r, key, node);
  const bool open_below = interval == TomlReader::Interval::kOpenBelow;
  if (v < lo || v > hi || (open_below && v == lo))
    r.Fail(key, std::string("must be in ") + (open_below ? "(" : "[") + FormatConfigNumber(lo) +
                    ", " + FormatConfigNumber(hi) + "], got " + FormatConfigNumber(v));
  return v;
}

int64_t CheckInt(const TomlReader& r, std::string_view key, const toml::node& node, int64_t lo,
                 int64_t hi) {
  const auto v = node.value_exact<int64_t>();
  if (!v) r.Fail(key, "must be an integer");
  if (*v < lo || *v > hi)
    r.Fail(key, "must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " +
                    std::to_string(*v));
  return *v;
}

bool CheckBool(const TomlReader& r, std::string_view key, const toml::node& node) {
  const auto v = node.value_exact<bool>();
  if (!v) r.Fail(key, "must be true or false");
  return *v;
}

std::string CheckString(const TomlReader& r, std::string_view key, const toml::node& node) {
  auto v = node.value_exact<std::string>();
  if (!v) r.Fail(key, "must be a string");
  return std::move(*v);
}

size_t CheckChoice(const TomlReader& r, std::string_view key, const toml::node& node,
                   std::span<const std::string_view> choices) {
  const auto v = node.value_exact<std::string>();
  for (size_t i = 0; v && i < choices.size(); ++i)
    if (*v == choices[i]) return i;
  // must be "a", "b" or "c", got "d"
  std::string what = "must be ";
  for (size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) what += (i + 1 == choices.size()) ? " or " : ", ";
    what.append("\"").append(choices[i]).append("\"");
  }
  if (v) what.append(", got \"").append(*v).append("\"");
  r.Fail(key, what);
}

}  // namespace

std::string FormatConfigNumber(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string ReadConfigFile(const std::string& path, std::string_view what) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the " + std::string(what));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// --- TomlDocument -------------------------------------------------------------------------

TomlDocument TomlDocument::Parse(std::string_view toml_text, std::string_view source) {
  try {
    return TomlDocument(std::make_unique<toml::table>(toml::parse(toml_text, source)), source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << source << ":" << e.source().begin.line << ":" << e.source().begin.column
       << ": TOML syntax error: " << e.description();
    throw ConfigError(os.str());
  }
}

TomlDocument::TomlDocument(std::unique_ptr<toml::table> root, std::string_view source)
    : root_(std::move(root)), source_(source) {}
TomlDocument::TomlDocument(TomlDocument&&) noexcept = default;
TomlDocument& TomlDocument::operator=(TomlDocument&&) noexcept = default;
TomlDocument::~TomlDocument() = default;

TomlReader TomlDocument::Root() const { return TomlReader(root_.get(), "", source_); }

// --- TomlReader ---------------------------------------------------------------------------

TomlReader::TomlReader(const toml::table* table, std::string prefix, std::string_view source)
    : table_(table), prefix_(std::move(prefix)), source_(source) {}

std::string TomlReader::Path(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

void TomlReader::Fail(std::string_view key, std::string_view what) const {
  throw ConfigError(source_ + ": key '" + Path(key) + "': " + std::string(what));
}

const toml::node* TomlReader::Find(std::string_view key, bool required) {
  known_.emplace(key);
  const toml::node* node = table_ ? table_->at_path(key).node() : nullptr;
  if (!node && required) Fail(key, "missing");
  return node;
}

double TomlReader::Number(std::string_view key) {
  return CheckNumber(*this, key, *Find(key, true));
}

double TomlReader::Positive(std::string_view key) {
  const double v = Number(key);
  if (!(v > 0)) Fail(key, "must be > 0, got " + FormatConfigNumber(v));
  return v;
}

double TomlReader::NonNegative(std::string_view key) {
  const double v = Number(key);
  if (!(v >= 0)) Fail(key, "must be >= 0, got " + FormatConfigNumber(v));
  return v;
}

double TomlReader::InRange(std::string_view key, double lo, double hi, Interval interval) {
  return CheckInRange(*this, key, *Find(key, true), lo, hi, interval);
}

double TomlReader::InRangeOr(std::string_view key, double lo, double hi, double fallback,
                             Interval interval) {
  const toml::node* node = Find(key, false);
  return node ? CheckInRange(*this, key, *node, lo, hi, interval) : fallback;
}

int64_t TomlReader::Int(std::string_view key, int64_t lo, int64_t hi) {
  return CheckInt(*this, key, *Find(key, true), lo, hi);
}

int64_t TomlReader::IntOr(std::string_view key, int64_t lo, int64_t hi, int64_t fallback) {
  const toml::node* node = Find(key, false);
  return node ? CheckInt(*this, key, *node, lo, hi) : fallback;
}

bool TomlReader::Bool(std::string_view key) { return CheckBool(*this, key, *Find(key, true)); }

bool TomlReader::BoolOr(std::string_view key, bool fallback) {
  const toml::node* node = Find(key, false);
  return node ? CheckBool(*this, key, *node) : fallback;
}

std::string TomlReader::String(std::string_view key) {
  return CheckString(*this, key, *Find(key, true));
}

std::string TomlReader::StringOr(std::string_view key, std::string fallback) {
  const toml::node* node = Find(key, false);
  return node ? CheckString(*this, key, *node) : std::move(fallback);
}

size_t TomlReader::Choice(std::string_view key, std::span<const std::string_view> choices) {
  return CheckChoice(*this, key, *Find(key, true), choices);
}

size_t TomlReader::ChoiceOr(std::string_view key, std::span<const std::string_view> choices,
                            size_t fallback) {
  const toml::node* node = Find(key, false);
  return node ? CheckChoice(*this, key, *node, choices) : fallback;
}

void TomlReader::ReadNumbers(std::string_view key, std::span<double> out, bool positive) {
  const toml::array* array = Find(key, true)->as_array();
  if (!array || array->size() != out.size())
    Fail(key, "must be an array of " + std::to_string(out.size()) + " numbers");
  for (size_t i = 0; i < out.size(); ++i) {
    const auto v = array->get(i)->value<double>();
    if (!v) Fail(key, "element " + std::to_string(i) + " must be a number");
    if (!std::isfinite(*v)) Fail(key, "element " + std::to_string(i) + " must be finite");
    out[i] = *v;
  }
  if (!positive) return;
  for (size_t i = 0; i < out.size(); ++i)
    if (!(out[i] > 0))
      Fail(key, "element " + std::to_string(i) + " must be > 0, got " + FormatConfigNumber(out[i]));
}

bool TomlReader::Has(std::string_view key) { return Find(key, false) != nullptr; }

TomlReader TomlReader::Table(std::string_view key) {
  const toml::node* node = Find(key, false);
  if (node && !node->is_table()) Fail(key, "must be a table");
  return TomlReader(node ? node->as_table() : nullptr, Path(key), source_);
}

std::vector<TomlReader> TomlReader::Tables(std::string_view key) {
  std::vector<TomlReader> out;
  const toml::node* node = Find(key, false);
  if (!node) return out;
  const toml::array* array = node->as_array();
  if (!array || !array->is_array_of_tables())
    Fail(key, "must be an array of tables ([[" + Path(key) + "]])");
  for (size_t i = 0; i < array->size(); ++i)
    out.push_back(
        TomlReader(array->get(i)->as_table(), Path(key) + "[" + std::to_string(i) + "]", source_));
  return out;
}

void TomlReader::RejectUnknownKeys() const {
  if (table_) RejectUnknownIn(*table_, "");
}

void TomlReader::RejectUnknownIn(const toml::table& table, const std::string& relative) const {
  for (const auto& [k, v] : table) {
    const std::string key =
        relative.empty() ? std::string(k.str()) : relative + "." + std::string(k.str());
    if (known_.count(key)) continue;
    // Read through a dotted path ("walk.stick" makes "walk" such a table): check inside it.
    const std::string below = key + ".";
    const auto next = known_.lower_bound(below);
    if (next != known_.end() && next->starts_with(below)) {
      if (!v.is_table()) Fail(key, "must be a table");
      RejectUnknownIn(*v.as_table(), key);
      continue;
    }
    Fail(key, v.is_table() ? "unknown table" : "unknown key");
  }
}

}  // namespace hexapod
