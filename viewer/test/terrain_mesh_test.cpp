// Tests viewer/terrain_mesh.cpp: the drawn terrain is where the simulator's is (the boxes'
// tops at their heights, the rough triangles on Heightfield::SurfaceAt), faces point out,
// and the ground grid is sheared onto the slope.

#include "viewer/terrain_mesh.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hexapod::viewer {
namespace {

TEST(TerrainMeshTest, FlatTerrainDrawsNothing) {
  EXPECT_TRUE(TerrainMesh(Terrain{}).empty());
  const std::array<double, 16> m = GroundShear(Terrain{});
  for (int i = 0; i < 16; ++i) EXPECT_EQ(m[i], (i % 5 == 0) ? 1.0 : 0.0) << i;
}

TEST(TerrainMeshTest, BoxHasItsTopAtItsHeightAndFacesOutwards) {
  const Terrain t = ParseTerrain(
      "[[box]]\ncenter = [1, 0.5, 0.015]\nsize = [0.2, 0.4, 0.03]\nyaw_deg = 30\n", "b.toml");
  const std::vector<TerrainTriangle> mesh = TerrainMesh(t);
  ASSERT_EQ(mesh.size(), 10u);  // top and four sides, two triangles each
  int top = 0;
  const Eigen::Vector3d centre(1, 0.5, 0.015);
  for (const TerrainTriangle& tri : mesh) {
    const Eigen::Vector3d mid = (tri.vertex[0] + tri.vertex[1] + tri.vertex[2]) / 3;
    EXPECT_GT(tri.normal.dot(mid - centre), 0);  // outwards
    if (tri.normal.z() > 0.99) {
      ++top;
      for (const Eigen::Vector3d& v : tri.vertex) {
        EXPECT_NEAR(v.z(), 0.03, 1e-12);
        EXPECT_NEAR(TerrainHeight(t, 0.999 * v.x() + 0.001 * centre.x(),
                                  0.999 * v.y() + 0.001 * centre.y()),
                    0.03, 1e-12);  // inside the simulator's footprint
      }
    }
  }
  EXPECT_EQ(top, 2);
}

TEST(TerrainMeshTest, RoughTrianglesLieOnTheSimulatedSurface) {
  const Terrain t = ParseTerrain(
      "[rough]\namplitude = 0.015\ncell = 0.05\nseed = 2\nx_range = [0, 0.5]\n"
      "y_range = [-0.25, 0.25]\n",
      "r.toml");
  const std::vector<TerrainTriangle> mesh = TerrainMesh(t);
  ASSERT_EQ(mesh.size(), 2u * 10u * 10u);
  for (const TerrainTriangle& tri : mesh) {
    EXPECT_GT(tri.normal.z(), 0);  // facing up
    // Points inside the triangle are on the surface the simulator collides with.
    for (const double w : {0.2, 0.5}) {
      const Eigen::Vector3d p =
          w * tri.vertex[0] + (1 - w) / 2 * tri.vertex[1] + (1 - w) / 2 * tri.vertex[2];
      EXPECT_NEAR(p.z(), TerrainHeight(t, p.x(), p.y()), 1e-12);
    }
  }
}

TEST(TerrainMeshTest, GroundShearPutsTheGridOnTheSlope) {
  const Terrain t = ParseTerrain("[slope]\npitch_deg = 10\nroll_deg = -4\n", "s.toml");
  const std::array<double, 16> m = GroundShear(t);
  const Eigen::Matrix4d shear = Eigen::Map<const Eigen::Matrix4d>(m.data());  // column-major
  for (const auto& [x, y] : {std::pair{1.0, 0.0}, {0.0, 2.0}, {-0.7, 0.3}}) {
    const Eigen::Vector4d p = shear * Eigen::Vector4d(x, y, 0, 1);
    EXPECT_NEAR(p.z(), TerrainHeight(t, x, y), 1e-12);
    EXPECT_EQ(p.x(), x);
    EXPECT_EQ(p.y(), y);
  }
}

}  // namespace
}  // namespace hexapod::viewer
