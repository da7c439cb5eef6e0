// What hexapod-sweep does (sweep_run.h).
#include "sweep/sweep_run.h"

#include <cstdio>
#include <filesystem>

#include "robot_model/toml_reader.h"
#include "sweep/grid.h"
#include "sweep/local_run.h"
#include "sweep/slurm_script.h"
#include "sweep/sweep_dir.h"
#include "sweep/sweep_error.h"

namespace hexapod::sweep {
namespace {
namespace fs = std::filesystem;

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
  for (size_t i = 0; i < c.missing.size() && i < 20; ++i) {
    list += ' ';  // not " " + ...: GCC 12 warns falsely (-Wrestrict) on that
    list += std::to_string(c.missing[i]);
  }
  std::fprintf(stderr, "hexapod-sweep: %zu points missing:%s%s\n", c.missing.size(), list.c_str(),
               c.missing.size() > 20 ? " ..." : "");
  return 3;
}

}  // namespace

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

}  // namespace hexapod::sweep
