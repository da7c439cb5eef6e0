// log_test_publisher: publishes joint_state_t messages with seq 0..count-1 at a known rate
// on HEXAPOD_JOINT_STATE, for measuring what a logger loses. With --signal-pid it sends
// SIGINT (or --signal TERM) to that process right after publishing --signal-after messages, so
// "published before the stop request" is exactly seq 0..signal_after-1. Prints what it sent. Runs
// only inside tools/netns-run (it opens LCM).

#include <signal.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include "bus/channels.h"
#include "bus/flags.h"
#include "bus/lcm_shell.h"
#include "hexapod/joint_state_t.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Publishes numbered joint_state_t messages at a fixed rate (logger tests)."};
  int64_t count = 1000;
  double rate_hz = 1000;
  int signal_pid = 0;
  int64_t signal_after = -1;
  std::string url;
  std::string signal_name = "INT";
  app.add_option("--count", count, "Messages to publish")
      ->check(hexapod::bus::FiniteRange(1e-9, 1e9));
  app.add_option("--rate", rate_hz, "Hz; 0 = as fast as possible")
      ->check(hexapod::bus::FiniteRange(0.0, 1e9));
  app.add_option("--signal-pid", signal_pid,
                 "Process to send the signal to (negative: a process group)");
  app.add_option("--signal-after", signal_after, "Send it after this many messages");
  app.add_option("--signal", signal_name, "INT or TERM")->check(CLI::IsMember({"INT", "TERM"}));
  hexapod::bus::AddLcmUrlFlag(app, &url);
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;

  const int signal_number = signal_name == "TERM" ? SIGTERM : SIGINT;
  std::unique_ptr<lcm::LCM> lcm(hexapod::bus::OpenLcm(url));
  hexapod::joint_state_t msg{};
  msg.source = hexapod::joint_state_t::SOURCE_SIM;
  msg.tick = -1;
  msg.cmd_tick = -1;
  const auto start = std::chrono::steady_clock::now();
  int64_t signalled_at = -1;
  for (int64_t seq = 0; seq < count; ++seq) {
    if (rate_hz > 0) {
      std::this_thread::sleep_until(start + std::chrono::microseconds(static_cast<int64_t>(
                                                static_cast<double>(seq) * 1e6 / rate_hz)));
    }
    if (signal_pid != 0 && seq == signal_after) {
      ::kill(signal_pid, signal_number);
      signalled_at = seq;
    }
    msg.utime = hexapod::bus::WallTimeMicros();
    msg.seq = seq;
    for (int j = 0; j < 18; ++j) msg.position[j] = 0.001 * static_cast<double>(seq % 1000) + j;
    lcm->publish(hexapod::channels::kJointState, &msg);
  }
  if (signal_pid != 0 && signalled_at < 0) {
    ::kill(signal_pid, signal_number);
    signalled_at = count;
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("sent %lld messages in %.3f s (%.0f Hz); stop requested after %lld\n",
              static_cast<long long>(count), s, static_cast<double>(count) / s,
              static_cast<long long>(signalled_at));
  return 0;
}
