#pragma once

// The programs a test runs: one way to start a binary with its output in files, wait for it
// with a timeout, signal and stop it, and to run a command to completion. Test code only.

#include <sys/types.h>

#include <string>
#include <vector>

namespace hexapod::test {

/// A child process: argv[0] is the program's path; stdin is /dev/null, stdout and stderr go
/// to files (read with Stdout(), Stderr()), or both to the test's own when `capture` is false.
/// Stopped (SIGTERM, then SIGKILL after 5 s) and reaped on destruction.
class ChildProcess {
 public:
  struct Options {
    bool capture = true;
    std::vector<std::string> env;  // NAME=VALUE entries added to (or replacing) the environment
  };
  explicit ChildProcess(std::vector<std::string> argv);
  ChildProcess(std::vector<std::string> argv, Options options);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool started() const { return pid_ > 0; }
  /// True while it has not exited.
  bool Alive();
  /// Its exit status, waiting up to `timeout_s` (0: just look): the exit code, 128 + the
  /// signal when a signal ended it, -1 while it still runs.
  int Wait(double timeout_s);
  void Signal(int sig);
  /// SIGTERM (or `sig`), then SIGKILL when it has not exited within `timeout_s`; the status.
  int Stop(int sig = 15, double timeout_s = 5.0);
  std::string Stdout() const;
  std::string Stderr() const;

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = -1;
  std::string dir_, out_, err_;
};

/// Runs argv to completion (killed after `timeout_s`): the exit status (as Wait) and what it
/// wrote to stdout and to stderr.
struct RunResult {
  int status = -1;
  std::string out, err;
  std::string all() const { return out + err; }
};
RunResult Run(const std::vector<std::string>& argv, double timeout_s = 60.0,
              const std::vector<std::string>& env = {});

}  // namespace hexapod::test
