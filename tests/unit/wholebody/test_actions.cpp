// Derivatives of the whole-body pieces against finite differences on the state manifold:
// integrate / difference Jacobians, the centroidal momentum derivatives, and the contact,
// flight, impulse and terminal action models (dynamics and cost gradients).
#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "mato/core/error.hpp"
#include "mato/model/algorithms.hpp"
#include "mato/wholebody/centroidal_derivatives.hpp"
#include "mato/wholebody/flight_step.hpp"
#include "mato/wholebody/semi_implicit_euler.hpp"
#include "mato/wholebody/wholebody_actions.hpp"
#include "test_support.hpp"

namespace mato::wholebody {
namespace {

using test::mini_cheetah;
using test::relative_error;

using test::shared_model;

TEST(MultibodyState, IntegrateAndDifferenceJacobiansMatchFiniteDifferences) {
  const auto state = std::make_shared<MultibodyState>(shared_model());
  std::mt19937 rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    const VecX x = test::random_state(mini_cheetah(), rng, 0.3);
    VecX dx = test::random_state(mini_cheetah(), rng, 0.5);
    dx = state->difference(state->neutral(), dx);  // a large tangent vector (rotation ~ 1 rad)
    MatX Jx(36, 36), Jd(36, 36);
    state->integrate_jacobians(x, dx, Jx, Jd);
    const MatX Jx_fd = test::manifold_jacobian(
        *state, *state, x, [&](const VecX& y) { return state->integrate(y, dx); });
    ocp::VectorState tangent(36);
    const MatX Jd_fd = test::manifold_jacobian(
        tangent, *state, dx, [&](const VecX& d) { return state->integrate(x, d); });
    EXPECT_LT(relative_error(Jx, Jx_fd), 1e-7);
    EXPECT_LT(relative_error(Jd, Jd_fd), 1e-7);

    const VecX x1 = state->integrate(x, dx);
    MatX J0(36, 36), J1(36, 36);
    state->difference_jacobians(x, x1, J0, J1);
    const MatX J0_fd = test::manifold_jacobian(
        *state, tangent, x, [&](const VecX& y) { return state->difference(y, x1); });
    const MatX J1_fd = test::manifold_jacobian(
        *state, tangent, x1, [&](const VecX& y) { return state->difference(x, y); });
    EXPECT_LT(relative_error(J0, J0_fd), 1e-7);
    EXPECT_LT(relative_error(J1, J1_fd), 1e-7);
  }
}

TEST(CentroidalDerivatives, MatchFiniteDifferencesOfTheMomentum) {
  const model::Model& m = *shared_model();
  const auto state = std::make_shared<MultibodyState>(shared_model());
  model::Data data(m);
  MomentumDerivativeData work(m);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 5; ++trial) {
    const VecX x = test::random_state(mini_cheetah(), rng, 0.4);
    const VecX q = x.head(m.nq);
    const VecX v = x.tail(m.nv);
    MatX dh_dq(6, m.nv), dh_dv(6, m.nv);
    centroidal_momentum_derivatives(m, data, work, q, v, dh_dq, dh_dv);
    // FD of h(q (+) d, v) along the configuration tangent.
    MatX fd(6, m.nv);
    model::Data scratch(m);
    for (int i = 0; i < m.nv; ++i) {
      VecX d = VecX::Zero(m.nv);
      d[i] = 1e-6;
      const Vec6 up = model::centroidal_momentum(m, scratch, model::integrate(m, q, d, 1.0), v);
      d[i] = -1e-6;
      const Vec6 down = model::centroidal_momentum(m, scratch, model::integrate(m, q, d, 1.0), v);
      fd.col(i) = (up - down) / 2e-6;
    }
    EXPECT_LT(relative_error(dh_dq, fd), 1e-6) << "trial " << trial << "\n" << dh_dq - fd;
    EXPECT_LT(relative_error(dh_dv, model::centroidal_momentum_matrix(m, scratch, q)), 1e-12);
    // The translation columns vanish exactly; the rest does not (the test can fail).
    EXPECT_EQ(dh_dq.leftCols<3>().norm(), 0.0);
    EXPECT_GT(dh_dq.rightCols(m.nv - 3).norm(), 0.1);
  }
}

