// Benchmarks of the servo driver's own cost per bus cycle (servo_driver/driver.cpp), and
// the wire-time budget of that cycle at the bus's baud rate, computed from the bytes the
// real packet builders produce. A pty has no baud limit, so the wire limit is computed, not
// measured; see servo_driver/README.md for how the figures combine.
//
//   build/bench/servo_cycle_bench            (prints the byte budget, then the timings)

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <map>
#include <thread>

#include "servo_driver/control_table.h"
#include "servo_driver/driver.h"
#include "servo_driver/emulator/in_memory_bus.h"
#include "servo_driver/emulator/pty_emulator.h"
#include "servo_driver/serial_bus.h"

namespace hexapod::servo {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return robot;
}
const Calibration& Cal() {
  static const Calibration cal = LoadCalibration(DefaultCalibrationPath(), Robot());
  return cal;
}

struct Budget {
  size_t sync_write, sync_read_request, sync_read_replies, slow_reads;
};

// Bytes on the wire per cycle, from the builders (18 servos, positions mid-range).
Budget ComputeBudget() {
  const std::vector<uint8_t> ids = Cal().Ids();
  std::vector<dxl::SyncWriteEntry> goals;
  for (uint8_t id : ids) goals.push_back({id, dxl::EncodeValue(2048, 4)});
  Budget b{};
  b.sync_write = dxl::SyncWrite(xl430::kGoalPosition.address, 4, goals).size();
  b.sync_read_request = dxl::SyncRead(126, 10, ids).size();
  b.sync_read_replies = ids.size() * dxl::BuildStatus(1, 0, dxl::Bytes(10, 0)).size();
  for (uint16_t len : {1, 1, 3}) {
    b.slow_reads += dxl::SyncRead(0, len, ids).size() +
                    ids.size() * dxl::BuildStatus(1, 0, dxl::Bytes(len, 0)).size();
  }
  return b;
}

void PrintBudget() {
  const Budget b = ComputeBudget();
  const double every_cycle = b.sync_write + b.sync_read_request + b.sync_read_replies;
  const double with_slow = every_cycle + b.slow_reads / 10.0;
  std::printf("Wire budget per cycle, 18 servos (bytes from the packet builders):\n");
  std::printf("  Sync Write goal positions       %4zu B\n", b.sync_write);
  std::printf("  Sync Read request (126, 10 B)   %4zu B\n", b.sync_read_request);
  std::printf("  18 status replies (10 B each)   %4zu B\n", b.sync_read_replies);
  std::printf("  slow reads (70, 98, 144) / 10   %6.1f B\n", b.slow_reads / 10.0);
  for (int baud : {1000000, 3000000, 4000000}) {
    const double us_per_byte = 10.0 * 1e6 / baud;  // 8N1: 10 bits per byte
    const double t = every_cycle * us_per_byte, ts = with_slow * us_per_byte;
    std::printf(
        "  at %7d baud: %.0f us -> %.0f Hz; with slow reads %.0f us -> %.0f Hz;"
        " with the XL430 default Return Delay 500 us x 18: %.0f Hz\n",
        baud, t, 1e6 / t, ts, 1e6 / ts, 1e6 / (ts + 18 * 500.0));
  }
  std::fflush(stdout);
}

// Records the emulator's reply to every request, then replays them without the emulator:
// the driver's own cost, with nothing but a map lookup behind the bus.
class ReplayBus : public ServoBus {
 public:
  explicit ReplayBus(emu::InMemoryBus* live) : live_(live) {}
  bool Open(std::string* e) override { return live_->Open(e); }
  void Close() override {}
  bool IsOpen() const override { return true; }
  IoStatus Send(std::span<const uint8_t> r) override {
    return replay_ ? IoStatus::kOk : live_->Send(r);
  }
  IoStatus Transact(std::span<const uint8_t> request, int64_t timeout_us,
                    const ByteSink& sink) override {
    const std::string key(request.begin(), request.end());
    if (replay_) {
      auto it = replies_.find(key);
      if (it == replies_.end()) return IoStatus::kTimeout;
      return sink(it->second) ? IoStatus::kOk : IoStatus::kTimeout;
    }
    dxl::Bytes got;
    const IoStatus s = live_->Transact(request, timeout_us, [&](std::span<const uint8_t> b) {
      got.insert(got.end(), b.begin(), b.end());
      return sink(b);
    });
    replies_[key] = got;
    return s;
  }
  IoStatus Drain(int64_t, int64_t) override { return IoStatus::kOk; }
  std::string last_error() const override { return ""; }
  int64_t NowUs() const override { return live_->NowUs(); }
  void StartReplay() { replay_ = true; }

