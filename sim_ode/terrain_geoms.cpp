#include "sim_ode/terrain_geoms.h"

#include <cmath>

namespace hexapod::sim {
namespace {

constexpr double kRoughThickness = 0.05;  // m of ground below the rough patch's lowest point

void SetYaw(dGeomID g, double yaw) {
  dMatrix3 r;
  dRFromAxisAndAngle(r, 0, 0, 1, yaw);
  dGeomSetRotation(g, r);
}

struct CollideCall {
  dGeomID geom;
  int per_pair;
  dContact* out;
  int capacity;
  int used;
};

void CollideNear(void* data, dGeomID a, dGeomID b) {
  auto* call = static_cast<CollideCall*>(data);
  const dGeomID other = a == call->geom ? b : a;
  const int room = std::min(call->per_pair, call->capacity - call->used);
  if (room <= 0) return;
  call->used += dCollide(call->geom, other, room, &call->out[call->used].geom, sizeof(dContact));
}

}  // namespace

TerrainGeoms::TerrainGeoms(const Terrain& terrain) {
  const Eigen::Vector3d n = BaseNormal(terrain);
  plane_ = dCreatePlane(nullptr, n.x(), n.y(), n.z(), 0);
  if (terrain.boxes.empty() && !terrain.rough) return;
  space_ = dHashSpaceCreate(nullptr);
  for (const TerrainBox& b : terrain.boxes) {
    dGeomID g = dCreateBox(space_, b.size.x(), b.size.y(), b.size.z());
    dGeomSetPosition(g, b.center.x(), b.center.y(), b.center.z());
    SetYaw(g, b.yaw_rad);
    geoms_.push_back(g);
  }
  if (!terrain.rough) return;
  const Heightfield& h = terrain.rough_ground;
  const double a = terrain.rough->amplitude_m;
  has_hole_ = true;
  hole_x0_ = h.x0;
  hole_x1_ = h.x1();
  hole_y0_ = h.y0;
  hole_y1_ = h.y1();
  if (terrain.rough->shape == RoughShape::kBoxes) {
    const double bottom = -a - kRoughThickness;
    for (int j = 0; j + 1 < h.ny; ++j) {
      for (int i = 0; i + 1 < h.nx; ++i) {
        const double top = h.CellHeight(i, j);
        dGeomID g = dCreateBox(space_, h.cell, h.cell, top - bottom);
        dGeomSetPosition(g, h.x0 + (i + 0.5) * h.cell, h.y0 + (j + 0.5) * h.cell,
                         (top + bottom) / 2);
        geoms_.push_back(g);
      }
    }
    return;
  }
  if (terrain.rough->shape == RoughShape::kMesh) {
    for (int j = 0; j < h.ny; ++j) {
      for (int i = 0; i < h.nx; ++i) {
        mesh_vertices_.insert(mesh_vertices_.end(),
                              {h.x0 + i * h.cell, h.y0 + j * h.cell, h.At(i, j)});
      }
    }
    // Two triangles per cell, split along (i, j)-(i + 1, j + 1), counter-clockwise from above.
    auto index = [&](int i, int j) { return static_cast<dTriIndex>(j * h.nx + i); };
    for (int j = 0; j + 1 < h.ny; ++j) {
      for (int i = 0; i + 1 < h.nx; ++i) {
        mesh_indices_.insert(mesh_indices_.end(),
                             {index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j),
                              index(i + 1, j + 1), index(i, j + 1)});
      }
    }
    mesh_ = dGeomTriMeshDataCreate();
    dGeomTriMeshDataBuildDouble(mesh_, mesh_vertices_.data(), 3 * sizeof(double),
                                static_cast<int>(mesh_vertices_.size() / 3), mesh_indices_.data(),
                                static_cast<int>(mesh_indices_.size()), 3 * sizeof(dTriIndex));
    geoms_.push_back(dCreateTriMesh(space_, mesh_, nullptr, nullptr, nullptr));
    return;
  }
  // ODE's heightfield: y up, x along width, z along depth, centred on its position. Turned so
  // that its y is world +z and its x world +x, its z is world -y: depth row k is world row
  // ny - 1 - k.
  std::vector<double> heights(h.height.size());
  for (int k = 0; k < h.ny; ++k)
    for (int i = 0; i < h.nx; ++i)
      heights[static_cast<size_t>(k) * h.nx + i] = h.At(i, h.ny - 1 - k);
  heightfield_ = dGeomHeightfieldDataCreate();
  dGeomHeightfieldDataBuildDouble(heightfield_, heights.data(), /*bCopyHeightData=*/1,
                                  h.x1() - h.x0, h.y1() - h.y0, h.nx, h.ny, /*scale=*/1.0,
                                  /*offset=*/0.0, kRoughThickness, /*bWrap=*/0);
  dGeomHeightfieldDataSetBounds(heightfield_, -a, a);
  dGeomID g = dCreateHeightfield(space_, heightfield_, /*bPlaceable=*/1);
  dGeomSetPosition(g, (h.x0 + h.x1()) / 2, (h.y0 + h.y1()) / 2, 0);
  dMatrix3 r = {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0};  // rows; columns: x, +z, -y
  dGeomSetRotation(g, r);
  geoms_.push_back(g);
}

TerrainGeoms::~TerrainGeoms() {
  dGeomDestroy(plane_);
  if (space_) dSpaceDestroy(space_);  // destroys the geoms in it
  if (heightfield_) dGeomHeightfieldDataDestroy(heightfield_);
  if (mesh_) dGeomTriMeshDataDestroy(mesh_);
}

int TerrainGeoms::Collide(dGeomID geom, int per_pair, dContact* out, int capacity) {
  int used = dCollide(geom, plane_, std::min(per_pair, capacity), &out[0].geom, sizeof(dContact));
  if (has_hole_) {
    int kept = 0;
    for (int i = 0; i < used; ++i) {
      const dReal* p = out[i].geom.pos;
      const bool inside = p[0] > hole_x0_ && p[0] < hole_x1_ && p[1] > hole_y0_ && p[1] < hole_y1_;
      if (!inside) out[kept++] = out[i];
    }
    used = kept;
  }
  if (!space_) return used;
  CollideCall call{geom, per_pair, out, capacity, used};
  dSpaceCollide2(geom, reinterpret_cast<dGeomID>(space_), &call, &CollideNear);
  return call.used;
}

}  // namespace hexapod::sim
