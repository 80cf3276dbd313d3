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

// A trotting-speed base (0.5 m/s, level) on three standing feet and one that slides along under
// it (a landing foot skidding): that foot's kinematics say the base stands still. Returns the
// filter after 0.5 s of exact measurements of that motion.
LegOdometryFilter run_with_one_foot_sliding(double slip_gate) {
  LegOdometryConfig config;
  config.foot_radius = 0.0195;
  config.slip_gate = slip_gate;
  LegOdometryFilter filter(config);
  const Vec3 p0(0, 0, 0.29), v(0.5, 0, 0);
  const Legs feet0 = square_feet(p0, 0.0195);
  filter.reset(p0, v, feet0, 0.001, 0.01);
  const Trust stance = {1, 1, 1, 1};
  const double dt = 0.002;
  for (int k = 1; k <= 250; ++k) {
    const Vec3 p = p0 + v * (k * dt);
    Legs offsets, velocities;
    for (std::size_t l = 0; l < 4; ++l) {
      offsets[l] = feet0[l] - p;
      velocities[l] = v;  // a standing foot: the base moves at v relative to it
    }
    offsets[0] = feet0[0] - p0;    // FR slides with the base
    velocities[0] = Vec3::Zero();  // so its leg says the base is still
    filter.predict(Vec3::Zero(), dt, stance);
    filter.correct(offsets, velocities, stance);
  }
  return filter;
}

TEST(LegOdometryFilter, SlipGateKeepsASlidingFootFromDraggingTheVelocity) {
  const LegOdometryFilter ungated = run_with_one_foot_sliding(0.0);
  const LegOdometryFilter gated = run_with_one_foot_sliding(3.0);
  // Without the gate the sliding foot is one of four equal voices: a quarter of its 0.5 m/s
  // error ends in the estimate. With it, the estimate stays with the other three feet.
  EXPECT_GT(ungated.velocity().x(), 0.3);
  EXPECT_LT(ungated.velocity().x(), 0.45);
  EXPECT_NEAR(gated.velocity().x(), 0.5, 0.005);
  EXPECT_NEAR(gated.position().x(), 0.25, 0.005);  // 0.5 s at 0.5 m/s from x = 0
  EXPECT_GT(gated.slip_scale()[0], 100.0);
  for (int leg = 1; leg < 4; ++leg) EXPECT_EQ(gated.slip_scale()[leg], 1.0) << leg;
  for (int leg = 0; leg < 4; ++leg) EXPECT_EQ(ungated.slip_scale()[leg], 1.0) << leg;
}

TEST(LegOdometryFilter, SlipGateChangesNothingWhenNoFootSlips) {
  // Exact measurements of a robot at rest: every innovation is tiny, so a gate leaves the
  // filter bit for bit as without one.
  auto run = [](double gate) {
    LegOdometryConfig config;
    config.foot_radius = 0.0195;
    config.slip_gate = gate;
    LegOdometryFilter filter(config);
    const Vec3 truth(0, 0, 0.29);
    filter.reset(truth + Vec3(0, 0, 0.01), Vec3(0.02, 0, 0), square_feet(truth, 0.0195), 0.01, 0.1);
    Legs offsets, velocities;
    for (std::size_t l = 0; l < 4; ++l) {
      offsets[l] = square_feet(truth, 0.0195)[l] - truth;
      velocities[l].setZero();
    }
    const Trust trust = {1, 1, 0.5, 1};
    for (int k = 0; k < 200; ++k) {
      filter.predict(Vec3::Zero(), 0.002, trust);
      filter.correct(offsets, velocities, trust);
    }
    return filter.state();
  };
  EXPECT_EQ(run(0.0), run(3.0));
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
  try {
    parse_leg_odometry_config(YamlNode::load_string("slip_gate: -2\n", "f.yaml"),
                              LegOdometryConfig{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("slip_gate"), std::string::npos) << e.what();
  }
  EXPECT_EQ(parse_leg_odometry_config(YamlNode::load_string("slip_gate: 3\n", "f.yaml"),
                                      LegOdometryConfig{})
                .slip_gate,
            3.0);
}

}  // namespace
}  // namespace mato::estimation
