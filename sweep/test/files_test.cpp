// Tests sweep/sweep_plan.cpp, point_result.cpp, results_csv.cpp, heatmap.cpp,
// slurm_script.cpp and sweep_dir.cpp: what a sweep writes reads back exactly, a rerun of the
// same plan finds its points and another plan's are never taken, and the CSV, heatmap and
// job script say what they should.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "robot_model/toml_reader.h"
#include "sim_ode/sim_config.h"
#include "sweep/grid.h"
#include "sweep/heatmap.h"
#include "sweep/results_csv.h"
#include "sweep/slurm_script.h"
#include "sweep/sweep_dir.h"
#include "sweep/sweep_error.h"

namespace hexapod::sweep {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

SweepPlan Plan() {
  SweepPlan p;
  p.script_source = "walk.txt";
  p.script_text = "0 neutral\n0.2 walk vx=0.04\n1.2 end\n";
  p.configs = {ReadConfigFile(DefaultConfigPath(), "robot"), "tigerbug.toml",
               ReadConfigFile(sim::DefaultSimConfigPath(), "sim"), "sim.toml"};
  p.axes = {{"gait.stride", {"0.02", "0.04"}}, {"gait.name", {"\"pair\"", "\"a,b\""}}};
  return p;
}

PointResult Result(size_t index, double distance) {
  PointResult r;
  r.index = index;
  r.settings = PointSettings(Plan().axes, index);
  for (const std::string& name : MetricNames())
    r.metrics.emplace_back(name, name == "distance_m" || name == "speed_m_s" ? distance : 0.125);
  return r;
}

std::string TempDir() {
  const fs::path d =
      fs::temp_directory_path() / ("sweep_files_test_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(d);
  return d.string();
}

TEST(PlanTest, JsonReadsBackTheSamePlan) {
  const SweepPlan p = Plan();
  const SweepPlan q = ParsePlanJson(PlanJson(p), "sweep.json");
  EXPECT_EQ(PlanJson(q), PlanJson(p));
  EXPECT_EQ(PlanFingerprint(q), PlanFingerprint(p));
  SweepPlan other = p;
  other.duration_s = 5;
  EXPECT_NE(PlanFingerprint(other), PlanFingerprint(p));
  EXPECT_THROW(ParsePlanJson("{}", "x.json"), SweepError);
  EXPECT_THROW(ParsePlanJson("not json", "x.json"), SweepError);
}

TEST(PlanTest, CheckFindsABadValueBeforeAnythingRuns) {
  SweepPlan p = Plan();
  p.axes = {{"gait.stride", {"0.02", "-1"}}, {"gait.k_max", {"10", "12"}}};
  try {
    CheckPlan(p);
    FAIL() << "a negative stride was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("gait.stride"));
  }
  p.axes = {{"gait.stride", {"0.02"}}};
  p.script_text = "0 walk vx=\n";
  EXPECT_THROW(CheckPlan(p), SweepError);
}

TEST(PointResultTest, ReadsBackExactlyAndOnlyForItsPlanAndIndex) {
  PointResult r = Result(3, 0.1 + 0.2);
  r.metrics[1].second = NAN;
  const std::string text = PointResultJson(r, "00000000000000aa");
  const auto back = ParsePointResult(text, "00000000000000aa", 3);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->settings, r.settings);
  EXPECT_EQ(back->metrics[0].second, 0.1 + 0.2);  // bit for bit
  EXPECT_TRUE(std::isnan(back->metrics[1].second));
  EXPECT_FALSE(ParsePointResult(text, "00000000000000bb", 3));  // another plan
  EXPECT_FALSE(ParsePointResult(text, "00000000000000aa", 2));  // another point
  EXPECT_FALSE(ParsePointResult(text.substr(0, text.size() / 2), "00000000000000aa", 3));
}

TEST(ResultsCsvTest, HeaderRowsAndQuoting) {
  const std::string csv = ResultsCsv(Plan().axes, {Result(0, 1.5), Result(3, 0.25)});
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_THAT(header, ::testing::StartsWith("point,gait.stride,gait.name,distance_m,"));
  EXPECT_THAT(header, HasSubstr(",max_tilt_rad,"));
  EXPECT_THAT(csv, HasSubstr("\n0,0.02,pair,1.5,0.125,"));
  EXPECT_THAT(csv, HasSubstr("\n3,0.04,\"a,b\",0.25,"));
  EXPECT_EQ(csv, ResultsCsv(Plan().axes, {Result(0, 1.5), Result(3, 0.25)}));
  EXPECT_EQ(FormatMetric(NAN), "nan");
  EXPECT_EQ(FormatMetric(1.0 / 3), "0.333333333");
}

TEST(HeatmapTest, OnlyForTwoAxesWithMissingPointsLeftBlank) {
  EXPECT_TRUE(HeatmapFiles({{"a.x", {"1", "2"}}}, {}).empty());
  EXPECT_TRUE(HeatmapFiles({{"a.x", {"1", "2"}}, {"b.y", {"1"}}}, {}).empty());
  const auto files = HeatmapFiles(Plan().axes, {Result(0, 1.5), Result(3, 0.25)});
  ASSERT_EQ(files.count("heatmap.gp"), 1u);
  const std::string& data = files.at("heatmap.dat");
  EXPECT_THAT(data, HasSubstr("\n0 0 1.5 "));  // the first panel: speed_m_s
  EXPECT_THAT(data, HasSubstr("\n1 1 0.25 "));
  EXPECT_THAT(data, HasSubstr("\n1 0 NaN "));  // point 2 (x 1, y 0) is missing
  const std::string& gp = files.at("heatmap.gp");
  EXPECT_THAT(gp, HasSubstr("set output 'heatmap.png'"));
  EXPECT_THAT(gp, HasSubstr("set xlabel 'gait.stride'"));
  EXPECT_THAT(gp, HasSubstr("(\"0.02\" 0, \"0.04\" 1)"));
  size_t panels = 0;
  for (size_t at = gp.find("plot 'heatmap.dat'"); at != std::string::npos;
       at = gp.find("plot 'heatmap.dat'", at + 1))
    ++panels;
  EXPECT_EQ(panels, HeatmapMetrics().size());
}

TEST(SlurmScriptTest, OneArrayTaskPerPoint) {
  const std::string s = SlurmScript({"/opt/hexapod/bin/hexapod-sweep", "/shared/s1", 25, 8});
  EXPECT_THAT(s, ::testing::StartsWith("#!/bin/sh\n"));
  EXPECT_THAT(s, HasSubstr("\n#SBATCH --array=0-24%8\n"));
  EXPECT_THAT(s, HasSubstr("\n#SBATCH --output=/shared/s1/logs/point-%a.out\n"));
  EXPECT_THAT(s, HasSubstr("\nexec '/opt/hexapod/bin/hexapod-sweep' --out '/shared/s1' --point "
                           "\"$SLURM_ARRAY_TASK_ID\"\n"));
  EXPECT_THAT(SlurmScript({"p", "/d", 3, 100}), HasSubstr("--array=0-2%3\n"));
  EXPECT_EQ(ShellQuote("it's"), "'it'\\''s'");
}

TEST(SweepDirTest, ARerunFindsItsPointsAndRefusesAnotherPlan) {
  const std::string dir = TempDir();
  const SweepPlan p = Plan();
  PrepareSweepDir(dir, p);
  PrepareSweepDir(dir, p);  // the same plan again: a rerun
  SweepPlan other = p;
  other.axes[0].values.push_back("0.06");
  EXPECT_THROW(PrepareSweepDir(dir, other), SweepError);
  EXPECT_EQ(PlanJson(ReadSweepPlan(dir)), PlanJson(p));

  WritePointResult(dir, p, Result(1, 2.0));
  WritePointResult(dir, p, Result(2, 3.0));
  const CollectedPoints c = CollectPoints(dir, p);
  ASSERT_EQ(c.results.size(), 2u);
  EXPECT_EQ(c.results[0].index, 1u);
  EXPECT_EQ(c.missing, (std::vector<size_t>{0, 3}));
  EXPECT_TRUE(ReadPointResult(dir, p, 2));
  EXPECT_FALSE(ReadPointResult(dir, p, 0));
  // A damaged result is no result: the point runs again.
  std::ofstream(fs::path(dir) / "points" / "000002.json") << "{\"format\":";
  EXPECT_FALSE(ReadPointResult(dir, p, 2));
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "points"))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  fs::remove_all(dir);
  EXPECT_THROW(ReadSweepPlan(dir), SweepError);
}

}  // namespace
}  // namespace hexapod::sweep
