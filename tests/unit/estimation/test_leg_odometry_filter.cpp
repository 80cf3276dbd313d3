// The linear Kalman filter on its own: exact integration of the process model, covariance
// properties, and what each measurement pulls on.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "mato/estimation/leg_odometry_filter.hpp"

namespace mato::estimation {
namespace {

using Legs = LegOdometryFilter::Legs;
using Trust = LegOdometryFilter::Trust;

Legs square_feet(const Vec3& base, double height) {
  Legs feet;
  const std::array<Vec3, 4> offsets = {Vec3(0.19, -0.115, 0), Vec3(0.19, 0.115, 0),
                                       Vec3(-0.19, -0.115, 0), Vec3(-0.19, 0.115, 0)};
  for (std::size_t l = 0; l < feet.size(); ++l)
    feet[l] = Vec3(base.x(), base.y(), height) + offsets[l];
  return feet;
}

TEST(LegOdometryFilter, PredictionIntegratesConstantAccelerationExactly) {
  LegOdometryFilter filter(LegOdometryConfig{});
  const Vec3 p0(0.1, -0.2, 0.3), v0(0.5, 0.0, 1.0), a(0.2, -0.1, -9.81);
  filter.reset(p0, v0, square_feet(p0, 0.0));
  const double dt = 0.002;
  for (int k = 0; k < 250; ++k) filter.predict(a, dt, Trust{});
  const double t = 0.5;
  EXPECT_TRUE(filter.position().isApprox(p0 + v0 * t + 0.5 * a * t * t, 1e-12));
  EXPECT_TRUE(filter.velocity().isApprox(v0 + a * t, 1e-12));
  EXPECT_TRUE(filter.foot(2).isApprox(square_feet(p0, 0.0)[2], 1e-15));  // feet do not move
}

TEST(LegOdometryFilter, CovarianceStaysSymmetricPositiveDefinite) {
  LegOdometryFilter filter(LegOdometryConfig{});
  const Vec3 p(0, 0, 0.29);
  filter.reset(p, Vec3::Zero(), square_feet(p, 0.0195));
  Legs offsets, velocities;
  for (std::size_t l = 0; l < 4; ++l) {
    offsets[l] = square_feet(p, 0.0195)[l] - p;
    velocities[l].setZero();
  }
  for (int k = 0; k < 500; ++k) {
    const Trust trust = {1.0, k % 2 ? 0.0 : 1.0, 0.5, 1.0};
    filter.predict(Vec3(0, 0, 0), 0.002, trust);
    filter.correct(offsets, velocities, trust);
  }
  const auto& P = filter.covariance();
  EXPECT_LT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_GT(
      Eigen::SelfAdjointEigenSolver<LegOdometryFilter::Covariance>(P).eigenvalues().minCoeff(),
      0.0);
}

TEST(LegOdometryFilter, StanceFeetPinTheBaseHeightAndVelocity) {
  // The base starts 5 cm too high and drifting at 0.3 m/s; exact stance measurements of a robot
  // at rest at 0.29 m bring both back.
  LegOdometryConfig config;
  config.foot_radius = 0.0195;
  LegOdometryFilter filter(config);
  const Vec3 truth(0, 0, 0.29);
  const Legs feet = square_feet(truth, 0.0195);
  filter.reset(truth + Vec3(0, 0, 0.05), Vec3(0.3, 0, 0),
               square_feet(truth + Vec3(0, 0, 0.05), 0.0695), 0.1, 1.0);
  Legs offsets, velocities;
  for (std::size_t l = 0; l < 4; ++l) {
    offsets[l] = feet[l] - truth;
    velocities[l].setZero();
  }
  const Trust stance = {1, 1, 1, 1};
  for (int k = 0; k < 500; ++k) {
    filter.predict(Vec3::Zero(), 0.002, stance);
    filter.correct(offsets, velocities, stance);
  }
  EXPECT_NEAR(filter.position().z(), 0.29, 1e-4);
  EXPECT_LT(filter.velocity().norm(), 1e-3);
}

TEST(LegOdometryFilter, SwingFootFollowsTheKinematicsAndDoesNotMoveTheBase) {
  LegOdometryConfig config;
  config.foot_radius = 0.0195;
  LegOdometryFilter filter(config);
  const Vec3 truth(0, 0, 0.29);
  Legs feet = square_feet(truth, 0.0195);
  filter.reset(truth, Vec3::Zero(), feet, 0.001, 0.01);
  Legs offsets, velocities;
  for (std::size_t l = 0; l < 4; ++l) {
    offsets[l] = feet[l] - truth;
    velocities[l].setZero();
  }
  offsets[1] += Vec3(0.0, 0.0, 0.08);    // FL lifted 8 cm
  velocities[1] = Vec3(0.0, 0.0, -2.0);  // and moving: its leg velocity says nothing of the base
  const Trust trust = {1, 0, 1, 1};
  for (int k = 0; k < 200; ++k) {
    filter.predict(Vec3::Zero(), 0.002, trust);
    filter.correct(offsets, velocities, trust);
  }
  EXPECT_NEAR(filter.foot(1).z(), 0.0195 + 0.08, 1e-3);
  EXPECT_NEAR(filter.position().z(), 0.29, 1e-3);
  EXPECT_LT(filter.velocity().norm(), 0.01);
}

TEST(LegOdometryFilter, ConfigFromYamlNamesBadFields) {
  const LegOdometryConfig parsed = parse_leg_odometry_config(
      YamlNode::load_string("acceleration_noise: 1.5\nuse_foot_height: false\n", "f.yaml"),
      LegOdometryConfig{});
  EXPECT_EQ(parsed.acceleration_noise, 1.5);
  EXPECT_FALSE(parsed.use_foot_height);
  try {
    parse_leg_odometry_config(YamlNode::load_string("foot_height_noise: -1\n", "f.yaml"),
                              LegOdometryConfig{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("foot_height_noise"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mato::estimation
