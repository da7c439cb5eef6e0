#pragma once

// The supervisor's children: each profile process runs in its own process group, with its
// stdout and stderr on a pipe whose lines the supervisor prefixes with the process's name.
// Shell code (fork, exec, poll, waitpid).

#include <sys/types.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "launch/profile.h"

namespace hexapod::launch {

/// A line of output: the process's name ("launch" for the supervisor's own) and the text.
using EmitLine = std::function<void(const std::string& name, const std::string& line)>;

/// Seconds on the monotonic clock.
double Now();

struct Running {
  ProcessSpec spec;
  std::vector<std::string> argv;
  pid_t pid = -1;
  int out_fd = -1;
  std::string partial;  // output not yet ended by a newline
  int crashes = 0;
  double restart_at = -1;  // steady time, < 0 = not scheduled
  bool done = false;       // exited and will not be restarted
  double started_at = 0;
};

/// The program to execute: a name without a slash is looked up next to the running
/// executable (build/bin) first, then on PATH.
std::string ResolveProgram(const std::string& program);

/// Forks and executes r.argv in its own process group. False (and said) on failure.
bool Start(Running& r, const EmitLine& emit);
/// Emits the complete lines waiting on the processes' pipes, waiting up to `timeout_ms`.
void PumpOutput(std::vector<Running>& procs, int timeout_ms, const EmitLine& emit);
/// Reaps exited children: their indices with their wait statuses.
std::vector<std::pair<size_t, int>> Reap(std::vector<Running>& procs, const EmitLine& emit);
/// "exited with code 3", "killed by signal Killed".
std::string Describe(int status);
/// SIGINT to process i's group, SIGKILL after its stop_timeout; reaps whatever else exits
/// meanwhile.
void StopOne(std::vector<Running>& procs, size_t i, const EmitLine& emit);

}  // namespace hexapod::launch
