// Tests the terrain in the simulator (sim_ode/terrain_geoms.cpp, simulator.cpp): ODE's
// heightfield is the surface Heightfield::SurfaceAt describes, the plane has its hole under
// the rough patch, a box under a foot carries that foot, a standing robot's feet lie on the
// slope, and the robot stands still on rough ground.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "sim_ode/simulator.h"
#include "sim_ode/terrain_geoms.h"

namespace hexapod::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return d;
}

const SimConfig& Config() {
  static const SimConfig c = LoadSimConfig(DefaultSimConfigPath());
  return c;
}

void Simulate(Simulator* sim, double seconds) {
  const int64_t ticks = std::llround(seconds / sim->period_s());
  for (int64_t t = 0; t < ticks; ++t) sim->StepPeriod();
}

// Holds ODE initialised for the geom tests (the simulator's model does it for itself).
struct Ode {
  Ode() { dInitODE2(0); }
  ~Ode() { dCloseODE(); }
};

// Whether a small sphere at (x, y, z) touches the ground, and its deepest penetration.
double Depth(TerrainGeoms& ground, dGeomID probe, double x, double y, double z) {
  dGeomSetPosition(probe, x, y, z);
  dContact contacts[16];
  const int n = ground.Collide(probe, 4, contacts, 16);
  double depth = -1;  // no contact
  for (int i = 0; i < n; ++i) depth = std::max(depth, contacts[i].geom.depth);
  return depth;
}

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Distance from p to the heightfield's surface (its triangles near p).
double SurfaceDistance(const Heightfield& h, const Eigen::Vector3d& p) {
  double best = 1e9;
  const int ci = static_cast<int>(std::floor((p.x() - h.x0) / h.cell));
  const int cj = static_cast<int>(std::floor((p.y() - h.y0) / h.cell));
  auto v = [&](int i, int j) {
    return Eigen::Vector3d(h.x0 + i * h.cell, h.y0 + j * h.cell, h.At(i, j));
  };
  for (int j = std::max(0, cj - 2); j <= std::min(h.ny - 2, cj + 2); ++j)
    for (int i = std::max(0, ci - 2); i <= std::min(h.nx - 2, ci + 2); ++i) {
      best =
          std::min(best, (p - ClosestOnTriangle(p, v(i, j), v(i + 1, j), v(i + 1, j + 1))).norm());
      best =
          std::min(best, (p - ClosestOnTriangle(p, v(i, j), v(i + 1, j + 1), v(i, j + 1))).norm());
    }
  return best;
}

Terrain RoughTerrain(RoughShape shape) {
  Terrain t = ParseTerrain(
      "[rough]\namplitude = 0.015\ncell = 0.05\nseed = 5\nx_range = [-0.5, 0.5]\n"
      "y_range = [-0.4, 0.6]\n",
      "rough.toml");
  t.rough->shape = shape;
  return t;
}

TEST(TerrainSimTest, MeshGeomIsTheDescribedSurface) {
  // Probes of radius 1 mm at random points: just below the surface they touch it, 2.5 mm
  // above it they do not (also where the surface dips below z = 0: the plane has a hole).
  // A wrong diagonal, a mirrored patch or the plane under the patch each fail this.
  Ode ode;
  const Terrain t = RoughTerrain(RoughShape::kMesh);
  TerrainGeoms ground(t);
  EXPECT_EQ(ground.size(), 1);
  dGeomID probe = dCreateSphere(nullptr, 0.001);
  std::mt19937_64 rng(3);
  int below_zero = 0;
  for (int k = 0; k < 400; ++k) {
    const double x = -0.5 + 1.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
    const double y = -0.4 + 1.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
    const double h = BaseHeight(t, x, y);
    if (h < -0.003) ++below_zero;
    EXPECT_GT(Depth(ground, probe, x, y, h + 0.0005), 0.0) << x << ", " << y << ": h " << h;
    EXPECT_LT(Depth(ground, probe, x, y, h + 0.0035), 0.0) << x << ", " << y << ": h " << h;
  }
  EXPECT_GT(below_zero, 50);
  // Outside the patch the plane z = 0 is still there.
  EXPECT_GT(Depth(ground, probe, 0.8, 0.0, 0.0005), 0.0);
  EXPECT_LT(Depth(ground, probe, 0.8, 0.0, 0.0035), 0.0);
  dGeomDestroy(probe);
}

