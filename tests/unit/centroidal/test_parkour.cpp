// The shipped "parkour" (ramps and a gap, landing waypoints) on both robots.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mato::centroidal {
namespace {

// The shipped parkour asks more of the legs than the default kinematic box and force limit
// allow: taking off up ramp 1 towards the gap, the ramp's normal pushes the trunk backwards, so
// with mu = 0.6 forward thrust is at most 0.32 of the normal force, and the 0.4 s stance must
// turn a 1.7 m/s landing into a 2 m/s take-off while the CoM stays over the feet. Ipopt reports
// it locally infeasible with the defaults (docs/centroidal.md); these limits make it feasible.
CentroidalOptions parkour_options() {
  CentroidalOptions options = test::test_options();
  options.constraints.box_half_extent = Vec3(0.225, 0.10, 0.15);
  options.constraints.max_normal_force_factor = 3.0;
  return options;
}

class ShippedParkour : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedParkour, SolvesPhysicallyThroughItsWaypoints) {
  const CentroidalProblem p = test::problem(GetParam());
  const CentroidalResult result = test::solve_and_check(GetParam(), parkour_options());
  // Every stance phase stands on a surface: the ramps in the second and third, never the gap.
  for (const CentroidalKnot& k : result.trajectory.knots)
    for (int j = 0; j < kNumLegs; ++j)
      if (k.contacts[static_cast<std::size_t>(j)]) {
        EXPECT_FALSE(k.feet(0, j) > 0.9 && k.feet(0, j) < 1.3)
            << "foot in the gap at t = " << k.time;
      }
  const CentroidalKnot& on_ramp = result.trajectory.knots[80];
  EXPECT_NEAR(p.spec.terrain.normal(on_ramp.feet(0, 0), on_ramp.feet(1, 0)).x(),
              -std::sin(0.2617993877991494), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Centroidal, ShippedParkour, ::testing::Values("parkour", "parkour_a1"));

}  // namespace
}  // namespace mato::centroidal
