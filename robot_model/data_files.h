#pragma once

// Where a program finds the data shipped with it: the robot description, the sim, teleop and
// servo configs, the launch profiles and the missions.
//
// One rule, the same for a build tree and an installed copy: the data lives in
// <the executable's folder>/../share/hexapod/. An installed program (/usr/bin/hexapod-gait)
// reads /usr/share/hexapod/...; a build (build/bin/hexapod-gait) reads build/share/hexapod/...,
// which the configure step fills with links to the repository's files (cmake/HexapodData.cmake).
// No path into the source tree is compiled into any program. An environment variable
// (HEXAPOD_CONFIG, HEXAPOD_SIM_CONFIG, ...) names another file and wins over the rule.
//
//   share/hexapod/config/tigerbug.toml     robot description       HEXAPOD_CONFIG
//   share/hexapod/sim/sim.toml             simulator settings      HEXAPOD_SIM_CONFIG
//   share/hexapod/teleop/xbox360.toml      gamepad mapping         HEXAPOD_TELEOP_MAPPING
//   share/hexapod/servo/calibration.toml   servo calibration       HEXAPOD_SERVO_CALIBRATION
//   share/hexapod/profiles/*.toml          launch profiles
//   share/hexapod/missions/*.txt           command scripts

#include <string>
#include <string_view>

namespace hexapod {

/// <folder of the running executable>/../share/hexapod (from /proc/self/exe, symlinks
/// resolved), without a trailing slash.
std::string DataDir();

/// The data file `relative` (e.g. "config/tigerbug.toml"): the value of the environment
/// variable `env_override` when it is set and not empty, else DataDir() + "/" + relative.
/// The file need not exist: reading it reports a missing file with this path.
std::string DataFile(std::string_view relative, const char* env_override = nullptr);

}  // namespace hexapod
