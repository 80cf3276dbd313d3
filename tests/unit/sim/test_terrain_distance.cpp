// motion::terrain_distance against a brute-force distance to the simulator's terrain solids
// (sim::terrain_solids, what ODE collides the feet with): exact for the axis-aligned boxes
// (clamping), sampled at 0.25 mm for the incline prisms. Points near the edges of gaps, boxes
// and ramps are where the distance to the surface under the point alone is wrong.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/motion/terrain_distance.hpp"
#include "mato/sim/terrain_solids.hpp"

namespace mato::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double box_distance(const SolidBox& box, const Vec3& p) {
  const Vec3 lo = box.center - box.half_extents, hi = box.center + box.half_extents;
  return (p - p.cwiseMax(lo).cwiseMin(hi)).norm();
}

bool inside_box(const SolidBox& box, const Vec3& p) {
  return ((p - box.center).cwiseAbs() - box.half_extents).maxCoeff() < 0.0;
}

// Top face z = plane through the corners; walls straight down to `bottom`. Samples within
// `window` of p on the top face and on the walls.
double prism_distance(const SolidPrism& prism, const Vec3& p, double window, double step) {
  const Vec3& c0 = prism.top[0];
  const Vec3& c2 = prism.top[2];
  const Vec3 n = prism.normal;
  const auto top = [&](double x, double y) {
    return c0.z() - (n.x() * (x - c0.x()) + n.y() * (y - c0.y())) / n.z();
  };
  const double x0 = std::max(c0.x(), p.x() - window), x1 = std::min(c2.x(), p.x() + window);
  const double y0 = std::max(c0.y(), p.y() - window), y1 = std::min(c2.y(), p.y() + window);
  double best = kInf;
  if (x0 > x1 || y0 > y1) return best;
  for (double x = x0; x <= x1 + 1e-12; x += step)
    for (double y = y0; y <= y1 + 1e-12; y += step)
      best = std::min(best, (p - Vec3(x, y, top(x, y))).norm());
  // The walls: vertical segments under the rim of the top face.
  const auto wall = [&](double x, double y) {
    const double z = std::clamp(p.z(), prism.bottom, top(x, y));
    best = std::min(best, (p - Vec3(x, y, z)).norm());
  };
  for (double x = x0; x <= x1 + 1e-12; x += step) {
    wall(x, c0.y());
    wall(x, c2.y());
  }
  for (double y = y0; y <= y1 + 1e-12; y += step) {
    wall(c0.x(), y);
    wall(c2.x(), y);
  }
  return best;
}

bool inside_prism(const SolidPrism& prism, const Vec3& p) {
  const Vec3& c0 = prism.top[0];
  const Vec3& c2 = prism.top[2];
  if (p.x() <= c0.x() || p.x() >= c2.x() || p.y() <= c0.y() || p.y() >= c2.y() ||
      p.z() <= prism.bottom)
    return false;
  return prism.normal.dot(p - c0) < 0.0;
}

// Checks every sampled point that is outside all solids; returns how many were checked.
int expect_matches_solids(const motion::Terrain& terrain, const std::vector<Vec3>& points,
                          double tolerance) {
  const TerrainSolids solids = terrain_solids(terrain, 1.0, 50.0);
  int checked = 0;
  for (const Vec3& p : points) {
    bool inside = solids.half_space && p.z() < *solids.half_space;
    double brute = solids.half_space ? std::max(0.0, p.z() - *solids.half_space) : kInf;
    for (const SolidBox& b : solids.boxes) {
      inside = inside || inside_box(b, p);
      brute = std::min(brute, box_distance(b, p));
    }
    for (const SolidPrism& s : solids.prisms) {
      inside = inside || inside_prism(s, p);
      brute = std::min(brute, prism_distance(s, p, 0.06, 2.5e-4));
    }
    if (inside || brute > 0.05) continue;
    const motion::TerrainDistance d = motion::terrain_distance(terrain, p);
    ++checked;
    EXPECT_NEAR(d.distance, brute, tolerance) << "at " << p.transpose();
    // The direction points from the nearest surface point to p.
    EXPECT_NEAR((d.closest + d.distance * d.direction - p).norm(), 0.0, 1e-9)
        << "at " << p.transpose();
  }
  return checked;
}

std::vector<Vec3> points_around(const std::vector<Vec3>& anchors, double spread, int per_anchor,
                                unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-spread, spread);
  std::vector<Vec3> points;
  for (const Vec3& a : anchors)
    for (int i = 0; i < per_anchor; ++i) points.push_back(a + Vec3(u(rng), u(rng), u(rng)));
  return points;
}

TEST(TerrainDistance, FlatGroundIsTheHeightAbove) {
  const motion::Terrain flat = motion::Terrain::flat(0.2);
  const motion::TerrainDistance d = motion::terrain_distance(flat, Vec3(1.0, -3.0, 0.25));
  EXPECT_NEAR(d.distance, 0.05, 1e-15);
  EXPECT_EQ(d.direction, Vec3::UnitZ());
  EXPECT_NEAR(motion::terrain_distance(flat, Vec3(0.0, 0.0, 0.15)).distance, -0.05, 1e-15)
      << "below: signed";
  EXPECT_TRUE(std::isinf(motion::terrain_distance(motion::Terrain::none(), Vec3::Zero()).distance));
}

TEST(TerrainDistance, ParkourEdgesMatchTheSimulatorsSolids) {
  const motion::MotionSpec spec =
      motion::load_motion_spec(std::string(MATO_DEPLOY_DIR) + "/motions/parkour.yaml",
                               std::string(MATO_DEPLOY_DIR) + "/robots");
  const double top = std::tan(spec.terrain.inclines[0].angle) * 0.5;  // the ramps' high edges
  // The ramps' high edges at the gap, their low edges, their sides, a point mid-ramp.
  const std::vector<Vec3> anchors{{0.9, 0.0, top},  {1.3, 0.1, top},  {0.4, 0.0, 0.0},
                                  {1.8, 0.0, 0.0},  {0.7, 0.5, 0.08}, {1.5, -0.5, 0.08},
                                  {0.6, 0.0, 0.06}, {1.1, 0.2, 0.0}};
  const int checked =
      expect_matches_solids(spec.terrain, points_around(anchors, 0.04, 60, 7), 3e-4);
  EXPECT_GT(checked, 150);
}

TEST(TerrainDistance, BoxesAndGapRimsMatchTheSimulatorsSolids) {
  motion::Terrain terrain = motion::Terrain::flat(0.0);
  terrain.gaps.push_back({{0.0, 0.5, -1.0, 1.0}});
  terrain.gaps.push_back({{0.4, 0.8, 0.5, 2.0}});  // overlapping: an L-shaped hole
  terrain.boxes.push_back({{1.0, 1.4, -0.3, 0.3}, 0.12});
  terrain.inclines.push_back({{-1.0, -0.5, -0.4, 0.4}, Vec3(-1.0, 0.0, 0.0), 0.3, 0.5});
  const std::vector<Vec3> anchors{{0.0, 0.0, 0.0},   {0.5, 0.2, 0.0},  {0.5, 0.5, 0.0},
                                  {0.8, 1.0, 0.0},   {1.0, 0.0, 0.12}, {1.4, 0.3, 0.12},
                                  {1.2, 0.3, 0.06},  {-0.5, 0.4, 0.1}, {-0.75, -0.4, 0.05},
                                  {0.25, 0.0, -0.02}};
  const int checked = expect_matches_solids(terrain, points_around(anchors, 0.04, 60, 11), 3e-4);
  EXPECT_GT(checked, 200);
}

}  // namespace
}  // namespace mato::sim
