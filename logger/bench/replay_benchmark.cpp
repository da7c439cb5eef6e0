// Speed of `hexapod-log replay`: logs read, indexed, replayed and compared byte for byte,
// as `hexapod-log replay` does (the robot description is loaded once, outside the timing).
// Reports ticks per second and the speed-up over real time (control time / replay time):
//   - a logged lockstep run of 3000 ticks made here (walking, turning, changing direction,
//     a second teleop sender);
//   - every golden log of tests/data/;
//   - the logs named in $HEXAPOD_REPLAY_LOGS (colon-separated), e.g. the main job's.
//
//   build/bin/replay_benchmark [--benchmark_min_time=2s]
//   HEXAPOD_REPLAY_LOGS=out/run-.../mission.lcmlog build/bin/replay_benchmark

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "logger/log_files.h"
#include "logger/test/controller_run.h"

namespace hexapod::logger {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription robot = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return robot;
}

void ReplayFile(benchmark::State& state, const std::string& path) {
  ReplayResult result;
  for (auto _ : state) {
    const LoadedLog log = LoadLog(path);
    RobotDescription robot = Robot();
    const RecordedSettings settings = RecordedConfig(log.input, &robot, 0);
    result = ReplayLog(log, robot, settings.config, {});
    benchmark::DoNotOptimize(result.identical);
  }
  if (!result.ok()) state.SkipWithError("replay diverged");
  const double control_s = static_cast<double>(result.compared) * result.period_s;
  state.counters["ticks_per_s"] = benchmark::Counter(
      static_cast<double>(result.compared) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
  // Control seconds replayed per second of replay = the speed-up over real time.
  state.counters["x_real_time"] = benchmark::Counter(
      control_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_ReplayLockstepRun(benchmark::State& state) {
  testing::TempDir dir;
  const std::string path = dir.File("run.lcmlog");
  testing::WriteLog(
      path, testing::RecordRun(Robot(), /*lockstep=*/true, static_cast<int>(state.range(0))));
  ReplayFile(state, path);
}
BENCHMARK(BM_ReplayLockstepRun)->Arg(3000)->Unit(benchmark::kMillisecond);

void RegisterLogs() {
  std::vector<std::string> paths;
  for (const auto& e : std::filesystem::directory_iterator(HEXAPOD_SOURCE_DIR "/tests/data")) {
    if (e.path().extension() == ".lcmlog") paths.push_back(e.path().string());
  }
  std::sort(paths.begin(), paths.end());
  if (const char* extra = std::getenv("HEXAPOD_REPLAY_LOGS")) {
    std::stringstream list(extra);
    for (std::string p; std::getline(list, p, ':');) {
      if (!p.empty()) paths.push_back(p);
    }
  }
  for (const std::string& p : paths) {
    benchmark::RegisterBenchmark(
        ("BM_ReplayLog/" + std::filesystem::path(p).stem().string()).c_str(),
        [p](benchmark::State& s) { ReplayFile(s, p); })
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace
}  // namespace hexapod::logger

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  hexapod::logger::RegisterLogs();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
