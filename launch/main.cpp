// hexapod-launch PROFILE: starts the processes of a machine role and keeps them running.
// Thin shell: profile parsing and restart decisions are in profile.cpp.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "bus/flags.h"
#include "launch/profile.h"

namespace hexapod::launch {
namespace {

std::atomic<int> g_signal{0};
void OnSignal(int sig) { g_signal.store(sig); }

double Now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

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

void Emit(const std::string& name, const std::string& line) {
  std::string out = "[" + name + "] " + line + "\n";
  (void)!write(STDOUT_FILENO, out.data(), out.size());
}

void Say(const std::string& line) { Emit("launch", line); }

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

bool Start(Running& r) {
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

void Drain(Running& r, bool final) {
  if (r.out_fd < 0) return;
  char buf[4096];
  for (;;) {
    ssize_t n = read(r.out_fd, buf, sizeof buf);
    if (n > 0) {
      r.partial.append(buf, n);
      size_t nl;
      while ((nl = r.partial.find('\n')) != std::string::npos) {
        Emit(r.spec.name, r.partial.substr(0, nl));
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
    Emit(r.spec.name, r.partial);
    r.partial.clear();
  }
}

void PumpOutput(std::vector<Running>& procs, int timeout_ms) {
  std::vector<pollfd> fds;
  for (auto& r : procs)
    if (r.out_fd >= 0) fds.push_back({r.out_fd, POLLIN, 0});
  if (fds.empty()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
    return;
  }
  poll(fds.data(), fds.size(), timeout_ms);
  for (auto& r : procs) Drain(r, false);
}

// Reaps exited children; returns the indices that exited with their status.
std::vector<std::pair<size_t, int>> Reap(std::vector<Running>& procs) {
  std::vector<std::pair<size_t, int>> exited;
  for (size_t i = 0; i < procs.size(); ++i) {
    Running& r = procs[i];
    if (r.pid <= 0) continue;
    int status = 0;
    if (waitpid(r.pid, &status, WNOHANG) == r.pid) {
      Drain(r, true);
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

void StopOne(std::vector<Running>& procs, size_t i) {
  Running& r = procs[i];
  r.done = true;
  r.restart_at = -1;
  if (r.pid <= 0) return;
  Say("stopping " + r.spec.name);
  kill(-r.pid, SIGINT);
  const double deadline = Now() + r.spec.stop_timeout_s;
  while (r.pid > 0) {
    PumpOutput(procs, 50);
    for (auto [j, status] : Reap(procs)) {
      procs[j].done = true;
      Say(procs[j].spec.name + " " + Describe(status));
    }
    if (r.pid > 0 && Now() > deadline) {
      Say(r.spec.name + " did not stop within " + std::to_string(r.spec.stop_timeout_s) + " s: SIGKILL");
      kill(-r.pid, SIGKILL);
      int status = 0;
      waitpid(r.pid, &status, 0);
      Drain(r, true);
      r.pid = -1;
    }
  }
}

int Run(const Profile& profile, const std::string& lcm_url) {
  std::vector<Running> procs;
  for (const ProcessSpec& spec : profile.processes) {
    Running r;
    r.spec = spec;
    r.argv = spec.command;
    r.argv[0] = ResolveProgram(r.argv[0]);
    if (spec.pass_lcm_url && !lcm_url.empty()) {
      r.argv.push_back("--lcm-url");
      r.argv.push_back(lcm_url);
    }
    procs.push_back(std::move(r));
  }
  Say("profile " + profile.name + ": " + profile.description);
  for (auto& r : procs) Start(r);

  bool stop_all = false;
  int exit_code = 0;
  while (!stop_all) {
    if (int sig = g_signal.load()) {
      Say(std::string("received ") + strsignal(sig) + ": stopping");
      break;
    }
    PumpOutput(procs, 100);
    for (auto [i, status] : Reap(procs)) {
      Running& r = procs[i];
      const bool failed = !(WIFEXITED(status) && WEXITSTATUS(status) == 0);
      Say(r.spec.name + " " + Describe(status));
      if (!failed && r.spec.exit_stops_all) {
        Say(r.spec.name + " finished: stopping the launch");
        r.done = true;
        stop_all = true;
        continue;
      }
      // A process that ran for a while before failing starts its back-off afresh.
      if (failed) r.crashes = (Now() - r.started_at > 30.0) ? 1 : r.crashes + 1;
      const double delay = RestartDelay(r.spec, failed, r.crashes);
      if (delay < 0) {
        r.done = true;
        if (failed && r.spec.exit_stops_all) exit_code = 1;
        continue;
      }
      Say("restarting " + r.spec.name + " in " + std::to_string(delay) + " s");
      r.restart_at = Now() + delay;
    }
    for (auto& r : procs)
      if (r.pid <= 0 && !r.done && r.restart_at >= 0 && Now() >= r.restart_at) Start(r);
    bool any = false;
    for (auto& r : procs) any |= !r.done;
    if (!any) {
      Say("no process left");
      break;
    }
  }
  for (size_t i : StopOrder(profile)) StopOne(procs, i);
  Say("all stopped");
  return exit_code;
}

}  // namespace
}  // namespace hexapod::launch

int main(int argc, char** argv) {
  using namespace hexapod::launch;
  CLI::App app{"hexapod-launch: start the processes of a machine role (launch/profiles/*.toml), "
               "prefix their output, restart crashed ones with back-off, stop them in order on "
               "Ctrl-C/SIGTERM (publishers first, loggers last)."};
  std::string profile_arg, lcm_url, profiles_dir = HEXAPOD_PROFILES_DIR;
  std::vector<std::string> var_args;
  bool dry_run = false;
  app.add_option("profile", profile_arg, "Profile name (sim, robot, station, twin) or path to a .toml file")
      ->required();
  hexapod::bus::AddLcmUrlFlag(app, &lcm_url);
  app.add_option("--var", var_args, "KEY=VALUE for {KEY} placeholders in the profile (repeatable)");
  app.add_option("--profiles-dir", profiles_dir, "Where profile names are looked up")->capture_default_str();
  app.add_flag("--dry-run", dry_run, "Print the commands and exit");
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;

  std::map<std::string, std::string> vars;
  for (const auto& v : var_args) {
    auto eq = v.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "hexapod-launch: --var wants KEY=VALUE, got '" << v << "'\n";
      return 2;
    }
    vars[v.substr(0, eq)] = v.substr(eq + 1);
  }
  std::string path = profile_arg.find('/') != std::string::npos || profile_arg.ends_with(".toml")
                         ? profile_arg
                         : profiles_dir + "/" + profile_arg + ".toml";
  Profile profile;
  try {
    profile = LoadProfile(path, vars);
  } catch (const ProfileError& e) {
    std::cerr << "hexapod-launch: " << e.what() << "\n";
    return 2;
  }
  if (dry_run) {
    for (const auto& p : profile.processes) {
      std::cout << p.name << ":";
      for (const auto& a : p.command) std::cout << " " << a;
      if (p.pass_lcm_url && !lcm_url.empty()) std::cout << " --lcm-url " << lcm_url;
      std::cout << "\n";
    }
    return 0;
  }
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);
  return Run(profile, lcm_url);
}
