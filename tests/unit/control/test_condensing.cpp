// The structured condensing against the definition of (11): H~^A and G~^A built block by block
// from a general matrix exponential of each step, then P = G~^A' Q G~^A + R and
// q = G~^A' Q (H~^A x0 - x_ref) - R u_ref.
#include <random>

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "mato/control/condensing.hpp"
#include "test_support.hpp"

namespace mato::control {
namespace {

using namespace layout;

struct Discrete {
  MatX Hd, Gd;
};

Discrete exponential(const StepLinearization& lin, double dt) {
  MatX H, G;
  continuous_dynamics(lin, H, G);
  MatX M = MatX::Zero(kStateSize + kInputSize, kStateSize + kInputSize);
  M.topLeftCorner(kStateSize, kStateSize) = H * dt;
  M.topRightCorner(kStateSize, kInputSize) = G * dt;
  const MatX E = M.exp();
  return {E.topLeftCorner(kStateSize, kStateSize), E.topRightCorner(kStateSize, kInputSize)};
}

class CondensingTest : public ::testing::TestWithParam<int> {};

TEST_P(CondensingTest, EqualsTheDefinition) {
  const int n = GetParam();
  const double dt = 0.01;
  const model::Robot& robot = testing::mini_cheetah();
  model::Data data(robot.model);
  std::mt19937 rng(10 + n);
  std::uniform_real_distribution<double> u(-1.0, 1.0);

  std::vector<StepLinearization> steps(static_cast<std::size_t>(n));
  std::vector<CentroidalState> x_ref(steps.size());
  std::vector<CentroidalInput> u_ref(steps.size());
  for (auto& step : steps) {
    const Vec3 rpy(0.2 * u(rng), 0.2 * u(rng), 3 * u(rng));
    ConfigVector q = testing::standing_configuration(robot, rpy);
    for (int j = 0; j < kNumJoints; ++j) q[7 + j] += 0.2 * u(rng);
    const LegVectors feet =
        testing::make_knot(robot, 0, q, VelocityVector::Zero(), LegVectors::Zero(), {}).feet;
    linearize(robot.model, data, q, rpy, feet, step);
  }
  CentroidalState x0, Q;
  for (int i = 0; i < x0.size(); ++i) {
    x0[i] = u(rng);
    Q[i] = 1.0 + 100 * (u(rng) + 1.0);
  }
  x0.segment<3>(kGravity) = robot.model.gravity;
  Q.segment<3>(kGravity).setZero();
  CentroidalInput R;
  for (int i = 0; i < R.size(); ++i) R[i] = 1e-3 * (1.5 + u(rng));
  for (auto& x : x_ref)
    for (int i = 0; i < x.size(); ++i) x[i] = u(rng);
  for (auto& r : u_ref)
    for (int i = 0; i < r.size(); ++i) r[i] = 20 * u(rng);

  CentroidalCondenser condenser(n);
  MatX P(kInputSize * n, kInputSize * n);
  VecX q(kInputSize * n);
  condenser.condense(steps, dt, x0, x_ref, u_ref, Q, R, P, q);

  // Definition.
  const int nx = kStateSize, nu = kInputSize;
  MatX HA = MatX::Zero(nx * n, nx), GA = MatX::Zero(nx * n, nu * n);
  std::vector<Discrete> d;
  for (const auto& step : steps) d.push_back(exponential(step, dt));
  MatX Phi = MatX::Identity(nx, nx);
  for (int i = 0; i < n; ++i) {
    Phi = d[static_cast<std::size_t>(i)].Hd * Phi;
    HA.block(nx * i, 0, nx, nx) = Phi;
    for (int s = 0; s <= i; ++s) {
      MatX block = d[static_cast<std::size_t>(s)].Gd;
      for (int l = s + 1; l <= i; ++l) block = d[static_cast<std::size_t>(l)].Hd * block;
      GA.block(nx * i, nu * s, nx, nu) = block;
    }
  }
  VecX Qbig(nx * n), Rbig(nu * n), xr(nx * n), ur(nu * n);
  for (int i = 0; i < n; ++i) {
    Qbig.segment(nx * i, nx) = Q;
    Rbig.segment(nu * i, nu) = R;
    xr.segment(nx * i, nx) = x_ref[static_cast<std::size_t>(i)];
    ur.segment(nu * i, nu) = u_ref[static_cast<std::size_t>(i)];
  }
  const MatX P_def = GA.transpose() * Qbig.asDiagonal() * GA + MatX(Rbig.asDiagonal());
  const VecX q_def = GA.transpose() * Qbig.asDiagonal() * (HA * x0 - xr) - Rbig.cwiseProduct(ur);

  EXPECT_LT((P - P_def).cwiseAbs().maxCoeff(), 1e-9 * P_def.cwiseAbs().maxCoeff());
  EXPECT_LT((q - q_def).cwiseAbs().maxCoeff(), 1e-9 * q_def.cwiseAbs().maxCoeff());
  EXPECT_EQ((P - P.transpose()).cwiseAbs().maxCoeff(), 0.0);
  // Free response.
  for (int i = 0; i < n; ++i) {
    const VecX expected = HA.block(nx * i, 0, nx, nx) * x0;
    EXPECT_LT((condenser.free_response()[static_cast<std::size_t>(i + 1)] - expected)
                  .cwiseAbs()
                  .maxCoeff(),
              1e-10);
  }
}

INSTANTIATE_TEST_SUITE_P(Horizons, CondensingTest, ::testing::Values(1, 2, 5, 10));

}  // namespace
}  // namespace mato::control