// A knot cost with every term active (test_support.hpp).
KnotCost busy_cost(KnotKind kind, const motion::ContactSet& stance, std::mt19937& rng) {
  return KnotCost(shared_model(), mini_cheetah().foot_frames,
                  test::busy_cost_settings(kind, stance, rng));
}

StanceFeet feet_of(const motion::ContactSet& contacts) {
  return test::stance_feet_at_stand(mini_cheetah(), contacts, Vec3(0.01, -0.02, 0.005));
}

// Checks Fx, Fu, Lx, Lu of a model at (x, u) against finite differences.
void check_model(const ocp::ActionModel& model, const VecX& x, const VecX& u, double tol) {
  const ocp::State& state = model.state();
  auto data = model.create_data();
  model.calc(*data, x, u);
  model.calc_diff(*data, x, u);
  auto scratch = model.create_data();
  const MatX Fx_fd = test::manifold_jacobian(state, state, x, [&](const VecX& y) {
    model.calc(*scratch, y, u);
    return VecX(scratch->xnext);
  });
  const VecX Lx_fd = test::manifold_gradient(state, x, [&](const VecX& y) {
    model.calc(*scratch, y, u);
    return scratch->cost;
  });
  EXPECT_LT(relative_error(data->Fx, Fx_fd), tol) << model.name();
  EXPECT_LT(relative_error(data->Lx, Lx_fd), tol) << model.name() << "\n"
                                                  << (data->Lx - Lx_fd).transpose();
  EXPECT_GT(data->Lx.norm(), 1e-3);  // the cost gradient is not trivially zero
  if (model.nu() > 0) {
    // Differences of xnext on the manifold, not of its raw coordinates.
    MatX Fu_tangent(state.ndx(), u.size());
    for (int i = 0; i < u.size(); ++i) {
      VecX up = u, down = u;
      up[i] += 1e-6;
      down[i] -= 1e-6;
      model.calc(*scratch, x, up);
      const VecX f_up = scratch->xnext;
      model.calc(*scratch, x, down);
      Fu_tangent.col(i) = state.difference(scratch->xnext, f_up) / 2e-6;
    }
    const MatX Lu_fd = test::euclidean_jacobian(u, [&](const VecX& w) {
      model.calc(*scratch, x, w);
      return VecX::Constant(1, scratch->cost);
    });
    EXPECT_LT(relative_error(data->Fu, Fu_tangent), tol) << model.name();
    EXPECT_LT(relative_error(data->Lu, Lu_fd.transpose()), tol) << model.name();
  }
  // Gauss-Newton Hessians are symmetric and positive semidefinite.
  EXPECT_LT((data->Lxx - data->Lxx.transpose()).norm(), 1e-9 * (1.0 + data->Lxx.norm()));
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatX>(data->Lxx).eigenvalues().minCoeff(),
            -1e-8 * (1.0 + data->Lxx.norm()));
}

class ActionDerivatives : public ::testing::TestWithParam<int> {};

TEST_P(ActionDerivatives, ContactAndFlightModelsMatchFiniteDifferences) {
  const int n_stance = GetParam();  // 4, 2 (a trot pair) or 0 (flight)
  motion::ContactSet stance{};
  if (n_stance == 4) stance = {true, true, true, true};
  if (n_stance == 2) stance = {true, false, false, true};
  std::mt19937 rng(11 + n_stance);
  const auto state = std::make_shared<MultibodyState>(shared_model());
  ContactSettings settings;
  const ContactActionModel model(state, 0.01, feet_of(stance), settings,
                                 busy_cost(KnotKind::Running, stance, rng));
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    VecX x = test::random_state(mini_cheetah(), rng, 0.15);
    x[7 + 2] = 2.75;  // FR knee past its 2.7 rad limit: the barrier is active
    VecX u(12);
    for (int j = 0; j < 12; ++j) u[j] = 10.0 * uni(rng);
    u[1] = 20.0;  // past the 17 N m hip limit
    check_model(model, x, u, 2e-5);
  }
}

INSTANTIATE_TEST_SUITE_P(StanceSets, ActionDerivatives, ::testing::Values(4, 2, 0));

