#include "terrain/terrain.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "robot_model/toml_reader.h"

namespace hexapod {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr int64_t kMaxVertices = 1'000'000;  // a 50 m x 50 m patch of 5 cm cells
// One ODE geom each, every robot geom tested against each one's bounds every step.
constexpr size_t kMaxBoxes = 10'000;
constexpr int64_t kMaxBoxCells = 100'000;

// [a, b] with a < b, both within +-limit.
std::array<double, 2> ReadRange(TomlReader& r, std::string_view key, double limit) {
  const std::array<double, 2> v = r.Numbers<2>(key);
  if (!(v[0] < v[1]) || std::abs(v[0]) > limit || std::abs(v[1]) > limit)
    r.Fail(key, "must be [a, b] with a < b within +-" + FormatConfigNumber(limit) + ", got [" +
                    FormatConfigNumber(v[0]) + ", " + FormatConfigNumber(v[1]) + "]");
  return v;
}

// Vertices along a range of rough ground, at least 3 (one free vertex between the borders).
int Vertices(const std::array<double, 2>& range, double cell) {
  return static_cast<int>(std::lround((range[1] - range[0]) / cell)) + 1;
}

}  // namespace

double Heightfield::SurfaceAt(double x, double y) const {
  const double u = std::clamp((x - x0) / cell, 0.0, static_cast<double>(nx - 1));
  const double v = std::clamp((y - y0) / cell, 0.0, static_cast<double>(ny - 1));
  const int i = std::min(static_cast<int>(u), nx - 2);
  const int j = std::min(static_cast<int>(v), ny - 2);
  const double fx = u - i, fy = v - j;
  const double h00 = At(i, j), h10 = At(i + 1, j), h01 = At(i, j + 1), h11 = At(i + 1, j + 1);
  if (fx >= fy) return h00 + fx * (h10 - h00) + fy * (h11 - h10);
  return h00 + fy * (h01 - h00) + fx * (h11 - h01);
}

double Heightfield::CellHeight(int i, int j) const {
  return (At(i, j) + At(i + 1, j) + At(i, j + 1) + At(i + 1, j + 1)) / 4;
}

Heightfield GenerateRoughGround(const RoughSpec& spec) {
  Heightfield h;
  h.x0 = spec.x_range[0];
  h.y0 = spec.y_range[0];
  h.cell = spec.cell_m;
  h.nx = Vertices(spec.x_range, spec.cell_m);
  h.ny = Vertices(spec.y_range, spec.cell_m);
  h.height.assign(static_cast<size_t>(h.nx) * h.ny, 0.0);
  std::mt19937_64 bits(spec.seed);
  for (int j = 0; j < h.ny; ++j) {
    for (int i = 0; i < h.nx; ++i) {
      // The top 53 bits as a double in [0, 1), then [-1, 1): exact, no library mapping.
      const double unit = static_cast<double>(bits() >> 11) * 0x1.0p-53;
      const bool border = i == 0 || j == 0 || i == h.nx - 1 || j == h.ny - 1;
      h.height[static_cast<size_t>(j) * h.nx + i] =
          border ? 0.0 : spec.amplitude_m * (2 * unit - 1);
    }
  }
  return h;
}

