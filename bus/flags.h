#pragma once

// The command-line helpers every process shares (CLI11): the flags they all take, and the
// checks that keep a bad number from being half-accepted.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace hexapod::bus {

/// A check for a number flag: the value must be finite and within [min, max]. The error names
/// the flag, e.g. "--rate: nan is not a finite number".
CLI::Validator FiniteRange(double min, double max);

/// Adds --lcm-url with the one help text all processes share.
CLI::Option* AddLcmUrlFlag(CLI::App& app, std::string* url);

/// What every process on the bus takes: where the bus is, which robot it serves, and (for
/// the senders and receivers of commands) the signing key.
struct BusFlags {
  std::string lcm_url;
  std::string robot;        // "" = the default robot (bare channel names; bus/robot_channels.h)
  std::string key_path;     // "" = no key
  std::string auth;         // "required" or "off"; "" = required with a key, else off
  double takeover_s = 0.5;  // receivers of joint commands: silence before another controller
};
/// Adds --robot NAME (bus/robot_channels.h), checked.
CLI::Option* AddRobotFlag(CLI::App& app, std::string* robot);
/// Adds --lcm-url and --robot.
void AddBusFlags(CLI::App& app, BusFlags* flags);
/// Adds --key and --auth (bus/auth.h; the key is loaded by ResolveAuth in bus/bus_auth.h).
void AddAuthFlags(CLI::App& app, BusFlags* flags);
/// Adds --takeover (the receivers of joint commands: bus/controller_lock.h).
void AddTakeoverFlag(CLI::App& app, BusFlags* flags);

/// Parses the command line. Every floating-point option of `app` and of its subcommands
/// refuses NaN and infinities, whether or not it has a FiniteRange. Returns the exit code
/// when the process should stop (--help: 0; a bad flag: non-zero, after printing the error),
/// and nothing when it should run.
std::optional<int> ParseFlags(CLI::App& app, int argc, const char* const* argv);

}  // namespace hexapod::bus
