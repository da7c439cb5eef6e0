// hexapod-gait-drift: foot-position drift of the paper's open-loop Eq. 2 integration against
// the closed-loop default, after many gait cycles. Prints one line per mode and scenario:
// the foot error |nominal target - FK(theta)| at the end and its maximum over the run, the
// stance creep |target - home| (the gait's own bookkeeping), and the joints clamped.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <string>

#include "bus/flags.h"
#include "gait_controller/gait_core.h"

using namespace hexapod;
using namespace hexapod::gait;

int main(int argc, char** argv) {
  CLI::App app{
      "hexapod-gait-drift: foot drift after N pair-gait cycles, open loop (the paper's Eq. 2) vs "
      "closed loop"};
  int cycles = 10000;
  std::string config = DefaultConfigPath();
  app.add_option("--cycles", cycles, "gait cycles per run")
      ->check(hexapod::bus::FiniteRange(1e-9, 1e9))
      ->capture_default_str();
  app.add_option("--config", config, "robot description (TOML)")->capture_default_str();
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;
  RobotDescription robot;
  try {
    robot = LoadRobotDescription(config);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "hexapod-gait-drift: %s\n", e.what());
    return 2;
  }
  struct Scenario {
    const char* name;
    MotionCommand cmd;
  };
  MotionCommand straight, curve;
  straight.walk_m = Eigen::Vector2d(robot.gait.stride_m, 0);
  curve.walk_m = Eigen::Vector2d(0.03, 0.01);
  curve.yaw_rate = 0.3;
  // Foot error sampled at the end of cycles 1, 10, 100, ... (the touch-down of the last phase,
  // where the step limiter makes the closed loop lag most), then after stopping and 25 ticks
  // of standing still (the drift that stays).
  std::printf("%-7s %-9s %12s %12s %12s %12s %12s %12s %12s %10s %7s\n", "mode", "scenario",
              "err@1", "err@10", "err@100", "err@1000", "err@end", "err_at_rest", "stance_creep",
              "saturated", "time_s");
  // "open*": the paper's update with no per-tick joint step limit (the paper has none), to
  // separate Eq. 2's linearisation drift from what the servo-speed limit drops.
  for (int variant = 0; variant < 3; ++variant) {
    const IkMode mode = variant == 0 ? IkMode::kClosedLoop : IkMode::kOpenLoop;
    const char* mode_name = variant == 0 ? "closed" : variant == 1 ? "open" : "open*";
    for (const Scenario& s : {Scenario{"straight", straight}, Scenario{"curve", curve}}) {
      GaitCoreConfig cfg = GaitCoreConfig::FromDescription(robot);
      cfg.ik_mode = mode;
      if (variant == 2) cfg.ik.max_joint_step_rad = 1e9;
      GaitCore g(robot, cfg);
      LegJointArray home;
      for (auto& q : home) q = JointVector(robot.home_rad[0], robot.home_rad[1], robot.home_rad[2]);
      g.Reset(home, Mode::kStanding);
      const int64_t per_cycle = g.table().num_phases() * (cfg.gait.k_max + 1);
      auto err = [&] {
        double e = 0;
        for (int i = 0; i < kNumLegs; ++i) e = std::max(e, (g.targets()[i] - g.Foot(i)).norm());
        return e;
      };
      double sample[4] = {0, 0, 0, 0};
      const auto t0 = std::chrono::steady_clock::now();
      for (int64_t c = 1; c <= cycles; ++c) {
        for (int64_t t = 0; t < per_cycle; ++t) g.Step(s.cmd);
        if (c == 1) sample[0] = err();
        if (c == 10) sample[1] = err();
        if (c == 100) sample[2] = err();
        if (c == 1000) sample[3] = err();
      }
      const double at_end = err();
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      for (int t = 0; t < 25; ++t) g.Step(MotionCommand{});
      double creep = 0;
      for (int i = 0; i < kNumLegs; ++i)
        creep = std::max(creep, (g.targets()[i] - g.home_feet()[i]).norm());
      std::printf("%-7s %-9s %12.3e %12.3e %12.3e %12.3e %12.3e %12.3e %12.3e %10lld %7.3f\n",
                  mode_name, s.name, sample[0], sample[1], sample[2], sample[3], at_end, err(),
                  creep, static_cast<long long>(g.saturation_count()), secs);
    }
  }
  return 0;
}
