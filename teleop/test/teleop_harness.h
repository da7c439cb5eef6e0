#pragma once

// Test support for the end-to-end tests and the timing tool: a child process running
// hexapod-teleop, and a receiver collecting what it publishes. Not part of any library.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bus/channels.h"
#include "bus/lcm_shell.h"
#include "hexapod/gamepad_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"
#include "tests/support/child_process.h"

extern char** environ;

namespace hexapod::teleop {

/// The binary under test: $HEXAPOD_TELEOP_BIN, else <build>/bin/hexapod-teleop.
inline const std::string kBinary = [] {
  const char* env = std::getenv("HEXAPOD_TELEOP_BIN");
  return std::string(env && *env ? env : HEXAPOD_BIN_DIR "/hexapod-teleop");
}();

inline double MonoS() { return bus::MonotonicMicros() / 1e6; }

inline std::string TempDir() {
  static std::string dir = [] {
    char tmpl[] = "/tmp/teleop_process_test.XXXXXX";
    const char* d = mkdtemp(tmpl);
    return std::string(d ? d : "/tmp");
  }();
  return dir;
}

inline std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// hexapod-teleop with `args`, its output captured (tests/support/child_process.h). `tag`
// names the run in failure messages; `realtime` appends --realtime (except to --help).
class Process : public test::ChildProcess {
 public:
  Process(std::vector<std::string> args, const std::string& tag, bool realtime = true)
      : test::ChildProcess(Command(std::move(args), realtime)), tag_(tag) {}
  const std::string& tag() const { return tag_; }

 private:
  static std::vector<std::string> Command(std::vector<std::string> args, bool realtime) {
    // Timing checks need the process to run when its timer fires, on a machine shared with
    // builds; --realtime asks for SCHED_FIFO (and falls back, with a warning, if refused).
    if (realtime && !args.empty() && args[0] != "--help") args.push_back("--realtime");
    args.insert(args.begin(), kBinary);
    return args;
  }
  std::string tag_;
};

template <typename T>
struct Received {
  double recv_s;  // monotonic receive time
  T msg;
};

// Collects HEXAPOD_TELEOP and HEXAPOD_GAMEPAD from one sender, on its own thread.
class Bus {
 public:
  explicit Bus(std::string sender) : sender_(std::move(sender)), lcm_(bus::OpenLcm("")) {
    // Plain-function subscriptions: UBSan flags LCM's member-function dispatch (see README).
    lcm_->subscribeFunction(channels::kTeleop, &Bus::TeleopThunk, this);
    lcm_->subscribeFunction(channels::kGamepad, &Bus::GamepadThunk, this);
    thread_ = std::thread([this] {
      while (!stop_) lcm_->handleTimeout(20);
    });
  }
  ~Bus() {
    stop_ = true;
    thread_.join();
  }
  lcm::LCM& lcm() { return *lcm_; }

  // Lets the receiving thread catch up with what a process published before it exited.
  void Settle() const { std::this_thread::sleep_for(std::chrono::milliseconds(200)); }

  std::vector<Received<teleop_cmd_t>> Teleop() {
    std::lock_guard<std::mutex> l(mu_);
    return teleop_;
  }
  std::vector<Received<gamepad_t>> Gamepad() {
    std::lock_guard<std::mutex> l(mu_);
    return gamepad_;
  }
  // Waits until pred holds for the last teleop message (or times out).
  bool WaitFor(const std::function<bool(const teleop_cmd_t&)>& pred, double timeout_s = 3) {
    const double end = MonoS() + timeout_s;
    while (MonoS() < end) {
      {
        std::lock_guard<std::mutex> l(mu_);
        if (!teleop_.empty() && pred(teleop_.back().msg)) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return false;
  }

 private:
  static void TeleopThunk(const lcm::ReceiveBuffer* rbuf, const std::string& ch, Bus* self) {
    self->OnTeleop(rbuf, ch);
  }
  static void GamepadThunk(const lcm::ReceiveBuffer* rbuf, const std::string& ch, Bus* self) {
    self->OnGamepad(rbuf, ch);
  }
  void OnTeleop(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    teleop_cmd_t m;
    if (bus::SafeDecode(rbuf, &m) != bus::DecodeStatus::kOk || m.sender != sender_) return;
    std::lock_guard<std::mutex> l(mu_);
    teleop_.push_back({MonoS(), m});
  }
  void OnGamepad(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    gamepad_t m;
    if (bus::SafeDecode(rbuf, &m) != bus::DecodeStatus::kOk || m.sender != sender_) return;
    std::lock_guard<std::mutex> l(mu_);
    gamepad_.push_back({MonoS(), m});
  }

  std::string sender_;
  std::unique_ptr<lcm::LCM> lcm_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::mutex mu_;
  std::vector<Received<teleop_cmd_t>> teleop_;
  std::vector<Received<gamepad_t>> gamepad_;
};

// Script time of a message: seconds of publisher clock since the run's first message.
template <typename T>
inline double T_s(const std::vector<Received<T>>& all, const T& m) {
  return (m.utime - all.front().msg.utime) / 1e6;
}

// The messages published within [from, to) of script time.
inline std::vector<teleop_cmd_t> Window(const std::vector<Received<teleop_cmd_t>>& all, double from,
                                        double to) {
  std::vector<teleop_cmd_t> out;
  for (const auto& r : all) {
    const double t = T_s(all, r.msg);
    if (t >= from && t < to) out.push_back(r.msg);
  }
  return out;
}

/// The messages without the goodbye (the neutral MODE_RELEASE an interactive run ends with).
inline std::vector<Received<teleop_cmd_t>> WithoutGoodbyeCopy(
    std::vector<Received<teleop_cmd_t>> all) {
  if (!all.empty() && all.back().msg.mode_request == teleop_cmd_t::MODE_RELEASE) all.pop_back();
  return all;
}

}  // namespace hexapod::teleop