 private:
  emu::InMemoryBus* live_;
  bool replay_ = false;
  std::map<std::string, dxl::Bytes> replies_;
};

// The driver alone: one tracking cycle (new command, Sync Write, Sync Read of 18 servos,
// parsing and checking, slow reads every tenth cycle) against recorded replies.
void BM_DriverCycleAlone(benchmark::State& state) {
  int64_t now = 0;
  emu::EmulatedServos servos(Cal().Ids(), emu::ServoModel{}, now);
  emu::InMemoryBus live(&servos, &now, 0);
  ReplayBus bus(&live);
  ServoDriver driver(Robot(), Cal(), DriverConfig{}, bus, BusTiming{});
  JointCommand cmd;
  for (int j = 0; j < kNumJoints; ++j) cmd.position[j] = Robot().home_rad[j % 3];
  for (int i = 0; i < 400; ++i) {
    now += 10000;
    cmd.tick = i;
    driver.OnCommand(cmd, now);
    driver.Cycle(now);
  }
  if (driver.status().state != DriverState::kTracking) state.SkipWithError("not tracking");
  bus.StartReplay();
  const int64_t timeouts = driver.status().counters.timeouts;
  int64_t tick = 1000;
  for (auto _ : state) {
    now += 10000;
    cmd.tick = ++tick;
    cmd.position[0] = Robot().home_rad[0] + 0.001 * (tick % 2);
    driver.OnCommand(cmd, now);
    benchmark::DoNotOptimize(driver.Cycle(now));
  }
  if (driver.status().counters.timeouts != timeouts) state.SkipWithError("replay missed a reply");
}
BENCHMARK(BM_DriverCycleAlone);

// The same cycle with the emulated servos answering in memory (their dynamics included).
void BM_DriverCycle(benchmark::State& state) {
  int64_t now = 0;
  emu::EmulatedServos servos(Cal().Ids(), emu::ServoModel{}, now);
  emu::InMemoryBus bus(&servos, &now, 0);
  ServoDriver driver(Robot(), Cal(), DriverConfig{}, bus, BusTiming{});
  JointCommand cmd;
  for (int j = 0; j < kNumJoints; ++j) cmd.position[j] = Robot().home_rad[j % 3];
  for (int i = 0; i < 400; ++i) {  // through start-up and the ramp
    now += 10000;
    cmd.tick = i;
    driver.OnCommand(cmd, now);
    driver.Cycle(now);
  }
  if (driver.status().state != DriverState::kTracking) state.SkipWithError("not tracking");
  int64_t tick = 1000;
  for (auto _ : state) {
    now += 10000;
    cmd.tick = ++tick;
    cmd.position[0] = 0.1 * ((tick % 2) ? 1 : -1);  // every cycle a new goal for one joint
    driver.OnCommand(cmd, now);
    benchmark::DoNotOptimize(driver.Cycle(now));
  }
  state.counters["bytes_per_cycle"] = benchmark::Counter(
      static_cast<double>(bus.bytes_sent() + bus.bytes_received()) / (state.iterations() + 400));
}
BENCHMARK(BM_DriverCycle);