// The contact model steps with the integrator it is given (integrator.hpp); without one, flight
// nodes take the momentum-conserving step and contact nodes semi-implicit Euler.
TEST(ContactModelIntegrator, FlightNodeStepsWithTheIntegratorItIsGiven) {
  std::mt19937 rng(17);
  const auto state = std::make_shared<MultibodyState>(shared_model());
  const motion::ContactSet flight{};
  const ContactActionModel conserving(state, 0.01, feet_of(flight), ContactSettings{},
                                      busy_cost(KnotKind::Running, flight, rng));
  const ContactActionModel euler(state, 0.01, feet_of(flight), ContactSettings{},
                                 busy_cost(KnotKind::Running, flight, rng), std::nullopt,
                                 std::make_shared<SemiImplicitEuler>());
  EXPECT_EQ(conserving.integrator().name(), "momentum-conserving");
  EXPECT_EQ(euler.integrator().name(), "semi-implicit Euler");
  VecX x = test::random_state(mini_cheetah(), rng, 0.15);
  const VecX u = VecX::Constant(12, 5.0);
  check_model(euler, x, u, 2e-5);
  auto a = conserving.create_data();
  auto b = euler.create_data();
  conserving.calc(*a, x, u);
  euler.calc(*b, x, u);
  // Same joints, a different base: the step is the integrator's.
  EXPECT_LT((a->xnext.tail(12) - b->xnext.tail(12)).norm(), 1e-12);
  EXPECT_GT((a->xnext.head(7) - b->xnext.head(7)).norm(), 1e-9);
}

TEST(ContactModelIntegrator, FlightOnlyStepOnAStanceNodeIsAnError) {
  std::mt19937 rng(19);
  const auto state = std::make_shared<MultibodyState>(shared_model());
  const motion::ContactSet stance{true, true, true, true};
  EXPECT_THROW(ContactActionModel(state, 0.01, feet_of(stance), ContactSettings{},
                                  busy_cost(KnotKind::Running, stance, rng), std::nullopt,
                                  std::make_shared<MomentumConservingStep>()),
               Error);
  const ContactActionModel standing(state, 0.01, feet_of(stance), ContactSettings{},
                                    busy_cost(KnotKind::Running, stance, rng));
  EXPECT_EQ(standing.integrator().name(), "semi-implicit Euler");
}

TEST(ImpulseModel, DerivativesMatchAndFeetStopAfterTheImpact) {
  const motion::ContactSet stance{true, true, true, true};
  std::mt19937 rng(21);
  const auto state = std::make_shared<MultibodyState>(shared_model());
  const ImpulseActionModel model(state, feet_of(stance), ContactSettings{},
                                 busy_cost(KnotKind::Impact, stance, rng));
  for (int trial = 0; trial < 3; ++trial) {
    const VecX x = test::random_state(mini_cheetah(), rng, 0.15);
    check_model(model, x, VecX(), 2e-5);
    auto data = model.create_data();
    model.calc(*data, x, VecX());
    const model::Model& m = *shared_model();
    model::Data pin(m);
    model::forward_kinematics(m, pin, data->xnext.head(m.nq));
    const VecX v_plus = data->xnext.tail(m.nv);
    const VecX v_minus = x.tail(m.nv);
    MatX J(3, m.nv);
    for (model::FrameIndex f : mini_cheetah().foot_frames) {
      model::frame_point_jacobian(m, pin, f, J);
      EXPECT_LT((J * v_plus).norm(), 1e-8);   // feet at rest after the impact
      EXPECT_GT((J * v_minus).norm(), 1e-2);  // they were moving before
    }
    EXPECT_EQ(data->xnext.head(m.nq), x.head(m.nq));  // the configuration does not jump
  }
}

TEST(TerminalModel, GradientMatchesFiniteDifferences) {
  const motion::ContactSet stance{true, true, true, true};
  std::mt19937 rng(31);
  const auto state = std::make_shared<MultibodyState>(shared_model());
  const TerminalActionModel model(state, busy_cost(KnotKind::Terminal, stance, rng));
  const VecX x = test::random_state(mini_cheetah(), rng, 0.2);
  check_model(model, x, VecX(), 2e-5);
}

}  // namespace
}  // namespace mato::wholebody
