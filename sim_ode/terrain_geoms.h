#pragma once

// The terrain as ODE geoms: the ground plane (z = 0, or the slope), the boxes, and the rough
// patch as one box per cell, a triangle mesh or an ODE heightfield (sim_ode/README.md,
// "Rough ground" measures them). The plane has a hole where the rough
// patch is: its contacts inside the patch's rectangle are dropped, so that the patch's dips
// below z = 0 are real. None of the geoms has a body; none is in the robot's space.

#include <ode/ode.h>

#include <vector>

#include "terrain/terrain.h"

namespace hexapod::sim {

class TerrainGeoms {
 public:
  /// Needs ODE initialised (dInitODE2) for its whole life.
  explicit TerrainGeoms(const Terrain& terrain);
  ~TerrainGeoms();
  TerrainGeoms(const TerrainGeoms&) = delete;
  TerrainGeoms& operator=(const TerrainGeoms&) = delete;

  /// Collides `geom` with the ground: at most `per_pair` points with the plane and with each
  /// terrain geom it touches, `capacity` in all, written to out[0..). Returns the count.
  /// `geom` is the first geom of each contact (its normal points into `geom`). Without
  /// terrain this is exactly dCollide(geom, plane, per_pair, ...).
  int Collide(dGeomID geom, int per_pair, dContact* out, int capacity);

  /// Terrain geoms besides the plane (boxes, heightfield, rough cells).
  int size() const { return static_cast<int>(geoms_.size()); }

 private:
  dGeomID plane_ = nullptr;
  dSpaceID space_ = nullptr;  // the other geoms (nullptr when there are none)
  std::vector<dGeomID> geoms_;
  dHeightfieldDataID heightfield_ = nullptr;
  dTriMeshDataID mesh_ = nullptr;
  std::vector<double> mesh_vertices_;  // x, y, z each; ODE keeps pointers into both
  std::vector<dTriIndex> mesh_indices_;
  bool has_hole_ = false;
  double hole_x0_ = 0, hole_x1_ = 0, hole_y0_ = 0, hole_y1_ = 0;
};

}  // namespace hexapod::sim
