#pragma once

// The command script: a timed list of driving commands, played by `hexapod-teleop --script`
// and read by `hexapod-gait-offline`. One command per line, `#` starts a comment, times in
// seconds from the start, non-decreasing; every value holds until a later line changes it:
//
//   <t_s> walk vx=<m> vy=<m>        walk vector V (swing travel per phase), up to the stride
//   <t_s> turn rate=<rad/s>         yaw rate while walking, + counter-clockwise from above
//   <t_s> body x=<m/s> y=<m/s> z=<m/s> roll=<rad/s> pitch=<rad/s> yaw=<rad/s>
//   <t_s> gait name=pair|tripod|wave stride=<m> foot_height=<m> k_max=<n>
//   <t_s> stand | sit | estop | reset | release | neutral | end
//
// Keys of walk/body/gait lines may be given in any subset; the others keep their values.
// `neutral` zeroes the walk vector, the yaw rate and the body rates. `stand`, `sit`, `estop`,
// `reset` (clear an e-stop) and `release` (give up the driver lock) set the mode request,
// which then holds like any other value. `end` ends the script (nothing after it is read).

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "hexapod/teleop_cmd_t.hpp"

namespace hexapod::teleop {

/// A syntax or value error; the message names the source, the line and the offending text.
class ScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ScriptStep {
  double t_s = 0;          // time from which `command` is in force, seconds
  int line = 0;            // 1-based source line
  teleop_cmd_t command{};  // the full command state; utime, seq and sender are left empty
};

struct CommandScript {
  std::vector<ScriptStep> steps;  // in time order
  double end_s = 0;               // time of `end`, or of the last line when there is none
  bool has_end = false;
  std::vector<std::string> warnings;  // found while parsing ("<source>:<line>: ..."), e.g. a
                                      // key given twice
};

/// A command with everything neutral: no walking, no body motion, keep gait parameters,
/// no mode request.
teleop_cmd_t NeutralCommand();

CommandScript ParseCommandScript(std::string_view text, std::string_view source);
/// Reads and parses a file; throws ScriptError (also when it cannot be read).
CommandScript LoadCommandScript(const std::string& path);

/// What in a valid script would surprise its author, one line each ("<source>:<line>: ..."):
/// the parser's warnings, motion before any neutral command (the controller ignores it), a
/// walk vector longer than the stride in force (`default_stride_m` until a gait line sets
/// one), and, with `stand_needed` (the robot starts at rest), a script that never stands.
std::vector<std::string> ScriptWarnings(const CommandScript& script, std::string_view source,
                                        double default_stride_m, bool stand_needed = true);

/// The command in force at time t_s: the last step with t <= t_s, or NeutralCommand()
/// before the first step.
teleop_cmd_t CommandAt(const CommandScript& script, double t_s);

/// The time of the first step after t_s (strictly), or +infinity when there is none.
double NextStepTime(const CommandScript& script, double t_s);

namespace internal {
/// Splits a line at spaces, tabs and carriage returns (the script formats' word rule).
std::vector<std::string_view> SplitWords(std::string_view s);
}  // namespace internal

}  // namespace hexapod::teleop
