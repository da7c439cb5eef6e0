#pragma once

// Reading a TOML config file key by key, with errors that name the file, the key and the
// value: one reader for the robot description, the sim config and the teleop mapping.
//
//   TomlDocument doc = TomlDocument::Parse(text, "robot.toml");
//   TomlReader root = doc.Root();
//   double l1 = root.Positive("geometry.L1");            // required: absent is an error
//   TomlReader physics = root.Table("sim").Table("physics");
//   double rate = physics.InRangeOr("rate", 10, 1e5, 1000);  // optional: absent gives 1000
//   physics.RejectUnknownKeys();                          // a typo is an error
//
// Every error is a ConfigError "<source>: key '<dotted.key>': <what>", <what> naming the
// offending value where there is one. toml++ stays out of this header (it is heavy to
// compile); only its two class names are declared here.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "robot_model/description.h"  // ConfigError

namespace toml {
inline namespace v3 {  // toml++ 3.x; toml_reader.cpp static_asserts the version
class node;
class table;
}  // namespace v3
}  // namespace toml

namespace hexapod {

/// How a number prints in a config error: as `std::ostream << v` does (0.045, 1e+12, nan).
std::string FormatConfigNumber(double v);

/// The whole text of a config file. Throws ConfigError "<path>: cannot open the <what>".
std::string ReadConfigFile(const std::string& path, std::string_view what);

class TomlReader;

/// A parsed TOML text. The readers it hands out point into it: keep it alive while they are.
class TomlDocument {
 public:
  /// Throws ConfigError "<source>:<line>:<column>: TOML syntax error: <description>".
  static TomlDocument Parse(std::string_view toml_text, std::string_view source);

  TomlDocument(TomlDocument&&) noexcept;
  TomlDocument& operator=(TomlDocument&&) noexcept;
  ~TomlDocument();

  /// The top-level table; its keys are named without a prefix in errors.
  TomlReader Root() const;

 private:
  TomlDocument(std::unique_ptr<toml::table> root, std::string_view source);
  std::unique_ptr<toml::table> root_;
  std::string source_;
};

/// Reads the keys of one table. A key may be a dotted path below the table ("links.coxa.mass").
/// Required getters throw "missing" when the key is absent; the ...Or getters return the
/// fallback then, and check a present value exactly as the required ones do. Every getter
/// (and Has, Table) records its key as known, for RejectUnknownKeys.
class TomlReader {
 public:
  enum class Interval { kClosed, kOpenBelow };  // [lo, hi] or (lo, hi]

  /// Any number (an integer is read as a double), finite.
  double Number(std::string_view key);
  /// A number > 0.
  double Positive(std::string_view key);
  /// A number >= 0.
  double NonNegative(std::string_view key);
  /// A number in [lo, hi], or in (lo, hi] with Interval::kOpenBelow.
  double InRange(std::string_view key, double lo, double hi, Interval interval = Interval::kClosed);
  double InRangeOr(std::string_view key, double lo, double hi, double fallback,
                   Interval interval = Interval::kClosed);
  /// An integer (not a float) in lo..hi.
  int64_t Int(std::string_view key, int64_t lo, int64_t hi);
  int64_t IntOr(std::string_view key, int64_t lo, int64_t hi, int64_t fallback);
  /// true or false (not 0 or 1).
  bool Bool(std::string_view key);
  bool BoolOr(std::string_view key, bool fallback);
  std::string String(std::string_view key);
  std::string StringOr(std::string_view key, std::string fallback);
  /// A string that is one of `choices`; returns its index in `choices`.
  size_t Choice(std::string_view key, std::span<const std::string_view> choices);
  size_t ChoiceOr(std::string_view key, std::span<const std::string_view> choices, size_t fallback);
  /// An array of exactly N finite numbers; PositiveNumbers also wants every element > 0.
  template <size_t N>
  std::array<double, N> Numbers(std::string_view key) {
    std::array<double, N> out{};
    ReadNumbers(key, out, /*positive=*/false);
    return out;
  }
  template <size_t N>
  std::array<double, N> PositiveNumbers(std::string_view key) {
    std::array<double, N> out{};
    ReadNumbers(key, out, /*positive=*/true);
    return out;
  }

  /// Whether the key is present (of any type).
  bool Has(std::string_view key);

  /// The sub-table at `key`, read with `key` as the prefix of its keys in errors. An absent
  /// key gives an empty reader (every key absent); a present value that is not a table is an
  /// error.
  TomlReader Table(std::string_view key);

  /// The tables of an array of tables (`[[key]]` in TOML), each read with "key[i]" as the
  /// prefix of its keys in errors. An absent key gives none; a present value that is not an
  /// array of tables is an error.
  std::vector<TomlReader> Tables(std::string_view key);

  /// Throws ConfigError for the first key of this table (in key order) that no getter asked
  /// for: "unknown key", or "unknown table" for a table. A table that holds keys read through
  /// a dotted path is checked key by key, and must be a table. Sub-tables handed out by
  /// Table() check themselves (call RejectUnknownKeys on them).
  void RejectUnknownKeys() const;

  /// Throws ConfigError "<source>: key '<prefix.key>': <what>".
  [[noreturn]] void Fail(std::string_view key, std::string_view what) const;

  /// The key as errors name it: with this table's prefix.
  std::string Path(std::string_view key) const;

 private:
  friend class TomlDocument;
  TomlReader(const toml::table* table, std::string prefix, std::string_view source);

  // The node at `key`, or nullptr when absent (then, if `required`, fails with "missing").
  const toml::node* Find(std::string_view key, bool required);
  void ReadNumbers(std::string_view key, std::span<double> out, bool positive);
  void RejectUnknownIn(const toml::table& table, const std::string& relative) const;

  const toml::table* table_;  // nullptr: an absent table
  std::string prefix_;        // "" for the root, else "a.b"
  std::string source_;
  std::set<std::string, std::less<>> known_;  // keys asked for, relative to this table
};

}  // namespace hexapod
