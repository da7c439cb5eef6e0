// Times signing and verifying one message (bus/auth.h: HMAC-SHA-512/256 over the encoding
// with the tag zeroed, and the channel name), for the two signed types, and the whole
// command gate (verify + lock) a backend runs per joint command.
//
//   <build>/bin/auth_benchmark [--benchmark_repetitions=5 ...]

#include <benchmark/benchmark.h>

#include <vector>

#include "bus/auth.h"
#include "bus/command_gate.h"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"

namespace {

using namespace hexapod;

const bus::AuthKey& Key() {
  static const bus::AuthKey key = bus::AuthKey::Generate();
  return key;
}

template <class T>
T Message() {
  T m{};
  m.utime = 1'000'000;
  if constexpr (requires { m.controller_id; }) {
    m.controller_id = 42;
    for (double& q : m.position) q = 0.5;
  } else {
    m.sender = "teleop-host-1234";
  }
  return m;
}

template <class T>
void BM_Sign(benchmark::State& state) {
  bus::Signer signer(Key(), 1);
  T m = Message<T>();
  int64_t now = 1'000'000;
  for (auto _ : state) {
    signer.Sign(&m, "HEXAPOD_X", ++now);
    benchmark::DoNotOptimize(m.auth_tag);
  }
}
BENCHMARK_TEMPLATE(BM_Sign, joint_cmd_t);
BENCHMARK_TEMPLATE(BM_Sign, teleop_cmd_t);

// Signed messages with rising counters, re-signed (untimed) when used up: the verifier
// takes each counter once.
template <class T>
class SignedBatch {
 public:
  explicit SignedBatch(const char* channel) : channel_(channel), signer_(Key(), 1) {
    batch_.resize(4096, Message<T>());
    Refill();
  }
  const T& Next(benchmark::State& state) {
    if (next_ == batch_.size()) {
      state.PauseTiming();
      Refill();
      state.ResumeTiming();
    }
    return batch_[next_++];
  }
  int64_t now() const { return now_; }

 private:
  void Refill() {
    for (T& m : batch_) signer_.Sign(&m, channel_, ++now_);
    next_ = 0;
  }
  const char* channel_;
  bus::Signer signer_;
  std::vector<T> batch_;
  size_t next_ = 0;
  int64_t now_ = 1'000'000;
};

template <class T>
void BM_Verify(benchmark::State& state) {
  SignedBatch<T> batch("HEXAPOD_X");
  bus::Verifier verifier(Key(), bus::kAuthWindowUs);
  for (auto _ : state) {
    const T& m = batch.Next(state);
    benchmark::DoNotOptimize(verifier.Verify(m, "HEXAPOD_X", "s", batch.now()));
  }
}
BENCHMARK_TEMPLATE(BM_Verify, joint_cmd_t);
BENCHMARK_TEMPLATE(BM_Verify, teleop_cmd_t);

void BM_GateAdmit(benchmark::State& state) {
  SignedBatch<joint_cmd_t> batch("HEXAPOD_JOINT_CMD");
  bus::CommandGate gate(Key(), 500'000, "HEXAPOD_JOINT_CMD");
  for (auto _ : state) {
    const joint_cmd_t& m = batch.Next(state);
    benchmark::DoNotOptimize(gate.Admit(m, batch.now(), batch.now()));
  }
}
BENCHMARK(BM_GateAdmit);

}  // namespace

BENCHMARK_MAIN();
