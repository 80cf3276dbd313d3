#include <gtest/gtest.h>

#include "mato/motion/residuals.hpp"
#include "test_support.hpp"

namespace mato::motion {
namespace {

// Two 3-knot trajectories whose differences are Pythagorean, so every norm is known by hand.
std::pair<Trajectory, Trajectory> pair_of_trajectories() {
  Trajectory cen, wbd;
  for (int k = 0; k < 3; ++k) {
    TrajectoryKnot knot;
    knot.time = 0.01 * k;
    knot.com = Vec3(0.1 * k, 0.0, 0.3);
    knot.feet = LegVectors::Constant(0.2 * k);
    knot.h << 1.0, 2.0, 3.0, 0.5 * k, 0.0, 0.0;
    cen.knots.push_back(knot);
    wbd.knots.push_back(knot);
  }
  // CoM errors: |(3, 4, 0)| = 5, |(0, 0, 1)| = 1, 0.       -> 6 m
  wbd.knots[0].com += Vec3(3.0, 4.0, 0.0);
  wbd.knots[1].com += Vec3(0.0, 0.0, -1.0);
  // EE errors: knot 0 FR |(0, 3, 4)| = 5, HL |(1, 0, 0)| = 1; knot 2 FL |(2, 0, 0)| = 2 and
  // HR |(0, 0.6, 0.8)| = 1.                                  -> 9 m
  wbd.knots[0].feet.col(index(Leg::FR)) += Vec3(0.0, 3.0, 4.0);
  wbd.knots[0].feet.col(index(Leg::HL)) += Vec3(1.0, 0.0, 0.0);
  wbd.knots[2].feet.col(index(Leg::FL)) -= Vec3(2.0, 0.0, 0.0);
  wbd.knots[2].feet.col(index(Leg::HR)) += Vec3(0.0, 0.6, 0.8);
  // AM errors (h[3..5]): knot 1 |(0, 5, 12)| = 13, knot 2 |(8, 0, 6)| = 10 -> 23 kg m^2/s.
  wbd.knots[1].h.tail<3>() += Vec3(0.0, 5.0, 12.0);
  wbd.knots[2].h.tail<3>() += Vec3(8.0, 0.0, 6.0);
  // Linear momentum differences must not enter the AM residual.
  wbd.knots[0].h.head<3>() += Vec3(100.0, 0.0, 0.0);
  return {cen, wbd};
}

TEST(Residuals, MatchTheHandComputation) {
  const auto [cen, wbd] = pair_of_trajectories();
  const ConsensusResiduals r = consensus_residuals(cen, wbd);
  EXPECT_NEAR(r.com, 6.0, 1e-12);
  EXPECT_NEAR(r.ee, 9.0, 1e-12);
  EXPECT_NEAR(r.am, 23.0, 1e-12);
  EXPECT_DOUBLE_EQ(com_residual(cen, wbd), r.com);
  EXPECT_DOUBLE_EQ(ee_residual(cen, wbd), r.ee);
  EXPECT_DOUBLE_EQ(am_residual(cen, wbd), r.am);
  // Symmetric, and zero against itself.
  EXPECT_DOUBLE_EQ(consensus_residuals(wbd, cen).am, r.am);
  EXPECT_EQ(consensus_residuals(cen, cen).ee, 0.0);
}

// The trunk orientation residual: the geodesic angle per knot, whatever axis the trunks differ
// about and whichever sign the quaternions carry.
TEST(Residuals, OrientationIsTheSumOfGeodesicAngles) {
  auto [cen, wbd] = pair_of_trajectories();
  EXPECT_EQ(orientation_residual(cen, wbd), 0.0);  // the pair differs in nothing else
  auto set = [](TrajectoryKnot& k, const Quat& q) { k.q.segment<4>(3) = q.coeffs(); };
  const Quat turned(Eigen::AngleAxisd(0.3, Vec3(1.0, 2.0, 2.0) / 3.0));
  set(cen.knots[0], Quat::Identity());
  set(wbd.knots[0], turned);
  set(cen.knots[1], Quat(Eigen::AngleAxisd(3.0, Vec3::UnitZ())));
  set(wbd.knots[1],
      Quat(Eigen::AngleAxisd(-3.0, Vec3::UnitZ())));  // 2 pi - 6 = 0.283 rad the short way
  set(cen.knots[2], turned);
  set(wbd.knots[2], Quat(-turned.coeffs()));  // the same rotation
  const ConsensusResiduals r = consensus_residuals(cen, wbd);
  EXPECT_NEAR(r.orientation, 0.3 + (2.0 * M_PI - 6.0), 1e-12);
  EXPECT_DOUBLE_EQ(orientation_residual(wbd, cen), r.orientation);
}

TEST(Residuals, ArrayFormsAgree) {
  const auto [cen, wbd] = pair_of_trajectories();
  std::vector<Vec3> com_a, com_b;
  std::vector<LegVectors> feet_a, feet_b;
  for (std::size_t k = 0; k < cen.size(); ++k) {
    com_a.push_back(cen.knots[k].com);
    com_b.push_back(wbd.knots[k].com);
    feet_a.push_back(cen.knots[k].feet);
    feet_b.push_back(wbd.knots[k].feet);
  }
  EXPECT_NEAR(accumulated_error(com_a, com_b), 6.0, 1e-12);
  EXPECT_NEAR(accumulated_error(feet_a, feet_b), 9.0, 1e-12);
  com_b.pop_back();
  EXPECT_NE(test::message_of([&] { accumulated_error(com_a, com_b); }).find("3 knots against 2"),
            std::string::npos);
}

TEST(Residuals, TrajectoriesMustShareTheGrid) {
  auto [cen, wbd] = pair_of_trajectories();
  wbd.knots[1].time = 0.015;
  EXPECT_NE(test::message_of([&] {
              consensus_residuals(cen, wbd);
            }).find("knot 1 is at t = 0.01 s in CEN but 0.015"),
            std::string::npos);
  wbd.knots.pop_back();
  EXPECT_NE(test::message_of([&] { consensus_residuals(cen, wbd); }).find("3 knots, WBD has 2"),
            std::string::npos);
}

}  // namespace
}  // namespace mato::motion
