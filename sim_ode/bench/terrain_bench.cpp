// The terrain benchmark: the pair gait at the paper's stride, in lockstep with the simulator,
// over flat ground, a 3 cm step (up and down), a 10 degree slope (up and across) and seeded
// rough ground, with the paper's blind footing beside the adaptive one. Prints a Markdown
// table (sim_ode/README.md, "Terrain benchmark"). By hand:
//   build/bin/terrain_bench [--seeds 100] [--only flat|step|slope|rough] [--verbose]

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "sim_ode/terrain_walk.h"

namespace hexapod::sim {
namespace {

const char* Name(gait::Footing f) { return f == gait::Footing::kBlind ? "blind" : "adaptive"; }
const char* Name(gait::LevelMode m) { return m == gait::LevelMode::kOff ? "off" : "level"; }

constexpr gait::Footing kFootings[] = {gait::Footing::kBlind, gait::Footing::kAdaptive};
constexpr gait::LevelMode kLevels[] = {gait::LevelMode::kOff, gait::LevelMode::kLevel};

void Row(const std::string& course, gait::LevelMode level, gait::Footing footing,
         const std::string& figures) {
  std::printf("| %s | %s | %s | %s |\n", course.c_str(), Name(level), Name(footing),
              figures.c_str());
  std::fflush(stdout);
}

std::string Format(const char* format, auto... args) {
  char text[400];
  std::snprintf(text, sizeof text, format, args...);
  return text;
}

// Both runs of one course give the same ground truth, bit for bit.
std::string Repeat(const RobotDescription& robot, const Terrain& terrain,
                   const TerrainWalkOptions& o, const TerrainWalk& first) {
  return WalkTerrain(robot, terrain, o).truth_hash == first.truth_hash ? "repeat bit-identical"
                                                                       : "REPEAT DIFFERS";
}

void Flat(const RobotDescription& robot) {
  for (gait::Footing f : kFootings) {
    TerrainWalkOptions o;
    o.footing = f;
    o.seconds = 12;
    const TerrainWalk w = WalkTerrain(robot, Terrain{}, o);
    Row("flat", o.level, f,
        Format("%.3f m in 12 s, %lld swings, max tilt %.3f rad, touch-down by load within one "
               "tick %d of %d, false %d, max slip %.4f m, wait ticks %lld; %s",
               w.travelled_m, static_cast<long long>(w.swings), w.max_tilt_rad,
               w.contact.within_one, w.contact.touchdowns, w.contact.false_events, w.max_slip_m,
               static_cast<long long>(w.search_ticks), Repeat(robot, Terrain{}, o, w).c_str()));
  }
}

// The near edge at ten places 5 mm apart, so that the feet come down at different distances
// from it; the platform is 0.8 m deep and the robot walks 1.8 m: up onto it and down off it.
void Step(const RobotDescription& robot, double apex, bool verbose) {
  for (gait::LevelMode level : kLevels) {
    for (gait::Footing f : kFootings) {
      int clean = 0, touched = 0, tilted = 0, short_of = 0;
      double worst_tilt = 0;
      for (int e = 0; e < 10; ++e) {
        const double edge = 0.45 + 0.005 * e;
        const Terrain step = ParseTerrain(
            Format("[[box]]\ncenter = [%.4f, 0.0, 0.015]\nsize = [0.8, 2.0, 0.03]\n", edge + 0.4),
            "terrain_bench step");
        TerrainWalkOptions o;
        o.footing = f;
        o.level = level;
        o.foot_height_m = apex;
        o.seconds = 45;
        o.stop_after_m = 1.8;
        const TerrainWalk w = WalkTerrain(robot, step, o);
        const bool link = w.link_contact_steps > 0 || w.body_contact_steps > 0;
        touched += link ? 1 : 0;
        tilted += w.max_tilt_rad > 0.15 ? 1 : 0;
        short_of += w.reached_m < 1.8 || w.fell ? 1 : 0;
        clean += !link && w.max_tilt_rad <= 0.15 && w.reached_m >= 1.8 && !w.fell ? 1 : 0;
        worst_tilt = std::max(worst_tilt, w.max_tilt_rad);
        if (verbose)
          Row(Format("step 3 cm, edge at %.3f m", edge), level, f,
              Format("tilt %.3f rad, body / link contact steps %lld / %lld, early %lld, "
                     "blocked %lld, at limit %lld",
                     w.max_tilt_rad, static_cast<long long>(w.body_contact_steps),
                     static_cast<long long>(w.link_contact_steps),
                     static_cast<long long>(w.early_touchdowns),
                     static_cast<long long>(w.blocked_touchdowns),
                     static_cast<long long>(w.search_limits)));
      }
      Row("step 3 cm, up and down", level, f,
          Format("%d of 10 edge places clean (up and down, no body or link contact, tilt <= 0.15 "
                 "rad); link contact at %d, tilt > 0.15 at %d, short of 1.8 m at %d; worst tilt "
                 "%.3f rad",
                 clean, touched, tilted, short_of, worst_tilt));
    }
  }
}

void Slope(const RobotDescription& robot) {
  const Terrain slope = ParseTerrain("[slope]\npitch_deg = 10.0\n", "terrain_bench slope");
  for (const char* way : {"up", "across"}) {
    for (gait::LevelMode level : kLevels) {
      for (gait::Footing f : kFootings) {
        TerrainWalkOptions o;
        o.footing = f;
        o.level = level;
        o.seconds = 18;
        o.walk = std::string(way) == "up" ? Eigen::Vector2d::UnitX() : Eigen::Vector2d::UnitY();
        const TerrainWalk w = WalkTerrain(robot, slope, o);
        Row(std::string("slope 10 deg, ") + way, level, f,
            Format("%.3f m in 18 s, steady |roll| %.4f, |pitch| %.4f rad, max slip %.4f m, "
                   "link contact steps %lld; %s",
                   w.travelled_m, w.steady_roll_pitch_worst[0], w.steady_roll_pitch_worst[1],
                   w.max_slip_m, static_cast<long long>(w.link_contact_steps),
                   Repeat(robot, slope, o, w).c_str()));
      }
    }
  }
}

void Rough(const RobotDescription& robot, int seeds, bool verbose) {
  for (gait::LevelMode level : kLevels) {
    for (gait::Footing f : kFootings) {
      int walked = 0, repeat_differs = 0;
      double worst_tilt = 0, worst_slip = 0;
      std::vector<int> failed;
      for (int seed = 1; seed <= seeds; ++seed) {
        const Terrain rough = ParseTerrain(
            Format("[rough]\namplitude = 0.015\ncell = 0.05\nseed = %d\nx_range = [-0.6, 2.0]\n"
                   "y_range = [-1.0, 1.0]\n",
                   seed),
            "terrain_bench rough");
        TerrainWalkOptions o;
        o.footing = f;
        o.level = level;
        o.foot_height_m = 0.035;
        o.seconds = 30;
        o.stop_after_m = 1.0;
        const TerrainWalk w = WalkTerrain(robot, rough, o);
        const bool ok = !w.fell && w.reached_m >= 1.0;
        walked += ok ? 1 : 0;
        if (!ok) failed.push_back(seed);
        worst_tilt = std::max(worst_tilt, w.max_tilt_rad);
        worst_slip = std::max(worst_slip, w.max_slip_m);
        if (seed == 1 && Repeat(robot, rough, o, w) != "repeat bit-identical") ++repeat_differs;
        if (verbose)
          Row(Format("rough, seed %d", seed), level, f,
              Format("reached %.3f m, tilt %.3f rad, fell %s, link contact steps %lld", w.reached_m,
                     w.max_tilt_rad, w.fell ? "yes" : "no",
                     static_cast<long long>(w.link_contact_steps)));
      }
      std::string which;
      for (int s : failed) {
        which += ' ';
        which += std::to_string(s);
      }
      Row("rough +-1.5 cm, 5 cm cells", level, f,
          Format("%d of %d seeds walked 1 m without a fall (short or fell:%s); worst tilt %.3f "
                 "rad, worst slip %.4f m; seed 1 %s",
                 walked, seeds, which.empty() ? " none" : which.c_str(), worst_tilt, worst_slip,
                 repeat_differs ? "REPEAT DIFFERS" : "repeat bit-identical"));
    }
  }
}

}  // namespace
}  // namespace hexapod::sim

int main(int argc, char** argv) {
  using namespace hexapod;
  CLI::App app{"terrain benchmark: blind and adaptive footing over the terrain courses"};
  int seeds = 100;
  std::string only;
  double step_apex = 0.045;
  bool verbose = false;
  app.add_option("--seeds", seeds, "rough-ground seeds")->check(CLI::Range(1, 10000));
  app.add_option("--only", only, "one course")
      ->check(CLI::IsMember({"flat", "step", "slope", "rough"}));
  app.add_option("--step-apex", step_apex, "swing apex on the step, m")
      ->check(CLI::Range(0.005, 0.1));
  app.add_flag("--verbose", verbose, "a row per step edge and rough seed too");
  CLI11_PARSE(app, argc, argv);
  const RobotDescription robot = LoadRobotDescription(DefaultConfigPath());
  std::printf("| course | attitude | footing | figures |\n|---|---|---|---|\n");
  if (only.empty() || only == "flat") sim::Flat(robot);
  if (only.empty() || only == "step") sim::Step(robot, step_apex, verbose);
  if (only.empty() || only == "slope") sim::Slope(robot);
  if (only.empty() || only == "rough") sim::Rough(robot, seeds, verbose);
  return 0;
}
