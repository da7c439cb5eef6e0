#pragma once

// The ground the simulator's robot walks on, beyond the flat plane z = 0: boxes, a tilted
// plane and a patch of seeded rough ground, read from a TOML file (sim_ode/README.md,
// "Terrain"). Pure: the parser takes the text, the heights are plain arithmetic. The ODE
// geoms are built from it in sim_ode/terrain_geoms.h; the viewer draws the same description.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "robot_model/description.h"  // ConfigError

namespace hexapod {

/// A box resting anywhere in the world (it is not attached to anything and never moves).
struct TerrainBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // m, world
  Eigen::Vector3d size = Eigen::Vector3d::Ones();    // m, edge lengths along its own x, y, z
  double yaw_rad = 0;                                // about world +z, + counter-clockwise
};

/// The ground plane through the origin tilted to z = x tan(pitch) + y tan(roll): a positive
/// pitch rises towards +x, a positive roll towards +y.
struct TerrainSlope {
  double pitch_rad = 0;
  double roll_rad = 0;
};

enum class RoughShape { kBoxes, kMesh, kHeightfield };

/// A rectangle of random ground: heights drawn uniformly in [-amplitude, amplitude] at the
/// vertices of a square grid of `cell`, 0 on its border (it meets the flat ground there).
struct RoughSpec {
  double amplitude_m = 0.015;
  double cell_m = 0.05;
  uint64_t seed = 1;
  std::array<double, 2> x_range{0.3, 3.0};  // m, world
  std::array<double, 2> y_range{-1.0, 1.0};
  RoughShape shape = RoughShape::kMesh;  // triangle mesh, one box per cell, ODE heightfield
};

/// Vertex heights of a rough patch: vertex (i, j) is at x = x0 + i cell, y = y0 + j cell.
struct Heightfield {
  double x0 = 0, y0 = 0, cell = 1;
  int nx = 0, ny = 0;          // vertices along x and y (at least 3 each)
  std::vector<double> height;  // m, [j * nx + i]

  double At(int i, int j) const { return height[static_cast<size_t>(j) * nx + i]; }
  double x1() const { return x0 + (nx - 1) * cell; }
  double y1() const { return y0 + (ny - 1) * cell; }
  bool Contains(double x, double y) const { return x >= x0 && x <= x1() && y >= y0 && y <= y1(); }
  /// Height of the surface at (x, y) inside the patch: each cell is cut into two triangles
  /// along its diagonal from (i, j) to (i + 1, j + 1), as ODE's heightfield does.
  double SurfaceAt(double x, double y) const;
  /// Height of cell (i, j) when the patch is built from boxes: the mean of its four corners.
  double CellHeight(int i, int j) const;
};

struct Terrain {
  std::vector<TerrainBox> boxes;
  std::optional<TerrainSlope> slope;  // absent: the plane z = 0
  std::optional<RoughSpec> rough;
  Heightfield rough_ground;  // GenerateRoughGround(*rough); empty without [rough]
  bool flat() const { return boxes.empty() && !slope && !rough; }
};

/// Heights of the rough patch, a function of the spec alone (same on every platform): each
/// vertex draws 64 bits from std::mt19937_64(seed), row by row, mapped to [-1, 1) by hand.
Heightfield GenerateRoughGround(const RoughSpec& spec);

/// Parses a terrain file's text; `source` names it in errors. Unknown keys are errors.
/// Throws ConfigError "<source>: key '<key>': <what>, got <value>".
Terrain ParseTerrain(std::string_view toml_text, std::string_view source);

/// Reads and parses a terrain file. Throws ConfigError (also when it cannot be read).
Terrain LoadTerrain(const std::string& path);

/// "boxes", "mesh" or "heightfield", as in the file.
std::string_view RoughShapeName(RoughShape shape);

/// The terrain in a few words: "2 boxes, slope pitch 10 deg roll 0 deg, rough +-0.015 m in
/// 0.05 m cells over x [0.3, 3] y [-1, 1] m (mesh, seed 1)"; "flat" for none.
std::string TerrainText(const Terrain& terrain);

/// Height of the highest surface under (x, y): the base ground (plane, slope or rough patch)
/// or the top of a box whose footprint holds the point.
double TerrainHeight(const Terrain& terrain, double x, double y);

/// The base ground's height at (x, y) (no boxes): 0, the slope or the rough patch.
double BaseHeight(const Terrain& terrain, double x, double y);

/// Unit normal of the base plane (slope or z = 0), world.
Eigen::Vector3d BaseNormal(const Terrain& terrain);

}  // namespace hexapod
