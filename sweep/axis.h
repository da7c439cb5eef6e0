#pragma once

// Sweep axes: one setting and the values it takes, from `--axis key=v1,v2,...` or an axis file.
//
// A key names a setting the way the config files do, `section.key`: the robot description's
// keys as they are ("gait.stride", "servo.position_p_gain"), the simulator's under "sim."
// ("sim.physics.rate", "sim.seed"), and the controller's own settings, which have no file,
// under "controller." (sweep/settings.h). A value is kept as a TOML literal: 0.02, 10, true,
// "pair"; on the command line a bare word that is no number or boolean is a string.
//
// An axis file is TOML shaped like the config files, with an array where a value would be;
// every array is an axis, in the order of the file:
//
//   [gait]
//   stride = [0.02, 0.03, 0.04]
//   name = ["pair", "tripod"]
//   [sim.physics]
//   rate = [250, 500]

#include <string>
#include <string_view>
#include <vector>

namespace hexapod::sweep {

struct Axis {
  std::string key;                  // "gait.stride"
  std::vector<std::string> values;  // TOML literals: "0.02", "10", "true", "\"pair\""
};

/// Parses the text of one --axis flag, "key=v1,v2,...". Throws SweepError naming the flag.
Axis ParseAxisFlag(std::string_view text);

/// Parses an axis file's text; `source` names it in errors. Throws SweepError.
std::vector<Axis> ParseAxisFile(std::string_view toml_text, std::string_view source);
/// Reads and parses an axis file. Throws SweepError (also when it cannot be read).
std::vector<Axis> LoadAxisFile(const std::string& path);

/// Throws SweepError when two axes share a key.
void CheckDistinctKeys(const std::vector<Axis>& axes);

/// A value as a person reads it (CSV, progress line): strings without their quotes.
std::string DisplayValue(std::string_view literal);

}  // namespace hexapod::sweep