// Foot spheres 2 mm into the rough surface at random points: how many find no contact, and
// how far ODE's depth is from the true one (the distance to the nearest triangle).
struct ProbeStats {
  int probes = 0, missed = 0;
  double mean_error_m = 0, worst_error_m = 0;
};
ProbeStats FootProbes(RoughShape shape) {
  Ode ode;
  const Terrain t = RoughTerrain(shape);
  TerrainGeoms ground(t);
  const double r = Robot().foot_radius_m;
  dGeomID probe = dCreateSphere(nullptr, r);
  std::mt19937_64 rng(4);
  ProbeStats s;
  for (int k = 0; k < 1000; ++k) {
    const double x = -0.4 + 0.8 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
    const double y = -0.3 + 0.8 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
    // Resting height: distance r from the surface, by bisection.
    double lo = -0.05, hi = 0.1;
    for (int it = 0; it < 50; ++it) {
      const double mid = (lo + hi) / 2;
      (SurfaceDistance(t.rough_ground, Eigen::Vector3d(x, y, mid)) < r ? lo : hi) = mid;
    }
    const double z = lo - 0.002;
    const double depth = Depth(ground, probe, x, y, z);
    const double true_depth = r - SurfaceDistance(t.rough_ground, Eigen::Vector3d(x, y, z));
    ++s.probes;
    if (depth < 0) {
      ++s.missed;
      continue;
    }
    s.worst_error_m = std::max(s.worst_error_m, std::abs(depth - true_depth));
    s.mean_error_m += std::abs(depth - true_depth);
  }
  s.mean_error_m /= std::max(1, s.probes - s.missed);
  dGeomDestroy(probe);
  return s;
}

TEST(TerrainSimTest, FootProbesFindTheMeshEverywhere) {
  // The measure behind the default shape (sim_ode/README.md, "Rough ground"): ODE's
  // heightfield misses foot contacts near its ridges and peaks (it tests each triangle's
  // plane and drops contact points outside the triangle); the mesh finds every one.
  for (RoughShape shape : {RoughShape::kHeightfield, RoughShape::kMesh}) {
    const ProbeStats s = FootProbes(shape);
    std::cout << RoughShapeName(shape) << ": foot probes 2 mm deep: missed " << s.missed << " of "
              << s.probes << ", depth error mean " << s.mean_error_m * 1000 << " mm, worst "
              << s.worst_error_m * 1000 << " mm\n";
    if (shape == RoughShape::kMesh) {
      EXPECT_EQ(s.missed, 0);
      EXPECT_LT(s.mean_error_m, 0.0002);
    }
  }
}

TEST(TerrainSimTest, RoughBoxesAreTheCellHeights) {
  Ode ode;
  const Terrain t = RoughTerrain(RoughShape::kBoxes);
  TerrainGeoms ground(t);
  const Heightfield& h = t.rough_ground;
  EXPECT_EQ(ground.size(), (h.nx - 1) * (h.ny - 1));
  dGeomID probe = dCreateSphere(nullptr, 0.001);
  for (int j = 0; j + 1 < h.ny; j += 3) {
    for (int i = 0; i + 1 < h.nx; i += 3) {
      const double x = h.x0 + (i + 0.5) * h.cell, y = h.y0 + (j + 0.5) * h.cell;
      EXPECT_NEAR(Depth(ground, probe, x, y, h.CellHeight(i, j) + 0.0005), 0.0005, 1e-6);
      EXPECT_LT(Depth(ground, probe, x, y, h.CellHeight(i, j) + 0.0015), 0.0);
    }
  }
  dGeomDestroy(probe);
}

TEST(TerrainSimTest, BoxUnderAFootCarriesThatFoot) {
  // Leg 1's foot on a 3 cm box, the others on the floor: after standing 2 s that foot is in
  // contact 3 cm higher than on flat ground, and carries weight.
  Simulator flat(Robot(), Config());
  Simulate(&flat, 2.0);
  const Eigen::Vector3d foot = flat.observation().truth.foot_position[0];
  Terrain t;
  TerrainBox box;
  box.center = Eigen::Vector3d(foot.x(), foot.y(), 0.015);
  box.size = Eigen::Vector3d(0.08, 0.08, 0.03);
  t.boxes.push_back(box);
  Simulator on_box(Robot(), Config(), StartPose::kHome, t);
  Simulate(&on_box, 2.0);
  const Truth& truth = on_box.observation().truth;
  const double r = Robot().foot_radius_m;
  EXPECT_NEAR(flat.observation().truth.foot_position[0].z(), r, 0.003);
  EXPECT_TRUE(truth.foot_contact[0]);
  EXPECT_NEAR(truth.foot_position[0].z(), 0.03 + r, 0.003);
  EXPECT_GT(truth.foot_force[0].z(), 1.0);  // N
  // The others stay on the floor (those that touch it).
  for (int leg = 1; leg < kNumLegs; ++leg)
    if (truth.foot_contact[leg]) {
      EXPECT_NEAR(truth.foot_position[leg].z(), r, 0.003) << leg;
    }
  EXPECT_FALSE(on_box.model().NonFootContact());
}

// Distance of a point from the plane through the origin with unit normal n.
double PlaneDistance(const Eigen::Vector3d& n, const Eigen::Vector3d& p) { return n.dot(p); }

