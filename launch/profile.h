#pragma once

// Launch profiles: which processes a machine role runs (launch/profiles/*.toml).
//
//   description = "..."
//   [vars]                      # defaults for {name} placeholders, overridable with --var
//   script = "{data_dir}/missions/demo.txt"
//   [[process]]
//   name = "sim"                # prefix of its output lines
//   command = ["hexapod-sim", "--lockstep", "--script", "{script}"]
//   restart = "on-failure"      # "no", "on-failure" (default) or "always"
//   backoff_initial = 0.5       # s, first restart delay; doubles per crash
//   backoff_max = 8.0           # s
//   stop_last = false           # true for loggers: stopped after every publisher
//   exit_stops_all = false      # true: when it exits with 0, stop the whole launch
//   stop_timeout = 5.0          # s between SIGINT and SIGKILL
//   lcm_url = true              # append --lcm-url URL and --robot NAME when the launch has them
//   auth = false                # true: also append --key FILE and --auth MODE (signers/verifiers)
//   ready_when = ""             # text the process prints once ready: the processes after it
//                               # start only then (at most 5 s later), e.g. the logger's
//
// A command's first word without a slash is looked up next to hexapod-launch (build/bin).
// Built-in variables, usable in commands and in [vars] defaults, set by hexapod-launch:
//   {data_dir}   the shipped data, share/hexapod/ (robot_model/data_files.h)

#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hexapod::launch {

class ProfileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class RestartPolicy { kNo, kOnFailure, kAlways };

struct ProcessSpec {
  std::string name;
  std::vector<std::string> command;  // placeholders substituted, program not yet resolved
  RestartPolicy restart = RestartPolicy::kOnFailure;
  double backoff_initial_s = 0.5;
  double backoff_max_s = 8.0;
  bool stop_last = false;
  bool exit_stops_all = false;
  double stop_timeout_s = 5.0;
  bool pass_lcm_url = true;  // and --robot
  bool pass_auth = false;    // --key and --auth
  std::string ready_when;    // "" = the next process starts at once
};

/// The bus settings of a launch, handed on to its processes (BusArgsFor).
struct LaunchBus {
  std::string lcm_url;   // "" = none given
  std::string robot;     // "" = the default robot
  std::string key_path;  // "" = no key
  std::string auth;      // "" = not given
};

/// The flags `spec` gets from `bus`, to append to its command.
std::vector<std::string> BusArgsFor(const ProcessSpec& spec, const LaunchBus& bus);

struct Profile {
  std::string name;
  std::string description;
  std::vector<ProcessSpec> processes;  // in start order
};

/// Parses a profile. `vars` override the profile's [vars]; every {placeholder} in a command
/// must be defined. `builtins` (e.g. {data_dir}) are defined for every profile and may also be
/// used in its [vars] defaults; they are not --var variables. Throws ProfileError naming the
/// source, the key and the value.
Profile ParseProfile(std::string_view toml_text, std::string_view source,
                     const std::map<std::string, std::string>& vars,
                     const std::map<std::string, std::string>& builtins = {});
Profile LoadProfile(const std::string& path, const std::map<std::string, std::string>& vars,
                    const std::map<std::string, std::string>& builtins = {});

/// The profiles in `dir` (*.toml) by name, with their descriptions ("" when unreadable).
std::map<std::string, std::string> ProfileDescriptions(const std::string& dir);

/// Chooses the input of the profile's process named "teleop" (`hexapod-launch --teleop`):
/// "gamepad" (as the profile says), "keyboard" or "script=FILE". Throws ProfileError when the
/// profile has no teleop process or the choice is none of these.
void ChooseTeleop(const std::string& choice, Profile* profile);

/// The order in which to stop: publishers in reverse start order, then stop_last ones.
std::vector<size_t> StopOrder(const Profile& profile);

/// Restart decision for a process that exited: returns the delay before restarting it, or
/// a negative value when it must not be restarted. `crashes` counts consecutive failures
/// including this one (>= 1 on a failure).
double RestartDelay(const ProcessSpec& spec, bool failed, int crashes);

}  // namespace hexapod::launch
