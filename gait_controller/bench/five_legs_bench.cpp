// Five-leg benchmark (run by hand, not in CI: gait_controller/bench/five_legs_bench.sh): the
// simulator walked in lockstep by the controller (sim_ode/lockstep_walk.h), forward at the
// paper's stride for 15 s, for each intact gait and for the pair gait with each leg failed at
// 3 s. Prints one table row per run: speed (m/s, % of the intact pair gait), lowest
// ground-truth static margin, largest tilt, ticks from the failure to the five-leg gait.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim_ode/lockstep_walk.h"

int main(int argc, char** argv) {
  using namespace hexapod;
  using namespace hexapod::sim;
  const RobotDescription robot =
      LoadRobotDescription(argc > 1 ? std::string(argv[1]) : DefaultConfigPath());
  LockstepWalkOptions o;
  std::printf(
      "walking forward at V = %.3f m for %.0f s; failure at %.0f s, figures from then "
      "(speed from %.0f s on)\n\n",
      robot.gait.stride_m, o.end_s, o.fail_at_s, o.fail_at_s + o.steady_s);
  std::printf(
      "| gait | failed leg | speed | of intact pair | lowest true margin | max tilt | "
      "switch after |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  double pair_speed = 0;
  auto row = [&](const std::string& gait, int failed_leg) {
    LockstepWalkOptions run = o;
    run.gait = gait;
    run.failed_leg = failed_leg;
    const LockstepWalk r = WalkInLockstep(robot, run);
    if (gait == "pair" && failed_leg < 0) pair_speed = r.speed_m_s;
    const std::string name = failed_leg < 0 ? gait : r.gait;
    const std::string leg = failed_leg < 0 ? "–" : std::to_string(failed_leg + 1);
    const std::string sw =
        failed_leg < 0 ? "–"
        : r.switch_tick < 0
            ? "never"
            : std::to_string(static_cast<long long>(r.switch_tick - r.fail_tick)) + " ticks";
    std::printf("| %s | %s | %.4f m/s | %.0f %% | %.3f m | %.3f rad | %s |\n", name.c_str(),
                leg.c_str(), r.speed_m_s, 100 * r.speed_m_s / pair_speed, r.lowest_margin_m,
                r.max_tilt_rad, sw.c_str());
    std::fflush(stdout);
  };
  for (const char* gait : {"pair", "tripod", "wave"}) row(gait, -1);
  for (int leg = 0; leg < kNumLegs; ++leg) row("pair", leg);
  return EXIT_SUCCESS;
}
