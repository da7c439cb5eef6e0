// hexapod-sweep: runs a grid of simulated missions (sweep/README.md). Parses the flags and
// wires the sweep library: plan, sweep directory, local run or Slurm script, collect.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "bus/flags.h"
#include "robot_model/toml_reader.h"
#include "sim_ode/sim_config.h"
#include "sweep/grid.h"
#include "sweep/local_run.h"
#include "sweep/slurm_script.h"
#include "sweep/sweep_dir.h"
#include "sweep/sweep_error.h"

namespace hexapod::sweep {
namespace {
namespace fs = std::filesystem;

struct Options {
  std::string script, axis_file, out, collect;
  std::vector<std::string> axes;
  std::string config = DefaultConfigPath();
  std::string sim_config = sim::DefaultSimConfigPath();
  std::string start = "home";
  double duration_s = 0;
  int jobs = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  bool slurm = false;
  int slurm_max_running = 32;
  int64_t point = -1;
};

SweepPlan MakePlan(const Options& o) {
  SweepPlan p;
  // Sources by file name only: the plan is the same whatever directory it was made from.
  p.script_source = fs::path(o.script).filename().string();
  p.script_text = ReadConfigFile(o.script, "command script");
  p.configs = {ReadConfigFile(o.config, "robot description"),
               fs::path(o.config).filename().string(), ReadConfigFile(o.sim_config, "sim config"),
               fs::path(o.sim_config).filename().string()};
  if (!o.axis_file.empty()) p.axes = LoadAxisFile(o.axis_file);
  for (const std::string& a : o.axes) p.axes.push_back(ParseAxisFlag(a));
  p.duration_s = o.duration_s;
  p.start = o.start;
  CheckPlan(p);
  return p;
}

int Collect(const std::string& dir) {
  const SweepPlan plan = ReadSweepPlan(dir);
  const CollectedPoints c = CollectPoints(dir, plan);
  const std::string heatmap = WriteResults(dir, plan, c);
  std::printf("hexapod-sweep: %zu of %zu points in %s/results.csv%s%s\n", c.results.size(),
              c.results.size() + c.missing.size(), dir.c_str(), heatmap.empty() ? "" : ", ",
              heatmap.c_str());
  if (c.missing.empty()) return 0;
  std::string list;
  for (size_t i = 0; i < c.missing.size() && i < 20; ++i)
    list += " " + std::to_string(c.missing[i]);
  std::fprintf(stderr, "hexapod-sweep: %zu points missing:%s%s\n", c.missing.size(), list.c_str(),
               c.missing.size() > 20 ? " ..." : "");
  return 3;
}

int Run(const Options& o) {
  if (!o.collect.empty()) return Collect(o.collect);
  if (o.point >= 0) {  // one point of the plan in --out: a Slurm task
    const SweepPlan plan = ReadSweepPlan(o.out);
    if (static_cast<size_t>(o.point) >= PointCount(plan.axes))
      throw SweepError("--point " + std::to_string(o.point) + ": the sweep has " +
                       std::to_string(PointCount(plan.axes)) + " points");
    const bool ran = RunPointInProcess(o.out, plan, static_cast<size_t>(o.point));
    std::printf("hexapod-sweep: point %lld %s\n", static_cast<long long>(o.point),
                ran ? "done" : "was done already");
    return 0;
  }
  const SweepPlan plan = MakePlan(o);
  PrepareSweepDir(o.out, plan);
  const size_t n = PointCount(plan.axes);
  if (o.slurm) {
    const std::string dir = fs::absolute(o.out).lexically_normal().string();
    if (dir.find_first_of(" \t\n") != std::string::npos)
      throw SweepError("--slurm: the sweep directory's path may not contain white space");
    fs::create_directories(fs::path(dir) / "logs");
    const std::string program = fs::read_symlink("/proc/self/exe").string();
    WriteFileAtomically(dir + "/sweep.sbatch",
                        SlurmScript({program, dir, n, static_cast<size_t>(o.slurm_max_running)}));
    std::printf(
        "hexapod-sweep: %s/sweep.sbatch: %zu array tasks; submit it with sbatch, then "
        "hexapod-sweep --collect %s\n",
        dir.c_str(), n, dir.c_str());
    return 0;
  }
  const LocalRunSummary s = RunMissingPoints(o.out, plan, o.jobs);
  const CollectedPoints c = CollectPoints(o.out, plan);
  const std::string heatmap = WriteResults(o.out, plan, c);
  std::printf(
      "hexapod-sweep: ran %zu points in %.1f s (%zu done before, %zu failed); %s/results.csv%s%s\n",
      s.ran, s.wall_s, s.already_done, s.failed, o.out.c_str(), heatmap.empty() ? "" : ", ",
      heatmap.c_str());
  if (s.interrupted) return 130;
  return s.failed > 0 || !c.missing.empty() ? 1 : 0;
}

}  // namespace
}  // namespace hexapod::sweep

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
