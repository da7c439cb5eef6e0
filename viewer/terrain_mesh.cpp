#include "viewer/terrain_mesh.h"

#include <algorithm>
#include <cmath>

namespace hexapod::viewer {
namespace {

constexpr Rgba kBoxColour{0.62f, 0.52f, 0.40f, 1.0f};    // wood
constexpr Rgba kRoughColour{0.55f, 0.50f, 0.42f, 1.0f};  // earth

void Add(std::vector<TerrainTriangle>* out, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
         const Eigen::Vector3d& c, Rgba colour) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  if (n.norm() < 1e-15) return;
  out->push_back({{a, b, c}, n.normalized(), colour});
}

// The quad a, b, c, d (counter-clockwise from outside) as two triangles.
void Quad(std::vector<TerrainTriangle>* out, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
          const Eigen::Vector3d& c, const Eigen::Vector3d& d, Rgba colour) {
  Add(out, a, b, c, colour);
  Add(out, a, c, d, colour);
}

// A box's top and four sides; its corners from its centre, half sizes and yaw.
void Box(std::vector<TerrainTriangle>* out, const Eigen::Vector3d& centre,
         const Eigen::Vector3d& size, double yaw, Rgba colour) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  auto corner = [&](double sx, double sy, double sz) {
    const double x = sx * size.x() / 2, y = sy * size.y() / 2;
    return Eigen::Vector3d(centre.x() + c * x - s * y, centre.y() + s * x + c * y,
                           centre.z() + sz * size.z() / 2);
  };
  const std::array<Eigen::Vector3d, 4> top = {corner(-1, -1, 1), corner(1, -1, 1), corner(1, 1, 1),
                                              corner(-1, 1, 1)};
  const std::array<Eigen::Vector3d, 4> bottom = {corner(-1, -1, -1), corner(1, -1, -1),
                                                 corner(1, 1, -1), corner(-1, 1, -1)};
  Quad(out, top[0], top[1], top[2], top[3], colour);
  Rgba side = colour;
  side.r *= 0.8f;
  side.g *= 0.8f;
  side.b *= 0.8f;
  for (int k = 0; k < 4; ++k) {
    const int n = (k + 1) % 4;
    Quad(out, bottom[k], bottom[n], top[n], top[k], side);
  }
}

// The rough colour at height z: from 70 % (lowest) to 115 % (highest) of kRoughColour.
Rgba RoughShade(double z, double amplitude) {
  const float f = amplitude > 0
                      ? static_cast<float>(0.925 + 0.225 * std::clamp(z / amplitude, -1.0, 1.0))
                      : 0.925f;
  return {std::min(1.0f, kRoughColour.r * f), std::min(1.0f, kRoughColour.g * f),
          std::min(1.0f, kRoughColour.b * f), 1.0f};
}

}  // namespace

std::vector<TerrainTriangle> TerrainMesh(const Terrain& terrain) {
  std::vector<TerrainTriangle> out;
  for (const TerrainBox& b : terrain.boxes) Box(&out, b.center, b.size, b.yaw_rad, kBoxColour);
  if (!terrain.rough) return out;
  const Heightfield& h = terrain.rough_ground;
  const double a = terrain.rough->amplitude_m;
  auto vertex = [&](int i, int j, double z) {
    return Eigen::Vector3d(h.x0 + i * h.cell, h.y0 + j * h.cell, z);
  };
  for (int j = 0; j + 1 < h.ny; ++j) {
    for (int i = 0; i + 1 < h.nx; ++i) {
      if (terrain.rough->shape == RoughShape::kBoxes) {
        const double top = h.CellHeight(i, j), bottom = std::min(0.0, top) - 0.001;
        const Eigen::Vector3d centre(h.x0 + (i + 0.5) * h.cell, h.y0 + (j + 0.5) * h.cell,
                                     (top + bottom) / 2);
        Box(&out, centre, Eigen::Vector3d(h.cell, h.cell, top - bottom), 0, RoughShade(top, a));
        continue;
      }
      // The diagonal from (i, j) to (i + 1, j + 1), as Heightfield::SurfaceAt and ODE.
      const Eigen::Vector3d p00 = vertex(i, j, h.At(i, j)), p10 = vertex(i + 1, j, h.At(i + 1, j));
      const Eigen::Vector3d p01 = vertex(i, j + 1, h.At(i, j + 1));
      const Eigen::Vector3d p11 = vertex(i + 1, j + 1, h.At(i + 1, j + 1));
      Add(&out, p00, p10, p11, RoughShade((p00.z() + p10.z() + p11.z()) / 3, a));
      Add(&out, p00, p11, p01, RoughShade((p00.z() + p11.z() + p01.z()) / 3, a));
    }
  }
  return out;
}

std::array<double, 16> GroundShear(const Terrain& terrain) {
  std::array<double, 16> m = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  if (terrain.slope) {
    m[2] = std::tan(terrain.slope->pitch_rad);  // column 0, row 2: z += x tan(pitch)
    m[6] = std::tan(terrain.slope->roll_rad);   // column 1, row 2: z += y tan(roll)
  }
  return m;
}

}  // namespace hexapod::viewer
