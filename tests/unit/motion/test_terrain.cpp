#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "mato/motion/terrain.hpp"
#include "test_support.hpp"

namespace mato::motion {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void expect_vec_near(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_NEAR((a - b).norm(), 0.0, tol)
      << "got " << a.transpose() << ", expected " << b.transpose();
}

TEST(Terrain, FlatGround) {
  const Terrain t = Terrain::flat(0.3);
  EXPECT_TRUE(t.supported(12.0, -7.0));
  EXPECT_DOUBLE_EQ(t.height(12.0, -7.0), 0.3);
  expect_vec_near(t.normal(1.0, 2.0), Vec3::UnitZ());
  EXPECT_EQ(t.height_gradient(1.0, 2.0), Eigen::Vector2d::Zero());
}

TEST(Terrain, RampOfKnownSlope) {
  const double a = 0.3;  // rad
  Terrain t = Terrain::flat();
  t.inclines.push_back(TerrainIncline{{1.0, 2.0, -1.0, 1.0}, Vec3(1.0, 0.0, 0.1), a, 0.0});
  // Hand computation: z = 0.1 + tan(0.3) * (1.5 - 1.0) at x = 1.5.
  EXPECT_NEAR(t.height(1.5, 0.2), 0.1 + 0.30933624960962325 * 0.5, 1e-15);
  expect_vec_near(t.normal(1.5, 0.2), Vec3(-std::sin(a), 0.0, std::cos(a)));
  EXPECT_NEAR(t.height_gradient(1.5, 0.2).x(), std::tan(a), 1e-14);
  EXPECT_NEAR(t.height_gradient(1.5, 0.2).y(), 0.0, 1e-15);
  // Outside the ramp's rectangle the ground is back.
  EXPECT_DOUBLE_EQ(t.height(2.5, 0.0), 0.0);
  expect_vec_near(t.normal(2.5, 0.0), Vec3::UnitZ());
}

TEST(Terrain, RampHeadingTurnsTheNormal) {
  const double a = 0.25;
  Terrain t = Terrain::none();
  t.inclines.push_back(
      TerrainIncline{{-1.0, 1.0, -1.0, 1.0}, Vec3::Zero(), a, 0.5 * std::numbers::pi});
  expect_vec_near(t.normal(0.2, 0.3), Vec3(0.0, -std::sin(a), std::cos(a)));
  EXPECT_NEAR(t.height(0.2, 0.3), std::tan(a) * 0.3, 1e-15);  // rises along +y only
}

TEST(Terrain, NormalIsPerpendicularToTheSurfaceByFiniteDifferences) {
  Terrain t = Terrain::none();
  t.inclines.push_back(TerrainIncline{{-2.0, 2.0, -2.0, 2.0}, Vec3(0.1, -0.2, 0.3), 0.4, 2.2});
  const double x = 0.3, y = 0.7, e = 1e-5;
  const double z = t.height(x, y);
  const Vec3 along_x(2 * e, 0.0, t.height(x + e, y) - t.height(x - e, y));
  const Vec3 along_y(0.0, 2 * e, t.height(x, y + e) - t.height(x, y - e));
  const Vec3 n = t.normal(x, y);
  EXPECT_NEAR(n.norm(), 1.0, 1e-15);
  EXPECT_NEAR(n.dot(along_x.normalized()), 0.0, 1e-9);
  EXPECT_NEAR(n.dot(along_y.normalized()), 0.0, 1e-9);
  EXPECT_GT(n.z(), 0.0);
  EXPECT_NEAR(t.height_gradient(x, y).x(), along_x.z() / (2 * e), 1e-9);
  EXPECT_NEAR(t.height_gradient(x, y).y(), along_y.z() / (2 * e), 1e-9);
  EXPECT_NEAR(z, 0.3 + std::tan(0.4) * ((0.3 - 0.1) * std::cos(2.2) + (0.7 + 0.2) * std::sin(2.2)),
              1e-15);
}

TEST(Terrain, BoxTopsAndTheHighestSurfaceWins) {
  Terrain t = Terrain::flat(0.0);
  t.boxes.push_back(TerrainBox{{0.0, 1.0, 0.0, 1.0}, 0.2});
  t.boxes.push_back(TerrainBox{{0.5, 0.7, 0.5, 0.7}, 0.35});  // a step on the box
  t.boxes.push_back(TerrainBox{{3.0, 4.0, 0.0, 1.0}, -0.1});  // sunk below the ground: ground wins
  EXPECT_DOUBLE_EQ(t.height(0.2, 0.2), 0.2);
  EXPECT_DOUBLE_EQ(t.height(0.6, 0.6), 0.35);
  EXPECT_DOUBLE_EQ(t.height(1.0, 1.0), 0.2);  // rectangles are closed
  EXPECT_DOUBLE_EQ(t.height(1.0001, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(t.height(3.5, 0.5), 0.0);
  expect_vec_near(t.normal(0.6, 0.6), Vec3::UnitZ());
}

TEST(Terrain, GapsHaveNoSupportUnlessSomethingSpansThem) {
  Terrain t = Terrain::flat(0.0);
  t.gaps.push_back(TerrainGap{{1.0, 2.0, -5.0, 5.0}});
  t.boxes.push_back(TerrainBox{{1.4, 1.6, -0.2, 0.2}, 0.05});  // a stepping stone in the gap
  EXPECT_FALSE(t.supported(1.2, 0.0));
  EXPECT_EQ(t.height(1.2, 0.0), -kInf);
  expect_vec_near(t.normal(1.2, 0.0), Vec3::UnitZ());
  EXPECT_EQ(t.height_gradient(1.2, 0.0), Eigen::Vector2d::Zero());
  EXPECT_TRUE(t.supported(1.5, 0.0));
  EXPECT_DOUBLE_EQ(t.height(1.5, 0.0), 0.05);
  EXPECT_DOUBLE_EQ(t.height(2.1, 0.0), 0.0);
  EXPECT_FALSE(Terrain::none().supported(0.0, 0.0));
  EXPECT_EQ(Terrain::none().height(0.0, 0.0), -kInf);
}

TEST(Terrain, FootCenterSitsOneRadiusOffTheSurface) {
  Terrain t = Terrain::none();
  const TerrainIncline ramp{{-1.0, 1.0, -1.0, 1.0}, Vec3(0.0, 0.0, 0.2), 0.3, 0.0};
  t.inclines.push_back(ramp);
  const double r = 0.02;
  const Vec3 c = t.foot_center(0.4, 0.1, r);
  const Vec3 contact(0.4, 0.1, t.height(0.4, 0.1));
  // Distance of the centre from the plane n . (p - origin) = 0 is the radius.
  EXPECT_NEAR(ramp.normal().dot(c - ramp.origin), r, 1e-15);
  EXPECT_NEAR((c - contact).norm(), r, 1e-15);
  EXPECT_NE(test::message_of([&] { t.foot_center(5.0, 0.0, r); }).find("no support"),
            std::string::npos);
}

}  // namespace
}  // namespace mato::motion
