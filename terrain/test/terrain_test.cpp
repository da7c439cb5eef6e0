// Tests sim_ode/terrain.cpp: the terrain file (accepted, rejected with the file, key and
// value named), the rough ground's heights (from the seed alone, within the amplitude) and
// the height of the terrain under a point.

#include "terrain/terrain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

namespace hexapod {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::string ErrorOf(const std::string& text) {
  try {
    ParseTerrain(text, "course.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TerrainTest, EmptyFileIsTheFlatPlane) {
  const Terrain t = ParseTerrain("", "empty.toml");
  EXPECT_TRUE(t.flat());
  EXPECT_EQ(TerrainHeight(t, 0.3, -2.0), 0.0);
  EXPECT_EQ(BaseNormal(t), Eigen::Vector3d::UnitZ());
  EXPECT_EQ(TerrainText(t), "flat");
}

TEST(TerrainTest, ReadsBoxesSlopeAndRough) {
  const Terrain t = ParseTerrain(R"(
[[box]]
center = [0.4, 0, 0.015]
size = [0.2, 1.0, 0.03]

[[box]]
center = [1, 2, 0.5]
size = [1, 2, 1]
yaw_deg = 30

[slope]
pitch_deg = 10
roll_deg = -5
)",
                                 "boxes.toml");
  ASSERT_EQ(t.boxes.size(), 2u);
  EXPECT_EQ(t.boxes[0].center, Eigen::Vector3d(0.4, 0, 0.015));
  EXPECT_EQ(t.boxes[0].size, Eigen::Vector3d(0.2, 1.0, 0.03));
  EXPECT_EQ(t.boxes[0].yaw_rad, 0.0);
  EXPECT_DOUBLE_EQ(t.boxes[1].yaw_rad, 30 * kDeg);
  ASSERT_TRUE(t.slope);
  EXPECT_DOUBLE_EQ(t.slope->pitch_rad, 10 * kDeg);
  EXPECT_DOUBLE_EQ(t.slope->roll_rad, -5 * kDeg);
  EXPECT_FALSE(t.rough);
  EXPECT_FALSE(t.flat());
  EXPECT_EQ(TerrainText(t), "2 boxes, slope pitch 10 deg roll -5 deg");

  const Terrain r = ParseTerrain(R"(
[rough]
amplitude = 0.015
cell = 0.05
seed = 7
x_range = [0.3, 3.0]
y_range = [-1, 1]
shape = "boxes"
)",
                                 "rough.toml");
  ASSERT_TRUE(r.rough);
  EXPECT_EQ(r.rough->amplitude_m, 0.015);
  EXPECT_EQ(r.rough->cell_m, 0.05);
  EXPECT_EQ(r.rough->seed, 7u);
  EXPECT_EQ(r.rough->shape, RoughShape::kBoxes);
  EXPECT_EQ(r.rough_ground.nx, 55);  // 2.7 m / 5 cm + 1
  EXPECT_EQ(r.rough_ground.ny, 41);
  EXPECT_EQ(r.rough_ground.height.size(), 55u * 41u);
}

TEST(TerrainTest, RejectsUnknownKeysNamingFileAndKey) {
  EXPECT_EQ(ErrorOf("[ramp]\nangle = 3\n"), "course.toml: key 'ramp': unknown table");
  EXPECT_EQ(ErrorOf("wall = 1\n"), "course.toml: key 'wall': unknown key");
  EXPECT_EQ(ErrorOf("[[box]]\ncenter = [0, 0, 0]\nsize = [1, 1, 1]\ncolour = \"red\"\n"),
            "course.toml: key 'box[0].colour': unknown key");
  EXPECT_EQ(ErrorOf("[slope]\npitch = 10\n"), "course.toml: key 'slope.pitch': unknown key");
  EXPECT_EQ(ErrorOf("[rough]\namplitude = 0.01\ncell = 0.05\nx_range = [0, 1]\nsed = 3\n"),
            "course.toml: key 'rough.sed': unknown key");
}

TEST(TerrainTest, RejectsBadValuesNamingTheValue) {
  const std::string box = "[[box]]\ncenter = [0, 0, 0]\n";
  EXPECT_EQ(ErrorOf(box + "size = [0.1, -0.2, 0.1]\n"),
            "course.toml: key 'box[0].size': element 1 must be > 0, got -0.2");
  EXPECT_EQ(ErrorOf(box + "size = [0.1, 0, 0.1]\n"),
            "course.toml: key 'box[0].size': element 1 must be > 0, got 0");
  EXPECT_EQ(ErrorOf("[[box]]\ncenter = [0, nan, 0]\nsize = [1, 1, 1]\n"),
            "course.toml: key 'box[0].center': element 1 must be finite");
  EXPECT_EQ(ErrorOf(box), "course.toml: key 'box[0].size': missing");
  EXPECT_EQ(ErrorOf(box + "size = [1, 1]\n"),
            "course.toml: key 'box[0].size': must be an array of 3 numbers");
  EXPECT_EQ(ErrorOf(box + "size = [1, \"1\", 1]\n"),
            "course.toml: key 'box[0].size': element 1 must be a number");
  EXPECT_EQ(ErrorOf(box + "size = [1, 1, 1]\nyaw_deg = inf\n"),
            "course.toml: key 'box[0].yaw_deg': must be finite, got inf");
  EXPECT_EQ(ErrorOf("box = 3\n"), "course.toml: key 'box': must be an array of tables ([[box]])");
  EXPECT_EQ(ErrorOf("[box]\ncenter = [0, 0, 0]\n"),
            "course.toml: key 'box': must be an array of tables ([[box]])");
  EXPECT_EQ(ErrorOf("slope = 10\n"), "course.toml: key 'slope': must be a table");
  EXPECT_EQ(ErrorOf("[slope]\npitch_deg = nan\n"),
            "course.toml: key 'slope.pitch_deg': must be finite, got nan");
  EXPECT_EQ(ErrorOf("[slope]\npitch_deg = 60\n"),
            "course.toml: key 'slope.pitch_deg': must be in [-45, 45], got 60");
  EXPECT_EQ(ErrorOf("[slope]\nroll_deg = \"steep\"\n"),
            "course.toml: key 'slope.roll_deg': must be a number");

  const std::string rough = "[rough]\ncell = 0.05\nx_range = [0, 1]\n";
  EXPECT_EQ(ErrorOf(rough + "amplitude = -0.01\n"),
            "course.toml: key 'rough.amplitude': must be in [0, 0.5], got -0.01");
  EXPECT_EQ(ErrorOf(rough + "amplitude = \"1 cm\"\n"),
            "course.toml: key 'rough.amplitude': must be a number");
  EXPECT_EQ(ErrorOf(rough + "amplitude = 0.01\nseed = 1.5\n"),
            "course.toml: key 'rough.seed': must be an integer");
  EXPECT_EQ(ErrorOf(rough + "amplitude = 0.01\nseed = -1\n"),
            "course.toml: key 'rough.seed': must be in 0..9223372036854775807, got -1");
  EXPECT_EQ(ErrorOf(rough + "amplitude = 0.01\ny_range = [1, -1]\n"),
            "course.toml: key 'rough.y_range': must be [a, b] with a < b within +-1000, got [1, "
            "-1]");
  EXPECT_EQ(ErrorOf(rough + "amplitude = 0.01\nshape = \"cones\"\n"),
            "course.toml: key 'rough.shape': must be \"boxes\", \"mesh\" or \"heightfield\", got "
            "\"cones\"");
  EXPECT_EQ(ErrorOf("[rough]\namplitude = 0.01\ncell = 0.8\nx_range = [0, 1]\n"),
            "course.toml: key 'rough.cell': must leave at least 2 cells along x_range and "
            "y_range, got 0.8");
  EXPECT_EQ(ErrorOf("[rough]\namplitude = 0.01\ncell = 0.005\nx_range = [0, 100]\n"),
            "course.toml: key 'rough.cell': gives 8020401 vertices, more than 1000000, got 0.005");
  EXPECT_EQ(ErrorOf("[slope]\npitch_deg = 5\n" + rough + "amplitude = 0.01\n"),
            "course.toml: key 'rough': cannot be combined with [slope] (rough ground lies on z = "
            "0)");
  EXPECT_EQ(ErrorOf("[rough]\namplitude = 0.01\ncell = 0.01\nx_range = [0, 10]\nshape = "
                    "\"boxes\"\n"),
            "course.toml: key 'rough.shape': \"boxes\" makes one box per cell: at most 100000 "
            "cells, got 200000 (use \"mesh\")");
  std::string many;
  for (int i = 0; i < 10001; ++i) many += "[[box]]\ncenter = [0, 0, 0]\nsize = [1, 1, 1]\n";
  EXPECT_EQ(ErrorOf(many), "course.toml: key 'box': at most 10000 boxes, got 10001");
  EXPECT_NE(ErrorOf("[[box]\n"), "");  // a TOML syntax error
}

TEST(TerrainTest, LoadNamesAnUnreadableFile) {
  EXPECT_THROW(LoadTerrain("no/such/terrain.toml"), ConfigError);
  try {
    LoadTerrain("no/such/terrain.toml");
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "no/such/terrain.toml: cannot open the terrain file");
  }
}

