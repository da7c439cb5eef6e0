#include "bus/lcm_shell.h"

#include <sys/select.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <random>

namespace hexapod::bus {
namespace {
std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop.store(true); }
}  // namespace

lcm::LCM* OpenLcm(const std::string& url) {
  auto* lcm = new lcm::LCM(url);
  if (!lcm->good()) {
    delete lcm;
    throw std::runtime_error("cannot start LCM on '" +
                             (url.empty() ? std::string("default URL") : url) +
                             "' (is multicast routed? see tools/netns-run)");
  }
  return lcm;
}

int64_t WallTimeMicros() {
  using namespace std::chrono;
  return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

int64_t RandomId() {
  std::random_device rd;
  const uint64_t v = (uint64_t{rd()} << 32) ^ rd();
  return static_cast<int64_t>((v >> 1) | 1);  // positive, never 0
}

int64_t MonotonicMicros() {
  using namespace std::chrono;
  return duration_cast<microseconds>(steady_clock::now().time_since_epoch()).count();
}

bool IsValidChannelPattern(const std::string& pattern) {
  lcm::LCM probe("memq://");
  if (!probe.good()) return false;
  lcm_subscription_t* sub = lcm_subscribe(
      probe.getUnderlyingLCM(), pattern.c_str(), [](const lcm_recv_buf_t*, const char*, void*) {},
      nullptr);
  if (sub == nullptr) return false;
  lcm_unsubscribe(probe.getUnderlyingLCM(), sub);
  return true;
}

bool HandleFor(lcm::LCM& lcm, int timeout_ms) { return lcm.handleTimeout(timeout_ms) > 0; }

void HandleUntil(lcm::LCM& lcm, int64_t deadline_us, const std::function<bool()>& done) {
  const int fd = lcm.getFileno();
  while (!StopRequested()) {
    const int64_t left = std::max<int64_t>(deadline_us - MonotonicMicros(), 0);
    fd_set fds;
    FD_ZERO(&fds);
    FD_SET(fd, &fds);
    timeval tv{static_cast<time_t>(left / 1000000), static_cast<suseconds_t>(left % 1000000)};
    const int r = select(fd + 1, &fds, nullptr, nullptr, &tv);
    if (r > 0) lcm.handle();
    if (r < 0 && errno != EINTR) return;
    if (left == 0 || (r > 0 && done && done())) return;
  }
}

Pacer::Pacer(int64_t period_us) : period_us_(period_us), next_us_(MonotonicMicros() + period_us) {}

void Pacer::WaitAndHandle(lcm::LCM& lcm) {
  if (period_us_ <= 0) {
    while (lcm.handleTimeout(0) > 0) {
    }
    next_us_ = MonotonicMicros();
    return;
  }
  HandleUntil(lcm, next_us_);
  next_us_ += period_us_;
  const int64_t now = MonotonicMicros();
  if (now > next_us_) {  // fell behind by a whole period: count it and restart the schedule
    ++overruns_;
    next_us_ = now + period_us_;
  }
}

void InstallStopHandlers() {
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
}

bool StopRequested() { return g_stop.load(); }

}  // namespace hexapod::bus
