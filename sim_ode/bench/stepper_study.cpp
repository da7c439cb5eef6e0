// Prints the figures behind the stepper choice in sim_ode/README.md: for each stepper and
// parameter set, the robot stands in its home pose (no command: the servos hold the start
// pose) for a given sim time, and we report
//   us/step   CPU time per physics step (collision + ODE step + servos + sensors)
//   rtf_cpu   real-time factor from CPU time (what one free core gives)
//   rtf_wall  real-time factor from wall time (lower when the machine is shared)
//   sag_mm    start height - final height of the body centre
//   range_mm  max - min body height over the run
//   jitter_um standard deviation of the body height over the second half (should be ~0)
//   slip_mm   largest horizontal drift of a foot from where it started
//   fz_std_N  standard deviation of the summed vertical foot force over the second half
//
//   build/bin/sim_stepper_study [seconds]      (default 10 s of sim time per variant)

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <initializer_list>
#include <string>
#include <vector>

#include "robot_model/description.h"
#include "sim_ode/simulator.h"

using hexapod::kNumLegs;
using hexapod::sim::SimConfig;
using hexapod::sim::Simulator;
using hexapod::sim::Stepper;

namespace {

struct Variant {
  std::string name;
  SimConfig config;
};

// CPU time of this thread: the figure that does not depend on what else the machine runs.
double CpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void Run(const hexapod::RobotDescription& robot, const Variant& v, double seconds) {
  Simulator sim(robot, v.config);
  const double h0 = sim.observation().truth.body.position.z();
  std::array<Eigen::Vector3d, kNumLegs> foot0;
  for (int leg = 0; leg < kNumLegs; ++leg) foot0[leg] = sim.observation().truth.foot_position[leg];
  const int64_t ticks = std::llround(seconds / sim.period_s());
  double hmin = h0, hmax = h0, slip = 0;
  double sum = 0, sum2 = 0, fsum = 0, fsum2 = 0;
  int n = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = CpuSeconds();
  for (int64_t k = 0; k < ticks; ++k) {
    sim.StepPeriod();
    const auto& t = sim.observation().truth;
    const double h = t.body.position.z();
    hmin = std::min(hmin, h);
    hmax = std::max(hmax, h);
    for (int leg = 0; leg < kNumLegs; ++leg)
      slip = std::max(slip, (t.foot_position[leg] - foot0[leg]).head<2>().norm());
    if (k >= ticks / 2) {
      double fz = 0;
      for (int leg = 0; leg < kNumLegs; ++leg) fz += t.foot_force[leg].z();
      sum += h;
      sum2 += h * h;
      fsum += fz;
      fsum2 += fz * fz;
      ++n;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = CpuSeconds() - c0;
  const double steps = static_cast<double>(sim.statistics().physics_steps);
  const double mean = sum / n, fmean = fsum / n;
  const double jitter = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  const double fz_std = std::sqrt(std::max(0.0, fsum2 / n - fmean * fmean));
  const double hfinal = sim.observation().truth.body.position.z();
  std::printf("%-34s %8.2f %7.1f %7.1f %8.3f %8.3f %9.3f %8.3f %8.4f\n", v.name.c_str(),
              1e6 * cpu / steps, sim.statistics().sim_time_s / cpu,
              sim.statistics().sim_time_s / wall, 1e3 * (h0 - hfinal), 1e3 * (hmax - hmin),
              1e6 * jitter, 1e3 * slip, fz_std);
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
  const hexapod::RobotDescription robot =
      hexapod::LoadRobotDescription(hexapod::DefaultConfigPath());
  std::vector<Variant> variants;
  auto add = [&](std::string name, auto edit) {
    SimConfig c;
    c.physics_rate_hz = 1000;  // the variants' base rate, whatever the default
    edit(c);
    variants.push_back({std::move(name), c});
  };
  // QuickStep over every combination of rate, iterations, global CFM and ERP.
  auto quick_sweep = [&](std::initializer_list<double> rates, std::initializer_list<int> its,
                         std::initializer_list<double> cfms, std::initializer_list<double> erps) {
    for (double rate : rates)
      for (int it : its)
        for (double cfm : cfms)
          for (double erp : erps) {
            char name[64];
            std::snprintf(name, sizeof name, "quick %4.0fHz it=%d cfm=%.0e erp=%.1f", rate, it, cfm,
                          erp);
            add(name, [=](SimConfig& c) {
              c.stepper = Stepper::kQuickStep;
              c.physics_rate_hz = rate;
              c.quickstep_iterations = it;
              c.cfm = cfm;
              c.erp = erp;
            });
          }
  };
  const char* sweep = std::getenv("SWEEP");
  if (sweep && std::string(sweep) == "cfm") {
    // QuickStep at 1 kHz with few iterations: does softening the constraints (global CFM,
    // joints and servo motors) buy convergence? ODE's header suggests "Increase CFM".
    quick_sweep({1000.0}, {5, 8, 10, 15}, {1e-9, 1e-5, 1e-4, 1e-3}, {0.2, 0.5});
  } else if (sweep) {
    quick_sweep({250.0, 500.0, 1000.0}, {10, 20, 30}, {SimConfig{}.cfm}, {0.2, 0.8});
    for (double rate : {100.0, 250.0}) {
      char name[64];
      std::snprintf(name, sizeof name, "step %4.0fHz", rate);
      add(name, [=](SimConfig& c) { c.physics_rate_hz = rate; });
    }
  } else {
    // dWorldStep: physics rate.
    for (double rate : {1000.0, 500.0, 250.0, 100.0, 50.0}) {
      char name[64];
      std::snprintf(name, sizeof name, "step %4.0fHz", rate);
      add(name, [=](SimConfig& c) { c.physics_rate_hz = rate; });
    }
    // dWorldStep 1 kHz: contact softness (stiffness N/m, damping N s/m) and joint CFM.
    for (auto [k, d] : {std::pair{5e3, 200.0}, std::pair{1e5, 1000.0}, std::pair{1e9, 0.0}}) {
      char name[64];
      std::snprintf(name, sizeof name, "step 1000Hz contact k=%.0e d=%.0f", k, d);
      add(name, [=](SimConfig& c) {
        c.contact_stiffness = k;
        c.contact_damping = d;
      });
    }
    add("step 1000Hz cfm=1e-5", [](SimConfig& c) { c.cfm = 1e-5; });
    add("step 1000Hz max_contacts=1", [](SimConfig& c) { c.max_contacts = 1; });
    // dWorldQuickStep: iterations, rate, ERP.
    for (int it : {10, 20, 50, 100}) {
      add("quick 1000Hz it=" + std::to_string(it), [it](SimConfig& c) {
        c.stepper = Stepper::kQuickStep;
        c.quickstep_iterations = it;
      });
    }
    add("quick 1000Hz it=20 erp=0.8", [](SimConfig& c) {
      c.stepper = Stepper::kQuickStep;
      c.quickstep_iterations = 20;
      c.erp = 0.8;
    });
    add("quick  500Hz it=20", [](SimConfig& c) {
      c.stepper = Stepper::kQuickStep;
      c.quickstep_iterations = 20;
      c.physics_rate_hz = 500;
    });
  }
  std::printf("%-34s %8s %7s %7s %8s %8s %9s %8s %8s\n", "variant", "us/step", "rtf_cpu",
              "rtf_wall", "sag_mm", "range_mm", "jitter_um", "slip_mm", "fz_std_N");
  for (const Variant& v : variants) Run(robot, v, seconds);
  return 0;
}
