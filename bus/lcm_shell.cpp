#include "bus/lcm_shell.h"

#include <atomic>
#include <chrono>
#include <csignal>

namespace hexapod::bus {
namespace {
std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop.store(true); }
}  // namespace

lcm::LCM* OpenLcm(const std::string& url) {
  auto* lcm = new lcm::LCM(url);
  if (!lcm->good()) {
    delete lcm;
    throw std::runtime_error("cannot start LCM on '" + (url.empty() ? std::string("default URL") : url) +
                             "' (is multicast routed? see tools/netns-run)");
  }
  return lcm;
}

int64_t WallTimeMicros() {
  using namespace std::chrono;
  return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

int64_t MonotonicMicros() {
  using namespace std::chrono;
  return duration_cast<microseconds>(steady_clock::now().time_since_epoch()).count();
}

bool IsValidChannelPattern(const std::string& pattern) {
  lcm::LCM probe("memq://");
  if (!probe.good()) return false;
  lcm_subscription_t* sub = lcm_subscribe(
      probe.getUnderlyingLCM(), pattern.c_str(),
      [](const lcm_recv_buf_t*, const char*, void*) {}, nullptr);
  if (sub == nullptr) return false;
  lcm_unsubscribe(probe.getUnderlyingLCM(), sub);
  return true;
}

bool HandleFor(lcm::LCM& lcm, int timeout_ms) { return lcm.handleTimeout(timeout_ms) > 0; }

void InstallStopHandlers() {
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
}

bool StopRequested() { return g_stop.load(); }

}  // namespace hexapod::bus
