// The ID torques reproduce the commanded accelerations through common/model's forward
// dynamics (CRBA + Cholesky, with the contact forces as generalized forces) and, where the
// commanded motion keeps the feet still, through its contact dynamics (which then also returns
// the commanded forces).
#include <random>

#include <gtest/gtest.h>

#include "mato/control/inverse_dynamics.hpp"
#include "mato/model/algorithms.hpp"
#include "test_support.hpp"

namespace mato::control {
namespace {

TEST(InverseDynamics, ForwardDynamicsReproducesTheCommandedAccelerations) {
  const model::Robot& robot = testing::mini_cheetah();
  InverseDynamics id(robot.model, robot.foot_frames);
  model::Data data(robot.model);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  MatX J(3, robot.model.nv);
  for (int trial = 0; trial < 20; ++trial) {
    ConfigVector q =
        testing::standing_configuration(robot, Vec3(0.3 * u(rng), 0.3 * u(rng), 3 * u(rng)));
    for (int j = 0; j < kNumJoints; ++j) q[7 + j] += 0.3 * u(rng);
    VelocityVector v;
    for (int i = 0; i < v.size(); ++i) v[i] = u(rng);
    LegVectors f;
    for (int i = 0; i < f.size(); ++i) f.data()[i] = 30 * u(rng);
    f.row(2).array() += 30;
    if (trial % 3 == 0) f.col(trial % 4).setZero();  // a foot in the air
    JointVector a;
    for (int j = 0; j < kNumJoints; ++j) a[j] = 20 * u(rng);

    const JointVector tau = id.compute(q, v, f, a);
    EXPECT_LT(id.base_residual().norm(), 1e-9 * (1 + tau.norm()));
    // Generalized force of the joints and the contact forces: [0; tau] + sum J_j' f_j.
    VecX generalized = VecX::Zero(robot.model.nv);
    generalized.tail<kNumJoints>() = tau;
    model::forward_kinematics(robot.model, data, q);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      model::frame_point_jacobian(robot.model, data,
                                  robot.foot_frames[static_cast<std::size_t>(leg)], J);
      generalized += J.transpose() * f.col(leg);
    }
    const VecX ddq = model::forward_dynamics(robot.model, data, q, v, generalized);
    EXPECT_LT((ddq.tail<kNumJoints>() - a).cwiseAbs().maxCoeff(),
              1e-8 * (1 + a.cwiseAbs().maxCoeff()));
    EXPECT_LT((ddq - id.acceleration()).cwiseAbs().maxCoeff(),
              1e-8 * (1 + ddq.cwiseAbs().maxCoeff()));
    // And the momentum rate the MPC asked for.
    const MatX A = model::centroidal_momentum_matrix(robot.model, data, q);
    const Vec6 hdot = A * ddq + model::centroidal_momentum_bias(robot.model, data, q, v);
    const double m = model::total_mass(robot.model);
    EXPECT_LT((hdot.head<3>() - (f.rowwise().sum() + m * robot.model.gravity)).norm(),
              1e-8 * (1 + hdot.norm()));
  }
}

TEST(InverseDynamics, ContactDynamicsReturnsTheCommandedForcesWhenTheFeetStayStill) {
  const model::Robot& robot = testing::mini_cheetah();
  InverseDynamics id(robot.model, robot.foot_frames);
  model::Data data(robot.model);
  for (const Vec3& rpy : {Vec3(0, 0, 0), Vec3(0.1, 0.05, 1.0)}) {
    const ConfigVector q = testing::standing_configuration(robot, rpy);
    const LegVectors f = testing::balancing_forces(robot, q, {true, true, true, true});
    // At rest, zero accelerations keep the feet still: contact dynamics must give ddq = 0, f.
    const JointVector tau = id.compute(q, VelocityVector::Zero(), f, JointVector::Zero());
    VecX generalized = VecX::Zero(robot.model.nv);
    generalized.tail<kNumJoints>() = tau;
    const std::array<model::FrameIndex, kNumLegs> feet = robot.foot_frames;
    const VecX ddq = model::contact_dynamics(robot.model, data, q, VecX(VecX::Zero(robot.model.nv)),
                                             generalized, std::span<const model::FrameIndex>(feet));
    EXPECT_LT(ddq.cwiseAbs().maxCoeff(), 1e-8);
    const VecX lambda = data.contact_forces();
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_LT((lambda.segment<3>(3 * leg) - f.col(leg)).norm(), 1e-6) << leg;
    }
  }
}

}  // namespace
}  // namespace mato::control
