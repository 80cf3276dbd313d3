// The solids built for the collision engine have exactly the terrain's surface.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/sim/terrain_solids.hpp"

namespace mato::sim {
namespace {

void expect_same_surface(const motion::Terrain& terrain, const TerrainSolids& solids, double x0,
                         double x1, double y0, double y1) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1);
  int supported = 0;
  for (int k = 0; k < 20000; ++k) {
    const double x = ux(rng), y = uy(rng);
    const double expected = terrain.height(x, y);
    const double got = solids_height(solids, x, y);
    if (std::isinf(expected)) {
      EXPECT_TRUE(std::isinf(got) && got < 0) << "(" << x << ", " << y << ") should be open";
    } else {
      ++supported;
      EXPECT_NEAR(got, expected, 1e-12) << "(" << x << ", " << y << ")";
    }
  }
  EXPECT_GT(supported, 1000);
}

TEST(TerrainSolids, ParkourCourseHasTheSpecsSurface) {
  const motion::MotionSpec spec =
      motion::load_motion_spec(std::string(MATO_DEPLOY_DIR) + "/motions/parkour.yaml",
                               std::string(MATO_DEPLOY_DIR) + "/robots");
  const TerrainSolids solids = terrain_solids(spec.terrain, 1.0, 100.0);
  EXPECT_FALSE(solids.half_space.has_value()) << "the gap needs a tiled ground";
  EXPECT_EQ(solids.prisms.size(), 2u);
  expect_same_surface(spec.terrain, solids, -1.0, 3.0, -2.5, 2.5);
  // The gap is open between the ramps, outside their rectangles.
  EXPECT_TRUE(std::isinf(solids_height(solids, 1.1, 1.0)));
}

TEST(TerrainSolids, BoxesInclinesAndOverlappingGaps) {
  motion::Terrain terrain = motion::Terrain::flat(0.1);
  terrain.gaps.push_back({{0.0, 1.0, -1.0, 1.0}});
  terrain.gaps.push_back({{0.5, 2.0, 0.5, 3.0}});            // overlaps the first
  terrain.boxes.push_back({{0.2, 0.4, -0.2, 0.2}, 0.3});     // over the gap: still supports
  terrain.boxes.push_back({{-1.0, -0.5, -0.5, 0.5}, 0.05});  // below the ground: ground wins
  motion::TerrainIncline ramp;
  ramp.area = {-2.0, -1.2, -1.0, 1.0};
  ramp.origin = Vec3(-2.0, 0.0, 0.1);
  ramp.angle = 0.3;
  ramp.heading = 0.7;  // not along an axis: a prism, not a rotated box
  terrain.inclines.push_back(ramp);
  const TerrainSolids solids = terrain_solids(terrain, 0.5, 50.0);
  expect_same_surface(terrain, solids, -3.0, 3.0, -2.0, 4.0);
  for (const SolidPrism& p : solids.prisms) {
    for (const Vec3& corner : p.top) EXPECT_GT(corner.z(), p.bottom);
    EXPECT_LE(p.bottom, 0.1 - 0.5 + 1e-12) << "reaches down to the ground";
  }
}

TEST(TerrainSolids, FlatAndNone) {
  const TerrainSolids flat = terrain_solids(motion::Terrain::flat(-0.2), 1.0, 10.0);
  ASSERT_TRUE(flat.half_space.has_value());
  EXPECT_DOUBLE_EQ(*flat.half_space, -0.2);
  EXPECT_EQ(flat.size(), 1);
  EXPECT_EQ(terrain_solids(motion::Terrain::none(), 1.0, 10.0).size(), 0);
}

TEST(TerrainSolids, RefusesDegenerateShapes) {
  motion::Terrain terrain = motion::Terrain::flat();
  terrain.boxes.push_back({{0.0, 0.0, 0.0, 1.0}, 0.2});
  EXPECT_THROW(terrain_solids(terrain, 1.0, 10.0), Error);
  terrain = motion::Terrain::flat();
  motion::TerrainIncline wall;
  wall.area = {0, 1, 0, 1};
  wall.angle = M_PI / 2;
  terrain.inclines.push_back(wall);
  EXPECT_THROW(terrain_solids(terrain, 1.0, 10.0), Error);
  EXPECT_THROW(terrain_solids(motion::Terrain::flat(), 0.0, 10.0), Error);
}

}  // namespace
}  // namespace mato::sim
