// Points run in child processes, a few at a time, with a progress line (sweep/local_run.h).
#include "sweep/local_run.h"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <map>
#include <thread>

#include "bus/lcm_shell.h"
#include "sweep/grid.h"
#include "sweep/sweep_dir.h"

namespace hexapod::sweep {
namespace {

// The child: run the point, write its result, exit. Nothing returns into the parent's code.
[[noreturn]] void RunChild(const std::string& dir, const SweepPlan& plan, size_t index,
                           pid_t parent) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(3);  // the parent died before the line above
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  try {
    WritePointResult(dir, plan, RunPoint(plan, index));
    ::_exit(0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hexapod-sweep: point %zu: %s\n", index, e.what());
    ::_exit(1);
  }
}

class Progress {
 public:
  Progress(size_t points, size_t done) : points_(points), done_(done), start_done_(done) {
    tty_ = ::isatty(STDERR_FILENO) == 1;
    t0_us_ = bus::MonotonicMicros();
  }
  double elapsed_s() const { return static_cast<double>(bus::MonotonicMicros() - t0_us_) * 1e-6; }
  void Finished(size_t index, bool ok, size_t running) {
    ++(ok ? done_ : failed_);
    const double t = elapsed_s();
    const size_t ran = done_ - start_done_;
    const size_t left = points_ - done_ - failed_;
    char eta[48] = "";
    if (ran > 0 && left > 0) std::snprintf(eta, sizeof eta, ", about %.0f s left", t / ran * left);
    if (tty_) {
      std::fprintf(stderr,
                   "\rhexapod-sweep: %zu/%zu points done, %zu running, %zu failed, %.0f s%s  ",
                   done_, points_, running, failed_, t, eta);
    } else {
      std::fprintf(stderr, "hexapod-sweep: point %zu %s (%zu/%zu done, %zu failed, %.1f s%s)\n",
                   index, ok ? "done" : "FAILED", done_, points_, failed_, t, eta);
    }
  }
  void End() {
    if (tty_) std::fputc('\n', stderr);
  }

 private:
  size_t points_, done_, start_done_, failed_ = 0;
  bool tty_ = false;
  int64_t t0_us_ = 0;
};

}  // namespace

LocalRunSummary RunMissingPoints(const std::string& dir, const SweepPlan& plan, int jobs) {
  LocalRunSummary s;
  const CollectedPoints existing = CollectPoints(dir, plan);
  s.points = PointCount(plan.axes);
  s.already_done = existing.results.size();
  std::deque<size_t> queue(existing.missing.begin(), existing.missing.end());
  std::fprintf(stderr, "hexapod-sweep: %zu points, %zu done already, %zu to run, %d at a time\n",
               s.points, s.already_done, queue.size(), jobs);
  Progress progress(s.points, s.already_done);
  bus::InstallStopHandlers();
  const pid_t self = ::getpid();
  std::map<pid_t, size_t> running;  // child -> point
  while (!queue.empty() || !running.empty()) {
    if (bus::StopRequested() && !s.interrupted) {
      s.interrupted = true;
      queue.clear();
      for (const auto& [pid, index] : running) ::kill(pid, SIGTERM);
    }
    while (!queue.empty() && running.size() < static_cast<size_t>(jobs)) {
      const size_t index = queue.front();
      queue.pop_front();
      std::fflush(nullptr);  // nothing buffered is written twice
      const pid_t pid = ::fork();
      if (pid == 0) RunChild(dir, plan, index, self);
      if (pid < 0) {
        std::fprintf(stderr, "hexapod-sweep: cannot fork for point %zu\n", index);
        ++s.failed;
        continue;
      }
      running[pid] = index;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const size_t index = it->second;
    running.erase(it);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (s.interrupted && !ok) continue;  // stopped on purpose: not a failure
    ok ? ++s.ran : ++s.failed;
    progress.Finished(index, ok, running.size());
  }
  progress.End();
  s.wall_s = progress.elapsed_s();
  return s;
}

bool RunPointInProcess(const std::string& dir, const SweepPlan& plan, size_t index) {
  if (ReadPointResult(dir, plan, index)) return false;
  WritePointResult(dir, plan, RunPoint(plan, index));
  return true;
}

}  // namespace hexapod::sweep
