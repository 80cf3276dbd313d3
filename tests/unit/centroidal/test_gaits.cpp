// The shipped gaits (trot, rotary canter on both robots) solve to Ipopt success and are physical.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mato::centroidal {
namespace {

class ShippedGait : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedGait, SolvesPhysicallyToItsTargets) {
  const CentroidalResult result = test::solve_and_check(GetParam(), test::test_options());
  // The canters start at 1 m/s and cover 1 m in 1 s; the trot 0.4 m in 1.2 s.
  const auto& knots = result.trajectory.knots;
  const double distance = knots.back().com.x() - knots.front().com.x();
  EXPECT_NEAR(distance, GetParam() == "trot" ? 0.4 : 1.0, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Centroidal, ShippedGait, ::testing::Values("trot", "canter", "canter_a1"));

}  // namespace
}  // namespace mato::centroidal