TEST(TerrainTest, ShippedCoursesParse) {
  for (const char* name : {"step", "slope", "rough"}) {
    const std::string path =
        std::string(HEXAPOD_SOURCE_DIR) + "/missions/terrain/" + name + ".toml";
    EXPECT_FALSE(LoadTerrain(path).flat()) << path;
  }
}

RoughSpec Spec(uint64_t seed) {
  RoughSpec s;
  s.amplitude_m = 0.015;
  s.cell_m = 0.05;
  s.seed = seed;
  s.x_range = {0.3, 3.0};
  s.y_range = {-1.0, 1.0};
  return s;
}

TEST(TerrainTest, RoughGroundIsAFunctionOfTheSeed) {
  const Heightfield a = GenerateRoughGround(Spec(1));
  const Heightfield b = GenerateRoughGround(Spec(1));
  const Heightfield c = GenerateRoughGround(Spec(2));
  EXPECT_EQ(a.height, b.height);
  EXPECT_NE(a.height, c.height);
  // The first free vertex: the first 64 bits of std::mt19937_64(1) are drawn by vertex (0, 0),
  // vertex (1, 1) draws number nx + 2. std::mt19937_64 is specified bit for bit, and so is the
  // mapping: this value is the same with every standard library.
  std::mt19937_64 bits(1);
  for (int k = 0; k < a.nx + 1; ++k) bits();
  const double unit = static_cast<double>(bits() >> 11) * 0x1.0p-53;
  EXPECT_EQ(a.At(1, 1), 0.015 * (2 * unit - 1));
  EXPECT_EQ(a.At(1, 1), -0x1.3760e295b4319p-7);  // recorded; fails if the draw order changes
}

