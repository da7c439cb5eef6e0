#include "launch/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <thread>

#include "robot_model/number_text.h"

namespace hexapod::launch {

double Now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::string ResolveProgram(const std::string& program) {
  if (program.find('/') != std::string::npos) return program;
  std::error_code ec;
  auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    auto candidate = self.parent_path() / program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return program;  // execvp searches PATH
}

bool Start(Running& r, const EmitLine& emit) {
  auto Say = [&](const std::string& line) { emit("launch", line); };
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    Say("pipe failed for " + r.spec.name + ": " + std::strerror(errno));
    return false;
  }
  pid_t pid = fork();
  if (pid < 0) {
    Say("fork failed for " + r.spec.name + ": " + std::strerror(errno));
    close(fds[0]);
    close(fds[1]);
    return false;
  }
  if (pid == 0) {
    // Own process group: a Ctrl-C on the terminal reaches only the launcher, which then
    // stops the children in order.
    setpgid(0, 0);
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    std::vector<char*> argv;
    for (auto& a : r.argv) argv.push_back(a.data());
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    std::string msg = std::string("cannot run ") + argv[0] + ": " + std::strerror(errno) + "\n";
    (void)!write(STDERR_FILENO, msg.data(), msg.size());
    _exit(127);
  }
  setpgid(pid, pid);
  close(fds[1]);
  fcntl(fds[0], F_SETFL, O_NONBLOCK);
  r.pid = pid;
  r.out_fd = fds[0];
  r.started_at = Now();
  r.restart_at = -1;
  std::string cmd;
  for (auto& a : r.argv) cmd += (cmd.empty() ? "" : " ") + a;
  Say("started " + r.spec.name + " (pid " + std::to_string(pid) + "): " + cmd);
  return true;
}

namespace {

void Drain(Running& r, bool final, const EmitLine& emit) {
  if (r.out_fd < 0) return;
  char buf[4096];
  for (;;) {
    ssize_t n = read(r.out_fd, buf, sizeof buf);
    if (n > 0) {
      r.partial.append(buf, n);
      size_t nl;
      while ((nl = r.partial.find('\n')) != std::string::npos) {
        emit(r.spec.name, r.partial.substr(0, nl));
        r.partial.erase(0, nl + 1);
      }
      continue;
    }
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
      close(r.out_fd);
      r.out_fd = -1;
    }
    break;
  }
  if ((final || r.out_fd < 0) && !r.partial.empty()) {
    emit(r.spec.name, r.partial);
    r.partial.clear();
  }
}

}  // namespace

void PumpOutput(std::vector<Running>& procs, int timeout_ms, const EmitLine& emit) {
  std::vector<pollfd> fds;
  for (auto& r : procs)
    if (r.out_fd >= 0) fds.push_back({r.out_fd, POLLIN, 0});
  if (fds.empty()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
    return;
  }
  poll(fds.data(), fds.size(), timeout_ms);
  for (auto& r : procs) Drain(r, false, emit);
}

std::vector<std::pair<size_t, int>> Reap(std::vector<Running>& procs, const EmitLine& emit) {
  std::vector<std::pair<size_t, int>> exited;
  for (size_t i = 0; i < procs.size(); ++i) {
    Running& r = procs[i];
    if (r.pid <= 0) continue;
    int status = 0;
    if (waitpid(r.pid, &status, WNOHANG) == r.pid) {
      Drain(r, true, emit);
      r.pid = -1;
      exited.push_back({i, status});
    }
  }
  return exited;
}

std::string Describe(int status) {
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + strsignal(WTERMSIG(status));
  return "ended";
}

void StopOne(std::vector<Running>& procs, size_t i, const EmitLine& emit) {
  auto Say = [&](const std::string& line) { emit("launch", line); };
  Running& r = procs[i];
  r.done = true;
  r.restart_at = -1;
  if (r.pid <= 0) return;
  Say("stopping " + r.spec.name);
  kill(-r.pid, SIGINT);
  const double deadline = Now() + r.spec.stop_timeout_s;
  while (r.pid > 0) {
    PumpOutput(procs, 50, emit);
    for (auto [j, status] : Reap(procs, emit)) {
      procs[j].done = true;
      Say(procs[j].spec.name + " " + Describe(status));
    }
    if (r.pid > 0 && Now() > deadline) {
      Say(r.spec.name + " did not stop within " + hexapod::NumberText(r.spec.stop_timeout_s) +
          " s: SIGKILL");
      kill(-r.pid, SIGKILL);
      int status = 0;
      waitpid(r.pid, &status, 0);
      Drain(r, true, emit);
      r.pid = -1;
    }
  }
}

}  // namespace hexapod::launch