TEST(TerrainSimTest, StandingFeetLieOnTheSlope) {
  // On a 10 deg slope (rising to +x) and a 5 deg roll, after standing 3 s: every foot is
  // down, one foot radius from the tilted plane, and the body is tilted with it. On flat
  // ground the same measure fails: its feet are up to 5 cm off the tilted plane.
  const Terrain t = ParseTerrain("[slope]\npitch_deg = 10\nroll_deg = 5\n", "slope.toml");
  const Eigen::Vector3d n = BaseNormal(t);
  Simulator sim(Robot(), Config(), StartPose::kHome, t);
  Simulate(&sim, 3.0);
  const Truth& truth = sim.observation().truth;
  const double r = Robot().foot_radius_m;
  double spread_along_x = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_TRUE(truth.foot_contact[leg]) << leg;
    EXPECT_NEAR(PlaneDistance(n, truth.foot_position[leg]), r, 0.003) << leg;
    spread_along_x = std::max(spread_along_x, std::abs(truth.foot_position[leg].x()));
  }
  EXPECT_GT(spread_along_x, 0.1);  // the feet span the slope: the test measures something
  const Eigen::Vector3d body_up = truth.body.orientation * Eigen::Vector3d::UnitZ();
  EXPECT_LT(std::acos(std::clamp(body_up.dot(n), -1.0, 1.0)), 1 * kDeg);
  EXPECT_LT(truth.linear_velocity.norm(), 0.005);  // not sliding down

  Simulator flat(Robot(), Config());
  Simulate(&flat, 0.5);
  double worst = 0;
  for (int leg = 0; leg < kNumLegs; ++leg)
    worst = std::max(worst,
                     std::abs(PlaneDistance(n, flat.observation().truth.foot_position[leg]) - r));
  EXPECT_GT(worst, 0.02);
}

TEST(TerrainSimTest, StandsStillOnRoughGround) {
  // Standing on the rough patch (it covers the start), as a mesh and as boxes: after settling
  // for 1 s the body moves less than 2 mm in the next 3 s, no geom but the feet touches, at
  // least three feet are down, none sinks more than 3 mm into the ground, and the feet rest
  // on the rough surface (not on z = 0).
  for (RoughShape shape : {RoughShape::kMesh, RoughShape::kBoxes}) {
    const Terrain t = RoughTerrain(shape);
    const Heightfield& h = t.rough_ground;
    Simulator sim(Robot(), Config(), StartPose::kHome, t);
    Simulate(&sim, 1.0);
    const Eigen::Vector3d settled = sim.observation().truth.body.position;
    const int64_t non_foot = sim.statistics().non_foot_contact_steps;
    Simulate(&sim, 3.0);
    const Truth& truth = sim.observation().truth;
    const double r = Robot().foot_radius_m;
    EXPECT_LT((truth.body.position - settled).norm(), 0.002) << RoughShapeName(shape);
    EXPECT_EQ(sim.statistics().non_foot_contact_steps, non_foot);
    int down = 0;
    double off_floor = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Eigen::Vector3d& p = truth.foot_position[leg];
      if (shape == RoughShape::kMesh) {
        EXPECT_GT(SurfaceDistance(h, p), r - 0.003) << leg;
      } else {
        const int i = static_cast<int>((p.x() - h.x0) / h.cell);
        const int j = static_cast<int>((p.y() - h.y0) / h.cell);
        EXPECT_GT(p.z() - r, h.CellHeight(i, j) - 0.003) << leg;
      }
      if (!truth.foot_contact[leg]) continue;
      ++down;
      off_floor = std::max(off_floor, std::abs(p.z() - r));
    }
    EXPECT_GE(down, 3) << RoughShapeName(shape);
    EXPECT_GT(off_floor, 0.003) << RoughShapeName(shape);  // a foot on a bump or in a dip
  }
}

TEST(TerrainSimTest, StartsAboveABoxUnderTheBody) {
  // A 20 cm pillar under the body centre: the robot starts resting on it, not inside it (ODE
  // would throw it up; placing only the feet put the body 0.35 m up within a second).
  Terrain t;
  TerrainBox pillar;
  pillar.center = Eigen::Vector3d(0, 0, 0.1);
  pillar.size = Eigen::Vector3d(0.05, 0.05, 0.2);
  t.boxes.push_back(pillar);
  Simulator sim(Robot(), Config(), StartPose::kHome, t);
  const double start_z = sim.observation().truth.body.position.z();
  EXPECT_NEAR(start_z - Robot().body_thickness_m / 2, 0.2, 1e-9);
  Simulate(&sim, 1.0);
  EXPECT_LT(sim.statistics().max_height_m, start_z + 0.002);
  EXPECT_NEAR(sim.observation().truth.body.position.z(), start_z, 0.005);
}

TEST(TerrainSimTest, FlatTerrainIsTheDefaultWorld) {
  // Terrain{} builds exactly the world without one: bit-identical observations.
  Simulator a(Robot(), Config());
  Simulator b(Robot(), Config(), StartPose::kHome, Terrain{});
  Simulate(&a, 1.0);
  Simulate(&b, 1.0);
  EXPECT_EQ(a.observation().truth.body.position, b.observation().truth.body.position);
  EXPECT_EQ(a.observation().joints.position, b.observation().joints.position);
}

}  // namespace
}  // namespace hexapod::sim
