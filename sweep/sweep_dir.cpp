// The files of a sweep directory (sweep/sweep_dir.h).
#include "sweep/sweep_dir.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "logger/gnuplot.h"
#include "sweep/grid.h"
#include "sweep/heatmap.h"
#include "sweep/results_csv.h"
#include "sweep/sweep_error.h"

namespace hexapod::sweep {
namespace fs = std::filesystem;
namespace {

std::optional<std::string> ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path PointPath(const std::string& dir, size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu.json", index);
  return fs::path(dir) / "points" / name;
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::string& text) {
  // The temporary name is unique per process: two tasks never share one.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw SweepError("cannot write " + tmp);
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw SweepError("cannot rename " + tmp + " to " + path);
  }
}

void PrepareSweepDir(const std::string& dir, const SweepPlan& plan) {
  const fs::path plan_path = fs::path(dir) / "sweep.json";
  const std::string text = PlanJson(plan);
  if (const auto existing = ReadFile(plan_path)) {
    if (*existing != text)
      throw SweepError(dir +
                       " holds another sweep (its sweep.json differs from this one's): "
                       "give another --out, or remove it");
  } else {
    std::error_code ec;
    fs::create_directories(fs::path(dir) / "points", ec);
    if (ec) throw SweepError("cannot create " + dir + ": " + ec.message());
    WriteFileAtomically(plan_path.string(), text);
  }
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "points", ec);
  if (ec) throw SweepError("cannot create " + (fs::path(dir) / "points").string());
}

SweepPlan ReadSweepPlan(const std::string& dir) {
  const fs::path plan_path = fs::path(dir) / "sweep.json";
  const auto text = ReadFile(plan_path);
  if (!text) throw SweepError(dir + " is no sweep directory (no sweep.json)");
  return ParsePlanJson(*text, plan_path.string());
}

std::optional<PointResult> ReadPointResult(const std::string& dir, const SweepPlan& plan,
                                           size_t index) {
  const auto text = ReadFile(PointPath(dir, index));
  if (!text) return std::nullopt;
  return ParsePointResult(*text, PlanFingerprint(plan), index);
}

void WritePointResult(const std::string& dir, const SweepPlan& plan, const PointResult& result) {
  WriteFileAtomically(PointPath(dir, result.index).string(),
                      PointResultJson(result, PlanFingerprint(plan)));
}

CollectedPoints CollectPoints(const std::string& dir, const SweepPlan& plan) {
  CollectedPoints c;
  const size_t n = PointCount(plan.axes);
  const std::string fingerprint = PlanFingerprint(plan);
  for (size_t i = 0; i < n; ++i) {
    const auto text = ReadFile(PointPath(dir, i));
    auto r = text ? ParsePointResult(*text, fingerprint, i) : std::nullopt;
    if (r) {
      c.results.push_back(std::move(*r));
    } else {
      c.missing.push_back(i);
    }
  }
  return c;
}

std::string WriteResults(const std::string& dir, const SweepPlan& plan,
                         const CollectedPoints& points) {
  WriteFileAtomically((fs::path(dir) / "results.csv").string(),
                      ResultsCsv(plan.axes, points.results));
  const auto files = HeatmapFiles(plan.axes, points.results);
  if (files.empty()) return "";
  try {
    const auto pngs = logger::RunGnuplot(files, dir);
    return pngs.empty() ? "" : pngs.front();
  } catch (const std::runtime_error& e) {
    throw SweepError(std::string("heatmap: ") + e.what());
  }
}

}  // namespace hexapod::sweep