TEST(TerrainTest, RoughGroundStaysWithinTheAmplitudeAndMeetsTheFloorAtItsBorder) {
  const Heightfield h = GenerateRoughGround(Spec(3));
  ASSERT_EQ(h.nx, 55);
  ASSERT_EQ(h.ny, 41);
  double lo = 0, hi = 0;
  for (int j = 0; j < h.ny; ++j) {
    for (int i = 0; i < h.nx; ++i) {
      const double z = h.At(i, j);
      EXPECT_LE(std::abs(z), 0.015);
      if (i == 0 || j == 0 || i == h.nx - 1 || j == h.ny - 1) {
        EXPECT_EQ(z, 0.0) << i << "," << j;
      }
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
  }
  // Uniform over 2000 vertices: both ends are nearly reached.
  EXPECT_LT(lo, -0.0145);
  EXPECT_GT(hi, 0.0145);
  EXPECT_DOUBLE_EQ(h.x1(), 3.0);
  EXPECT_DOUBLE_EQ(h.y1(), 1.0);
}

TEST(TerrainTest, SurfaceIsTheTwoTrianglesOfEachCell) {
  Heightfield h;
  h.x0 = 1;
  h.y0 = 2;
  h.cell = 0.1;
  h.nx = h.ny = 3;
  h.height = {0, 0, 0, 0, 0.04, 0.0, 0, 0.0, 0};  // one bump in the middle
  EXPECT_NEAR(h.SurfaceAt(1.1, 2.1), 0.04, 1e-12);
  EXPECT_NEAR(h.SurfaceAt(1.05, 2.05), 0.02, 1e-12);  // on the diagonal (0,0)-(1,1)
  // Cell (0, 0), corners 0, 0, 0 and the bump at (1, 1): below the diagonal h = 0.04 fy.
  EXPECT_NEAR(h.SurfaceAt(1.08, 2.02), 0.008, 1e-12);
  EXPECT_NEAR(h.SurfaceAt(1.02, 2.08), 0.008, 1e-12);
  // Cell (1, 0): corners (1,0)=0, (2,0)=0, (1,1)=0.04, (2,1)=0: above the diagonal
  // h = h00 + fy (h01 - h00) + fx (h11 - h01).
  EXPECT_NEAR(h.SurfaceAt(1.12, 2.08), 0.04 * 0.8 - 0.04 * 0.2, 1e-12);
  EXPECT_NEAR(h.CellHeight(0, 0), 0.01, 1e-15);
}

TEST(TerrainTest, HeightIsTheHighestSurfaceUnderThePoint) {
  const Terrain t = ParseTerrain(R"(
[[box]]
center = [0.5, 0, 0.015]
size = [0.2, 0.4, 0.03]
[[box]]
center = [2, 0, 0.1]
size = [1, 0.1, 0.2]
yaw_deg = 90
)",
                                 "t.toml");
  EXPECT_EQ(TerrainHeight(t, 0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(TerrainHeight(t, 0.5, 0.19), 0.03);
  EXPECT_EQ(TerrainHeight(t, 0.5, 0.21), 0.0);
  EXPECT_EQ(TerrainHeight(t, 0.61, 0.0), 0.0);
  // The second box turned by 90 deg: 0.1 m along x, 1 m along y.
  EXPECT_DOUBLE_EQ(TerrainHeight(t, 2.0, 0.45), 0.2);
  EXPECT_EQ(TerrainHeight(t, 2.3, 0.0), 0.0);

  const Terrain s = ParseTerrain("[slope]\npitch_deg = 10\nroll_deg = 5\n", "s.toml");
  EXPECT_NEAR(TerrainHeight(s, 1.0, 0.0), std::tan(10 * kDeg), 1e-12);
  EXPECT_NEAR(TerrainHeight(s, 0.0, 1.0), std::tan(5 * kDeg), 1e-12);
  const Eigen::Vector3d n = BaseNormal(s);
  EXPECT_NEAR(n.norm(), 1.0, 1e-12);
  // The normal is perpendicular to the plane's own directions.
  EXPECT_NEAR(n.dot(Eigen::Vector3d(1, 0, std::tan(10 * kDeg))), 0.0, 1e-12);
  EXPECT_NEAR(n.dot(Eigen::Vector3d(0, 1, std::tan(5 * kDeg))), 0.0, 1e-12);

  const Terrain r = ParseTerrain(
      "[rough]\namplitude = 0.02\ncell = 0.1\nx_range = [1, 2]\ny_range = [-0.5, 0.5]\n", "r.toml");
  EXPECT_EQ(TerrainHeight(r, 0.5, 0.0), 0.0);
  EXPECT_NEAR(TerrainHeight(r, 1.2, 0.1), r.rough_ground.At(2, 6), 1e-12);
}

}  // namespace
}  // namespace hexapod