// The emulated servos alone answering one cycle's packets (to subtract from the above).
void BM_EmulatorAnswersOneCycle(benchmark::State& state) {
  int64_t now = 0;
  emu::EmulatedServos servos(Cal().Ids(), emu::ServoModel{}, now);
  const std::vector<uint8_t> ids = Cal().Ids();
  std::vector<dxl::SyncWriteEntry> goals;
  for (uint8_t id : ids) goals.push_back({id, dxl::EncodeValue(2100, 4)});
  const dxl::Bytes write = dxl::SyncWrite(xl430::kGoalPosition.address, 4, goals);
  const dxl::Bytes read = dxl::SyncRead(126, 10, ids);
  for (auto _ : state) {
    now += 10000;
    servos.Receive(write, now);
    benchmark::DoNotOptimize(servos.Receive(read, now));
  }
}
BENCHMARK(BM_EmulatorAnswersOneCycle);

// The real thing minus the wire: the driver on LibSerial over a pseudo-terminal, the
// emulator serving it from another thread, one tracking cycle per iteration (wall time:
// system calls, both threads' work and the scheduler included; no baud limit).
void BM_DriverCycleOverPty(benchmark::State& state) {
  const std::string link =
      (std::filesystem::temp_directory_path() / ("servo_bench_" + std::to_string(::getpid())))
          .string();
  emu::PtyEmulator emulator(emu::EmulatedServos(Cal().Ids(), emu::ServoModel{}, emu::MonotonicUs()),
                            link);
  std::string error;
  if (!emulator.Start(&error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  std::atomic<bool> stop{false};
  std::thread server([&] { emulator.Run(stop); });
  {
    SerialBus bus(link, 1000000);
    BusTiming timing;
    timing.margin_us = 20000;
    ServoDriver driver(Robot(), Cal(), DriverConfig{}, bus, timing);
    JointCommand cmd;
    for (int j = 0; j < kNumJoints; ++j) cmd.position[j] = Robot().home_rad[j % 3];
    int64_t tick = 0;
    const int64_t warm_end = emu::MonotonicUs() + 2500000;  // start-up and the 2 s ramp
    while (emu::MonotonicUs() < warm_end) {
      cmd.tick = ++tick;
      driver.OnCommand(cmd, emu::MonotonicUs());
      driver.Cycle(emu::MonotonicUs());
    }
    if (driver.status().state != DriverState::kTracking) state.SkipWithError("not tracking");
    const BusCounters before = driver.status().counters;
    for (auto _ : state) {
      cmd.tick = ++tick;
      cmd.position[0] = Robot().home_rad[0] + 0.001 * (tick % 2);
      const int64_t now = emu::MonotonicUs();
      driver.OnCommand(cmd, now);
      benchmark::DoNotOptimize(driver.Cycle(now));
    }
    const BusCounters& after = driver.status().counters;
    state.counters["timeouts"] = static_cast<double>(after.timeouts - before.timeouts);
    state.counters["crc_errors"] = static_cast<double>(after.crc_errors - before.crc_errors);
  }
  stop.store(true);
  server.join();
}
BENCHMARK(BM_DriverCycleOverPty)->UseRealTime()->MinTime(3.0);

// Protocol work alone: build the Sync Write and Sync Read, parse 18 replies.
void BM_ProtocolOneCycle(benchmark::State& state) {
  const std::vector<uint8_t> ids = Cal().Ids();
  dxl::Bytes replies;
  for (uint8_t id : ids) {
    const dxl::Bytes r = dxl::BuildStatus(id, 0, dxl::Bytes(10, 0x11));
    replies.insert(replies.end(), r.begin(), r.end());
  }
  for (auto _ : state) {
    std::vector<dxl::SyncWriteEntry> goals;
    for (uint8_t id : ids) goals.push_back({id, dxl::EncodeValue(2048 + id, 4)});
    benchmark::DoNotOptimize(dxl::SyncWrite(116, 4, goals));
    benchmark::DoNotOptimize(dxl::SyncRead(126, 10, ids));
    dxl::StreamParser parser;
    parser.Feed(replies);
    int n = 0;
    while (auto e = parser.Next()) n += e->type == dxl::StreamParser::EventType::kPacket;
    benchmark::DoNotOptimize(n);
  }
}
BENCHMARK(BM_ProtocolOneCycle);

}  // namespace
}  // namespace hexapod::servo

int main(int argc, char** argv) {
  hexapod::servo::PrintBudget();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
