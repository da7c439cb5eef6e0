// hexapod-sweep: runs a grid of simulated missions (sweep/README.md). Parses and checks the
// flags; sweep_run.h does the rest.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "bus/flags.h"
#include "robot_model/toml_reader.h"
#include "sweep/sweep_error.h"
#include "sweep/sweep_run.h"

int main(int argc, char** argv) {
  using hexapod::bus::FiniteRange;
  hexapod::sweep::Options o;
  CLI::App app{
      "hexapod-sweep: runs a grid of simulated missions (simulator and gait controller in "
      "one process,\nno bus), one point per combination of the axes' values, and "
      "gathers the figures into DIR/results.csv."};
  app.add_option("--script", o.script,
                 "Command script every point plays (teleop/command_script.h)");
  app.add_option("--axis", o.axes,
                 "An axis: section.key=v1,v2,... (robot description keys, sim.* "
                 "simulator keys, controller.* controller settings); repeat for more")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--axis-file", o.axis_file,
                 "TOML file of axes: the config files' shape, an array "
                 "of values per swept key");
  app.add_option("--duration", o.duration_s, "Sim seconds per point (default: the script's end)")
      ->check(FiniteRange(0.0, 1e6));
  app.add_option("--jobs", o.jobs, "Points run at once (default: the number of cores)")
      ->check(FiniteRange(1, 1024))
      ->capture_default_str();
  app.add_option("--out", o.out, "The sweep directory: plan, one result per point, results.csv");
  app.add_option("--config", o.config, "Base robot description (TOML)")->capture_default_str();
  app.add_option("--sim-config", o.sim_config, "Base simulator config (TOML)")
      ->capture_default_str();
  app.add_option("--start", o.start, "Start pose: home (standing) or rest")
      ->check(CLI::IsMember({"home", "rest"}))
      ->capture_default_str();
  app.add_flag("--slurm", o.slurm,
               "Write DIR/sweep.sbatch (a Slurm job array, one task per point) "
               "and run nothing");
  app.add_option("--slurm-max-running", o.slurm_max_running, "Array tasks running at once (%M)")
      ->check(FiniteRange(1, 1e6))
      ->capture_default_str();
  app.add_option("--point", o.point,
                 "Run only point I of the sweep in --out (what a Slurm task does)")
      ->check(FiniteRange(0, 1e9));
  app.add_option("--collect", o.collect, "Gather DIR's point results into DIR/results.csv");
  if (auto code = hexapod::bus::ParseFlags(app, argc, argv)) return *code;
  const bool planning = !o.script.empty() || !o.axes.empty() || !o.axis_file.empty() || o.slurm;
  const char* misuse = nullptr;
  if (!o.collect.empty() && (planning || !o.out.empty() || o.point >= 0))
    misuse = "--collect DIR takes no other flag";
  else if (o.collect.empty() && o.out.empty())
    misuse = "--out DIR is required";
  else if (o.point >= 0 && planning)
    misuse = "--point runs a point of the plan in --out: no --script, --axis or --slurm";
  else if (o.collect.empty() && o.point < 0 && o.script.empty())
    misuse = "--script FILE is required";
  if (misuse) {
    std::fprintf(stderr, "hexapod-sweep: %s (see --help)\n", misuse);
    return 2;
  }
  try {
    return hexapod::sweep::Run(o);
  } catch (const hexapod::sweep::SweepError& e) {
    std::fprintf(stderr, "hexapod-sweep: %s\n", e.what());
    return 2;
  } catch (const hexapod::ConfigError& e) {
    std::fprintf(stderr, "hexapod-sweep: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hexapod-sweep: %s\n", e.what());
    return 1;
  }
}
