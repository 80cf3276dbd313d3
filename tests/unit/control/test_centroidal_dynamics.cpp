// The linearized full centroidal dynamics (eqs. 5-10) against the model and against a general
// matrix exponential.
#include <random>

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "mato/control/centroidal_dynamics.hpp"
#include "mato/control/orientation.hpp"
#include "test_support.hpp"

namespace mato::control {
namespace {

using namespace layout;

struct Sample {
  ConfigVector q;
  Vec3 rpy;
  LegVectors feet;
};

Sample random_sample(std::mt19937& rng) {
  const model::Robot& robot = testing::mini_cheetah();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Sample s;
  s.rpy = Vec3(0.3 * u(rng), 0.3 * u(rng), 3.0 * u(rng));
  s.q = testing::standing_configuration(robot, s.rpy, 0.25 + 0.05 * u(rng));
  s.q.head<2>() << u(rng), u(rng);
  for (int j = 0; j < kNumJoints; ++j) s.q[7 + j] += 0.3 * u(rng);
  s.feet = testing::make_knot(robot, 0, s.q, VelocityVector::Zero(), LegVectors::Zero(), {}).feet;
  return s;
}

TEST(CentroidalDynamics, TransformedCmmsMapMomentumToBaseCoordinateRates) {
  const model::Robot& robot = testing::mini_cheetah();
  model::Data data(robot.model);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Sample s = random_sample(rng);
    StepLinearization lin;
    linearize(robot.model, data, s.q, s.rpy, s.feet, lin);
    VelocityVector v;
    for (int i = 0; i < v.size(); ++i) v[i] = u(rng);
    const Vec6 h = model::centroidal_momentum(robot.model, data, s.q, v);
    // eq. (7): dq_b/dt = A~_h h - A~_j qd_j, and dq_b/dt = [dp/dt; W omega] (eq. 5).
    Vec6 qb_rate;
    qb_rate << v.head<3>(), rpy_rate_from_angular_velocity(s.rpy) * v.segment<3>(3);
    EXPECT_LT((lin.Ah * h - lin.Aj * v.tail<kNumJoints>() - qb_rate).norm(),
              1e-9 * (1 + qb_rate.norm()));
    // Force block: sum of forces, and moments about the model's CoM at q.
    LegVectors f;
    for (int i = 0; i < f.size(); ++i) f.data()[i] = 50 * u(rng);
    Vec6 wrench = Vec6::Zero();
    const Vec3 com = model::center_of_mass(robot.model, data, s.q);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      wrench.head<3>() += f.col(leg);
      wrench.tail<3>() += (s.feet.col(leg) - com).cross(Vec3(f.col(leg)));
    }
    const Eigen::Map<const Eigen::Matrix<double, 12, 1>> f_vec(f.data());
    EXPECT_LT((lin.F * f_vec - wrench).norm(), 1e-9 * wrench.norm());
    EXPECT_NEAR(lin.mass, model::total_mass(robot.model), 1e-12);
  }
}

TEST(CentroidalDynamics, ExactDiscretizationEqualsTheMatrixExponential) {
  const model::Robot& robot = testing::mini_cheetah();
  model::Data data(robot.model);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double dt : {0.002, 0.01, 0.026, 0.1}) {
    const Sample s = random_sample(rng);
    StepLinearization lin;
    linearize(robot.model, data, s.q, s.rpy, s.feet, lin);
    MatX H, G, Hd, Gd;
    continuous_dynamics(lin, H, G);
    discrete_dynamics(lin, dt, Hd, Gd);
    MatX M = MatX::Zero(kStateSize + kInputSize, kStateSize + kInputSize);
    M.topLeftCorner(kStateSize, kStateSize) = H * dt;
    M.topRightCorner(kStateSize, kInputSize) = G * dt;
    const MatX E = M.exp();
    const double scale = 1.0 + E.cwiseAbs().maxCoeff();
    EXPECT_LT((E.topLeftCorner(kStateSize, kStateSize) - Hd).cwiseAbs().maxCoeff(), 1e-12 * scale)
        << dt;
    EXPECT_LT((E.topRightCorner(kStateSize, kInputSize) - Gd).cwiseAbs().maxCoeff(), 1e-12 * scale)
        << dt;
    // The structured step equals the matrices.
    CentroidalState x, next;
    CentroidalInput in;
    for (int i = 0; i < x.size(); ++i) x[i] = u(rng);
    for (int i = 0; i < in.size(); ++i) in[i] = 10 * u(rng);
    discrete_step(lin, dt, x, in, next);
    const VecX expected = Hd * x + Gd * in;
    EXPECT_LT((next - expected).cwiseAbs().maxCoeff(),
              1e-12 * (1 + expected.cwiseAbs().maxCoeff()));
  }
}

TEST(CentroidalDynamics, StateOfARobotStateUnwrapsTheYaw) {
  const model::Robot& robot = testing::mini_cheetah();
  model::Data data(robot.model);
  const ConfigVector q = testing::standing_configuration(robot, Vec3(0.0, 0.1, -3.0));
  VelocityVector v = VelocityVector::Zero();
  v[5] = 1.0;
  CentroidalState x;
  centroidal_state(robot.model, data, q, v, Vec3(0, 0, 3.2), x);
  EXPECT_NEAR(x[kBaseOrientation + 2], 2 * std::numbers::pi - 3.0, 1e-9);
  EXPECT_NEAR(x[kBaseOrientation + 1], 0.1, 1e-9);
  EXPECT_LT((x.segment<6>(kMomentum) - model::centroidal_momentum(robot.model, data, q, v)).norm(),
            1e-12);
  EXPECT_LT((x.segment<3>(kGravity) - robot.model.gravity).norm(), 0.0 + 1e-15);
}

}  // namespace
}  // namespace mato::control
