// The analytic dynamics derivatives against forward-mode automatic differentiation (ceres::Jet)
// through the library's own templated contact_dynamics and impulse_dynamics: no step size, so
// the agreement is checked to 1e-9 (the finite-difference tests stop at 1e-6).
#include <ceres/jet.h>

#include <random>

#include "mato/model/autodiff.hpp"
#include "mato/model/derivatives.hpp"
#include "test_derivatives_support.hpp"
#include "test_support.hpp"

namespace mato::model::test {
namespace {

constexpr int kNv = 18;  // the Mini Cheetah: one Jet direction per tangent / velocity dof
using Jet = ceres::Jet<double, kNv>;
using VecJ = VecXT<Jet>;

VecJ constant(const VecX& x) { return x.cast<Jet>(); }

// x + identity seed: d(x_i)/d(t_i) = 1.
VecJ seeded(const VecX& x) {
  VecJ out = constant(x);
  for (int i = 0; i < kNv; ++i) out[i].v[i] = 1.0;
  return out;
}

// q(t) = integrate(q, t), t = 0, seeded with the identity.
VecJ seeded_configuration(const ModelTpl<Jet>& model_j, const VecX& q) {
  return integrate(model_j, constant(q), seeded(VecX::Zero(kNv)), Jet(1.0));
}

MatX jacobian(const VecJ& y) {
  MatX out(y.size(), kNv);
  for (Eigen::Index r = 0; r < y.size(); ++r) out.row(r) = y[r].v.transpose();
  return out;
}

constexpr double kTol = 1e-9;

TEST(DerivativesAutodiff, ContactDynamicsWithBaumgarteMatchesJets) {
  const Robot& robot = mini_cheetah();
  const Model& m = robot.model;
  ASSERT_EQ(m.nv, kNv);
  const ModelTpl<Jet> model_j = m.cast<Jet>();
  DataTpl<Jet> data_j(model_j, 4);
  DerivativeData deriv(m, 4);
  const std::vector<FrameIndex> feet(robot.foot_frames.begin(), robot.foot_frames.end());
  std::mt19937 rng(31);
  const VecX q = bent_leg_configuration(m, robot.config.standing_joints, rng);
  const VecX v = random_vector(rng, m.nv, 1.5);
  const VecX tau = random_vector(rng, m.nv, 8.0);
  ContactOptions options;
  options.baumgarte_velocity = 10.0;
  contact_dynamics_derivatives(m, deriv, q, v, tau, feet, options);
  // d/dq
  VecJ ddq = contact_dynamics(model_j, data_j, seeded_configuration(model_j, q), constant(v),
                              constant(tau), feet, options);
  EXPECT_TRUE(near_fd(deriv.ddq_dq, jacobian(ddq), kTol));
  EXPECT_TRUE(near_fd(deriv.lambda_dq.topRows(12), jacobian(data_j.contact_forces()), kTol));
  // d/dv
  ddq = contact_dynamics(model_j, data_j, constant(q), seeded(v), constant(tau), feet, options);
  EXPECT_TRUE(near_fd(deriv.ddq_dv, jacobian(ddq), kTol));
  EXPECT_TRUE(near_fd(deriv.lambda_dv.topRows(12), jacobian(data_j.contact_forces()), kTol));
  // d/dtau
  ddq = contact_dynamics(model_j, data_j, constant(q), constant(v), seeded(tau), feet, options);
  EXPECT_TRUE(near_fd(deriv.ddq_dtau, jacobian(ddq), kTol));
  EXPECT_TRUE(near_fd(deriv.lambda_dtau.topRows(12), jacobian(data_j.contact_forces()), kTol));
}

TEST(DerivativesAutodiff, ImpulseDynamicsMatchesJets) {
  const Robot& robot = mini_cheetah();
  const Model& m = robot.model;
  const ModelTpl<Jet> model_j = m.cast<Jet>();
  DataTpl<Jet> data_j(model_j, 4);
  DerivativeData deriv(m, 4);
  const std::vector<FrameIndex> feet(robot.foot_frames.begin(), robot.foot_frames.begin() + 3);
  std::mt19937 rng(32);
  const VecX q = bent_leg_configuration(m, robot.config.standing_joints, rng);
  const VecX v = random_vector(rng, m.nv, 1.5);
  impulse_dynamics_derivatives(m, deriv, q, v, feet, 0.1);
  VecJ v_plus =
      impulse_dynamics(model_j, data_j, seeded_configuration(model_j, q), constant(v), feet, 0.1);
  EXPECT_TRUE(near_fd(deriv.v_plus_dq, jacobian(v_plus), kTol));
  EXPECT_TRUE(near_fd(deriv.lambda_dq.topRows(9), jacobian(data_j.contact_forces()), kTol));
  v_plus = impulse_dynamics(model_j, data_j, constant(q), seeded(v), feet, 0.1);
  EXPECT_TRUE(near_fd(deriv.v_plus_dv, jacobian(v_plus), kTol));
  EXPECT_TRUE(near_fd(deriv.lambda_dv.topRows(9), jacobian(data_j.contact_forces()), kTol));
}

}  // namespace
}  // namespace mato::model::test