Terrain ParseTerrain(std::string_view toml_text, std::string_view source) {
  const TomlDocument doc = TomlDocument::Parse(toml_text, source);
  TomlReader root = doc.Root();
  Terrain t;
  std::vector<TomlReader> boxes = root.Tables("box");
  if (boxes.size() > kMaxBoxes)
    root.Fail("box", "at most " + std::to_string(kMaxBoxes) + " boxes, got " +
                         std::to_string(boxes.size()));
  for (TomlReader& r : boxes) {
    TerrainBox b;
    const auto c = r.Numbers<3>("center");
    b.center = Eigen::Vector3d(c[0], c[1], c[2]);
    if (b.center.cwiseAbs().maxCoeff() > 1000)
      r.Fail("center", "must lie within 1000 m of the origin");
    const auto s = r.PositiveNumbers<3>("size");
    b.size = Eigen::Vector3d(s[0], s[1], s[2]);
    if (b.size.maxCoeff() > 1000) r.Fail("size", "must be at most 1000 m along each axis");
    b.yaw_rad = r.InRangeOr("yaw_deg", -360, 360, 0) * kDeg;
    r.RejectUnknownKeys();
    t.boxes.push_back(b);
  }
  if (root.Has("slope")) {
    TomlReader r = root.Table("slope");
    TerrainSlope s;
    s.pitch_rad = r.InRangeOr("pitch_deg", -45, 45, 0) * kDeg;
    s.roll_rad = r.InRangeOr("roll_deg", -45, 45, 0) * kDeg;
    r.RejectUnknownKeys();
    t.slope = s;
  }
  if (root.Has("rough")) {
    TomlReader r = root.Table("rough");
    if (t.slope) root.Fail("rough", "cannot be combined with [slope] (rough ground lies on z = 0)");
    RoughSpec s;
    s.amplitude_m = r.InRange("amplitude", 0, 0.5);
    s.cell_m = r.InRange("cell", 0.005, 10);
    s.seed = static_cast<uint64_t>(r.IntOr("seed", 0, INT64_MAX, static_cast<int64_t>(s.seed)));
    s.x_range = ReadRange(r, "x_range", 1000);
    if (r.Has("y_range")) s.y_range = ReadRange(r, "y_range", 1000);
    // In the order of enum RoughShape.
    static constexpr std::array<std::string_view, 3> kShapes = {"boxes", "mesh", "heightfield"};
    s.shape = static_cast<RoughShape>(r.ChoiceOr("shape", kShapes, static_cast<size_t>(s.shape)));
    const int64_t nx = Vertices(s.x_range, s.cell_m), ny = Vertices(s.y_range, s.cell_m);
    if (nx < 3 || ny < 3)
      r.Fail("cell", "must leave at least 2 cells along x_range and y_range, got " +
                         FormatConfigNumber(s.cell_m));
    if (nx * ny > kMaxVertices)
      r.Fail("cell", "gives " + std::to_string(nx * ny) + " vertices, more than " +
                         std::to_string(kMaxVertices) + ", got " + FormatConfigNumber(s.cell_m));
    if (s.shape == RoughShape::kBoxes && (nx - 1) * (ny - 1) > kMaxBoxCells)
      r.Fail("shape", "\"boxes\" makes one box per cell: at most " + std::to_string(kMaxBoxCells) +
                          " cells, got " + std::to_string((nx - 1) * (ny - 1)) + " (use \"mesh\")");
    r.RejectUnknownKeys();
    t.rough = s;
    t.rough_ground = GenerateRoughGround(s);
  }
  root.RejectUnknownKeys();
  return t;
}

Terrain LoadTerrain(const std::string& path) {
  return ParseTerrain(ReadConfigFile(path, "terrain file"), path);
}

std::string_view RoughShapeName(RoughShape shape) {
  switch (shape) {
    case RoughShape::kBoxes:
      return "boxes";
    case RoughShape::kMesh:
      return "mesh";
    case RoughShape::kHeightfield:
      return "heightfield";
  }
  return "?";
}

std::string TerrainText(const Terrain& terrain) {
  std::vector<std::string> parts;
  const auto num = [](double v) { return FormatConfigNumber(v); };
  if (!terrain.boxes.empty())
    parts.push_back(std::to_string(terrain.boxes.size()) +
                    (terrain.boxes.size() == 1 ? " box" : " boxes"));
  if (terrain.slope)
    parts.push_back("slope pitch " + num(terrain.slope->pitch_rad / kDeg) + " deg roll " +
                    num(terrain.slope->roll_rad / kDeg) + " deg");
  if (terrain.rough) {
    const RoughSpec& r = *terrain.rough;
    parts.push_back("rough +-" + num(r.amplitude_m) + " m in " + num(r.cell_m) +
                    " m cells over x [" + num(r.x_range[0]) + ", " + num(r.x_range[1]) + "] y [" +
                    num(r.y_range[0]) + ", " + num(r.y_range[1]) + "] m (" +
                    std::string(RoughShapeName(r.shape)) + ", seed " + std::to_string(r.seed) +
                    ")");
  }
  if (parts.empty()) return "flat";
  std::string out = parts[0];
  for (size_t i = 1; i < parts.size(); ++i) out += ", " + parts[i];
  return out;
}

double BaseHeight(const Terrain& terrain, double x, double y) {
  if (terrain.slope)
    return x * std::tan(terrain.slope->pitch_rad) + y * std::tan(terrain.slope->roll_rad);
  if (terrain.rough && terrain.rough_ground.Contains(x, y))
    return terrain.rough_ground.SurfaceAt(x, y);
  return 0;
}

double TerrainHeight(const Terrain& terrain, double x, double y) {
  double h = BaseHeight(terrain, x, y);
  for (const TerrainBox& b : terrain.boxes) {
    // The point in the box's frame (yaw only).
    const double dx = x - b.center.x(), dy = y - b.center.y();
    const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
    const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
    if (std::abs(lx) <= b.size.x() / 2 && std::abs(ly) <= b.size.y() / 2)
      h = std::max(h, b.center.z() + b.size.z() / 2);
  }
  return h;
}

Eigen::Vector3d BaseNormal(const Terrain& terrain) {
  if (!terrain.slope) return Eigen::Vector3d::UnitZ();
  return Eigen::Vector3d(-std::tan(terrain.slope->pitch_rad), -std::tan(terrain.slope->roll_rad), 1)
      .normalized();
}

}  // namespace hexapod
