#include "tests/support/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace hexapod::test {
namespace {

double MonotonicS() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The environment with `extra` NAME=VALUE entries replacing or adding to it.
std::vector<std::string> Environment(const std::vector<std::string>& extra) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    const std::string name = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const std::string& x : extra) replaced |= x.substr(0, x.find('=')) == name;
    if (!replaced) env.push_back(entry);
  }
  env.insert(env.end(), extra.begin(), extra.end());
  return env;
}

int StatusOf(int wait_status) {
  if (WIFEXITED(wait_status)) return WEXITSTATUS(wait_status);
  if (WIFSIGNALED(wait_status)) return 128 + WTERMSIG(wait_status);
  return -1;
}

// Starts argv with stdout and stderr to the files (empty: inherited); -1 on failure.
pid_t Spawn(std::vector<std::string> argv, const std::string& out, const std::string& err,
            const std::vector<std::string>& env_extra) {
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  std::vector<std::string> env = Environment(env_extra);
  std::vector<char*> envp;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  if (!out.empty()) {
    posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (err == out) {
      posix_spawn_file_actions_adddup2(&fa, 1, 2);
    } else {
      posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    }
  }
  pid_t pid = -1;
  if (posix_spawn(&pid, args[0], &fa, nullptr, args.data(), envp.data()) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

std::string NewTempDir() {
  std::string templ = (std::filesystem::temp_directory_path() / "hexapod-child-XXXXXX").string();
  return mkdtemp(templ.data()) ? templ : std::string();
}

}  // namespace

ChildProcess::ChildProcess(std::vector<std::string> argv)
    : ChildProcess(std::move(argv), Options{}) {}

ChildProcess::ChildProcess(std::vector<std::string> argv, Options options) {
  if (options.capture) {
    dir_ = NewTempDir();
    out_ = dir_ + "/stdout";
    err_ = dir_ + "/stderr";
  }
  pid_ = Spawn(std::move(argv), out_, err_, options.env);
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !exited_) Stop();
  if (!dir_.empty()) {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
}

bool ChildProcess::Alive() { return pid_ > 0 && Wait(0) == -1; }

int ChildProcess::Wait(double timeout_s) {
  if (exited_ || pid_ <= 0) return status_;
  const double end = MonotonicS() + timeout_s;
  for (;;) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      status_ = StatusOf(status);
      return status_;
    }
    if (MonotonicS() >= end) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void ChildProcess::Signal(int sig) {
  if (pid_ > 0 && !exited_) kill(pid_, sig);
}

int ChildProcess::Stop(int sig, double timeout_s) {
  if (pid_ <= 0 || exited_) return status_;
  Signal(sig);
  if (Wait(timeout_s) == -1) {
    Signal(SIGKILL);
    Wait(60);
  }
  return status_;
}

std::string ChildProcess::Stdout() const { return out_.empty() ? "" : ReadAll(out_); }
std::string ChildProcess::Stderr() const { return err_.empty() ? "" : ReadAll(err_); }

RunResult Run(const std::vector<std::string>& argv, double timeout_s,
              const std::vector<std::string>& env) {
  const std::string dir = NewTempDir();
  const std::string out = dir + "/stdout", err = dir + "/stderr";
  RunResult r;
  const pid_t pid = Spawn(argv, out, err, env);
  if (pid > 0) {
    const double end = MonotonicS() + timeout_s;
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) != pid) {
      if (MonotonicS() >= end) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    r.status = StatusOf(status);
    r.out = ReadAll(out);
    r.err = ReadAll(err);
  }
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  return r;
}

}  // namespace hexapod::test
