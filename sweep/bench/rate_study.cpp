// The physics-rate study behind sim.physics.rate (sim_ode/README.md, "Physics rate"): the
// walks and the stand of the tests, run in process (sweep/mission.h) at each rate and
// compared with a 2 kHz reference, each figure against a stated tolerance. Prints a markdown
// table and the lowest rate that meets every tolerance.
//
//   build/bin/sim_rate_study                  2000 (reference) 1000 500 250 200 100 Hz
//   build/bin/sim_rate_study 2000 100 50      the first rate is the reference
//
// Everything but the rate is the shipped configuration (config/tigerbug.toml,
// sim_ode/config/sim.toml) and hexapod-gait's defaults.

#include <time.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "robot_model/description.h"
#include "robot_model/toml_reader.h"
#include "sim_ode/sim_config.h"
#include "sweep/mission.h"

namespace {

using namespace hexapod;
using sweep::MissionMetrics;

double CpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Walk {
  MissionMetrics m;
  double per_cycle_m = 0;    // distance per gait cycle
  double landing_ticks = 0;  // mean ticks from a swing's start until its feet are on the ground
  double contact_ticks = 0;  // the same until they all touch (the contact flag)
  double cpu_s = 0;
};

struct Stand {
  double sag_m = 0, jitter_m = 0, slip_m = 0;
};

struct RateResult {
  double rate_hz = 0;
  Walk forward, sideways, turn;
  Stand stand;
  MissionMetrics demo;  // missions/demo.txt from rest: stand up, walk, the body poses, sit
};

sweep::MissionSetup Setup(double rate_hz, const std::string& script,
                          const std::string& source = "rate study") {
  sweep::MissionSetup s;
  s.robot = LoadRobotDescription(DefaultConfigPath());
  s.sim = sim::LoadSimConfig(sim::DefaultSimConfigPath());
  s.sim.physics_rate_hz = rate_hz;
  s.controller = gait::ControllerConfig::FromDescription(s.robot);
  s.script = teleop::ParseCommandScript(script, source);
  return s;
}

// 20 s of walking with a steady command from standing, then 1 s to land.
Walk RunWalk(double rate_hz, const std::string& command) {
  const std::string script = "0 neutral\n0.2 " + command + "\n20.2 neutral\n21.2 end\n";
  Walk w;
  // A swing's feet usually touch at the first tick of the next swing (the controller ends a
  // swing when its feet are measured within 1 mm), so each swing stays pending until its
  // lifted feet are all on the ground.
  struct Pending {
    int64_t start_tick;
    std::array<bool, kNumLegs> lifted;
    bool on_ground = false, touching = false;
  };
  std::vector<Pending> pending;
  double foot_radius_m = 0;
  int64_t landed_sum = 0, landings = 0, touched_sum = 0, touches = 0;
  const double c0 = CpuSeconds();
  sweep::MissionSetup setup = Setup(rate_hz, script);
  foot_radius_m = setup.robot.foot_radius_m;
  w.m = sweep::RunMission(setup, [&](const sweep::TickView& v) {
    const gait_status_t& st = v.status;
    if (st.walking && st.k == 0) {
      Pending p{v.tick, {}};
      for (int leg = 0; leg < kNumLegs; ++leg) p.lifted[leg] = st.lifted[leg];
      pending.push_back(p);
    }
    const sim::Truth& t = v.sim.observation().truth;
    for (Pending& p : pending) {
      if (p.start_tick == v.tick) continue;  // the swing's own lift-off tick
      bool down = true, touch = true;
      for (int leg = 0; leg < kNumLegs; ++leg) {
        if (!p.lifted[leg]) continue;
        touch &= t.foot_contact[leg];
        // On the ground as walking_test counts it: touching, or within 1 mm.
        down &= t.foot_contact[leg] || t.foot_position[leg].z() - foot_radius_m <= 1e-3;
      }
      if (down && !p.on_ground) landed_sum += v.tick - p.start_tick, ++landings, p.on_ground = true;
      if (touch && !p.touching) touched_sum += v.tick - p.start_tick, ++touches, p.touching = true;
    }
    std::erase_if(pending, [](const Pending& p) { return p.on_ground && p.touching; });
  });
  w.cpu_s = CpuSeconds() - c0;
  w.per_cycle_m = w.m.swings > 0 ? w.m.distance_m / (static_cast<double>(w.m.swings) / 3.0) : 0;
  w.landing_ticks = landings > 0 ? static_cast<double>(landed_sum) / landings : NAN;
  w.contact_ticks = touches > 0 ? static_cast<double>(touched_sum) / touches : NAN;
  return w;
}

// 10 s standing in the home pose, holding it.
Stand RunStand(double rate_hz) {
  sweep::MissionSetup s = Setup(rate_hz, "0 neutral\n10 end\n");
  const double h0 = sim::StandingHeight(s.robot, UniformPose(s.robot.home_rad));
  double sum = 0, sum2 = 0, last = h0;
  int n = 0;
  const MissionMetrics m = sweep::RunMission(s, [&](const sweep::TickView& v) {
    last = v.sim.observation().truth.body.position.z();
    if (v.sim.time_s() > 5.0) {
      sum += last;
      sum2 += last * last;
      ++n;
    }
  });
  const double mean = sum / n;
  return {h0 - last, std::sqrt(std::max(0.0, sum2 / n - mean * mean)), m.foot_slip_m};
}

// Heading change per walking swing: how many swings fit in 20 s depends on the touch-down
// waits, which the timing check compares on its own.
double TurnPerSwing(const Walk& w) {
  return w.m.swings > 0 ? w.m.heading_change_rad / static_cast<double>(w.m.swings) : 0;
}

// The demo mission from rest: its body poses (Figs. 5-7) keep all six feet down.
MissionMetrics RunDemo(double rate_hz) {
  const std::string path = std::string(HEXAPOD_SOURCE_DIR) + "/missions/demo.txt";
  sweep::MissionSetup s = Setup(rate_hz, ReadConfigFile(path, "command script"), path);
  s.start = sim::StartPose::kRest;
  return sweep::RunMission(s);
}

struct Check {
  const char* name;
  bool ok;
};

// Tolerances: a fifth of what the tests allow (sim_ode/test/walking_test.cpp,
// simulator_test.cpp), so that the rate uses at most a fifth of each test's margin; the
// gait's timing, which no test bounds, within half a control tick: the swing's feet on the
// ground (walking_test's rule) and the controller's touch-down waits. The contact flag's
// onset is printed beside it, not checked (sim_ode/README.md, "Physics rate").
std::vector<Check> Compare(const RateResult& r, const RateResult& ref) {
  auto rel = [](double a, double b) { return std::abs(a - b) / std::abs(b); };
  const Walk &f = r.forward, &fr = ref.forward;
  auto waits = [](const Walk& w) {
    return static_cast<double>(w.m.touchdown_wait_ticks) / static_cast<double>(w.m.swings);
  };
  return {
      {"distance/cycle within 3%",
       rel(f.per_cycle_m, fr.per_cycle_m) <= 0.03 &&
           rel(r.sideways.per_cycle_m, ref.sideways.per_cycle_m) <= 0.03},
      {"heading within 0.02 rad",
       std::abs(f.m.heading_change_rad - fr.m.heading_change_rad) <= 0.02},
      {"turn within 3%", rel(TurnPerSwing(r.turn), TurnPerSwing(ref.turn)) <= 0.03},
      {"tilt within 0.01 rad", std::abs(f.m.max_tilt_rad - fr.m.max_tilt_rad) <= 0.01},
      {"exactly the lifted pair",
       f.m.not_lifted_pair_ticks == fr.m.not_lifted_pair_ticks &&
           r.sideways.m.not_lifted_pair_ticks == ref.sideways.m.not_lifted_pair_ticks &&
           f.m.link_contact_steps == 0 && r.sideways.m.link_contact_steps == 0},
      {"slip within 1 mm", std::abs(f.m.foot_slip_m - fr.m.foot_slip_m) <= 1e-3},
      {"touch-down within 0.5 tick", std::abs(f.landing_ticks - fr.landing_ticks) <= 0.5 &&
                                         std::abs(waits(f) - waits(fr)) <= 0.5},
      {"sag within 0.2 mm", std::abs(r.stand.sag_m - ref.stand.sag_m) <= 0.2e-3},
      {"jitter within 0.2 mm", r.stand.jitter_m <= 0.2e-3},
      {"body poses on six feet", r.demo.standing_foot_up_ticks == ref.demo.standing_foot_up_ticks},
  };
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> rates;
  for (int i = 1; i < argc; ++i) rates.push_back(std::atof(argv[i]));
  if (rates.empty()) rates = {2000, 1000, 500, 250, 200, 100};
  std::vector<RateResult> results;
  for (double rate : rates) {
    RateResult r;
    r.rate_hz = rate;
    r.forward = RunWalk(rate, "walk vx=0.04");
    r.sideways = RunWalk(rate, "walk vy=0.04");
    r.turn = RunWalk(rate, "turn rate=0.3");
    r.stand = RunStand(rate);
    r.demo = RunDemo(rate);
    results.push_back(r);
    std::fprintf(stderr, "sim_rate_study: %.0f Hz done (%.1f s CPU for the forward walk)\n", rate,
                 r.forward.cpu_s);
  }
  const RateResult& ref = results.front();
  std::printf(
      "| physics | RTF (CPU) | fwd mm/cycle | side mm/cycle | heading mrad | turn mrad/swing | max "
      "tilt "
      "mrad | not exactly lifted | slip mm | landing tick | contact tick | waits/swing | sag mm | "
      "jitter um | "
      "demo: foot up while standing | meets every tolerance |\n");
  std::printf(
      "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: "
      "| ---: | ---: | --- |\n");
  double chosen = ref.rate_hz;
  for (const RateResult& r : results) {
    std::string verdict = &r == &ref ? "reference" : "yes";
    bool all = true;
    if (&r != &ref) {
      std::string failed;
      for (const Check& c : Compare(r, ref))
        if (!c.ok) failed += std::string(failed.empty() ? "" : "; ") + c.name;
      if (!failed.empty()) verdict = "no: " + failed, all = false;
    }
    if (all && r.rate_hz < chosen) chosen = r.rate_hz;
    const Walk& f = r.forward;
    std::printf(
        "| %.0f Hz | %.1f | %.2f | %.2f | %+.1f | %+.2f | %.2f | %lld + %lld | %.3f | %.2f | %.2f "
        "| %.2f "
        "| %.3f | %.2f | %lld | %s |\n",
        r.rate_hz, f.m.duration_s / f.cpu_s, 1e3 * f.per_cycle_m, 1e3 * r.sideways.per_cycle_m,
        1e3 * f.m.heading_change_rad, 1e3 * TurnPerSwing(r.turn), 1e3 * f.m.max_tilt_rad,
        static_cast<long long>(f.m.not_lifted_pair_ticks),
        static_cast<long long>(r.sideways.m.not_lifted_pair_ticks), 1e3 * f.m.foot_slip_m,
        f.landing_ticks, f.contact_ticks,
        static_cast<double>(f.m.touchdown_wait_ticks) / f.m.swings, 1e3 * r.stand.sag_m,
        1e6 * r.stand.jitter_m, static_cast<long long>(r.demo.standing_foot_up_ticks),
        verdict.c_str());
  }
  std::printf("\nlowest rate within every tolerance of the %.0f Hz reference: %.0f Hz\n",
              ref.rate_hz, chosen);
  return 0;
}
