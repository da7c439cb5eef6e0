#pragma once

// The terrain of a terrain file (terrain/terrain.h) as triangles for the renderer: the boxes'
// faces and the rough patch's surface, in the world frame. The slope is not in it: the
// renderer tilts its ground grid onto the plane (GroundShear). Pure: no GL.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "terrain/terrain.h"
#include "viewer/scene.h"

namespace hexapod::viewer {

struct TerrainTriangle {
  std::array<Eigen::Vector3d, 3> vertex;  // counter-clockwise seen from outside
  Eigen::Vector3d normal;                 // unit, outwards
  Rgba colour;
};

/// Every box (its five faces above the floor) and the rough patch (two triangles per cell,
/// or a box per cell), shaded darker the lower they lie.
std::vector<TerrainTriangle> TerrainMesh(const Terrain& terrain);

/// The map that puts the plane z = 0 onto the base plane of the terrain: (x, y, z) ->
/// (x, y, z + x tan(pitch) + y tan(roll)); the identity without a slope. Column-major 4x4.
std::array<double, 16> GroundShear(const Terrain& terrain);

}  // namespace hexapod::viewer
