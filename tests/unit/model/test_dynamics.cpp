// CRBA, RNEA, forward dynamics and the tree-sparse factorisation, against identities and
// conservation laws.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "test_support.hpp"

namespace mato::model::test {
namespace {

class Dynamics : public ::testing::TestWithParam<std::string> {};

TEST_P(Dynamics, MassMatrixIsSymmetricPositiveDefinite) {
  const Model& model = model_named(GetParam());
  std::mt19937 rng(20);
  Data data(model);
  for (int trial = 0; trial < 10; ++trial) {
    const MatX M = crba(model, data, random_configuration(model, rng));
    EXPECT_LT((M - M.transpose()).norm(), 1e-15 * M.norm());
    const Eigen::SelfAdjointEigenSolver<MatX> eig(M);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  }
}

TEST_P(Dynamics, MassMatrixColumnsAreRneaDifferences) {
  const Model& model = model_named(GetParam());
  std::mt19937 rng(21);
  Data data(model), other(model);
  const VecX q = random_configuration(model, rng);
  const VecX zero = VecX::Zero(model.nv);
  const MatX M = crba(model, data, q);
  const VecX g = rnea(model, other, q, zero, zero);
  for (int i = 0; i < model.nv; ++i) {
    const VecX column = rnea(model, other, q, zero, VecX::Unit(model.nv, i)) - g;
    EXPECT_LT((M.col(i) - column).norm(), 1e-12) << "column " << i;
  }
}

TEST_P(Dynamics, KineticEnergyMatchesSumOfBodyEnergiesFromFiniteDifferences) {
  // 1/2 v^T M v = sum over bodies of 1/2 m |v_c|^2 + 1/2 w^T I w, with the body velocities
  // taken by finite differences of forward kinematics (independent of CRBA).
  const Model& model = model_named(GetParam());
  std::mt19937 rng(22);
  Data data(model);
  const VecX q = random_configuration(model, rng);
  const VecX v = random_vector(rng, model.nv);
  const MatX M = crba(model, data, q);
  double energy = 0.0;
  for (int i = 0; i < model.nbodies; ++i) {
    const Inertia& y = model.inertias[i];
    const Vec6 rate = placement_rate([&](double t) {
      Data d(model);
      forward_kinematics(model, d, integrate(model, q, v, t));
      return d.oMi[i] * SE3{Mat3::Identity(), y.lever};
    });
    const Mat3 r = data.oMi[i].rotation;
    const Vec3 w = rate.tail<3>();
    energy += 0.5 * y.mass * rate.head<3>().squaredNorm() +
              0.5 * w.dot(r * y.rotational * r.transpose() * w);
  }
  // Armature stores rotor energy the bodies do not see.
  energy += 0.5 * (model.armature.array() * v.array().square()).sum();
  EXPECT_NEAR(0.5 * v.dot(M * v), energy, 1e-8 * energy);
}

TEST_P(Dynamics, NonlinearEffectsAndGravityAreRneaSpecialCases) {
  const Model& model = model_named(GetParam());
  std::mt19937 rng(23);
  Data data(model);
  const VecX q = random_configuration(model, rng);
  const VecX v = random_vector(rng, model.nv);
  const VecX zero = VecX::Zero(model.nv);
  const VecX h = rnea(model, data, q, v, zero);
  const VecX g = rnea(model, data, q, zero, zero);
  EXPECT_LT((nonlinear_effects(model, data, q, v) - h).norm(), 1e-12);
  EXPECT_LT((gravity_terms(model, data, q) - g).norm(), 1e-12);
}

TEST_P(Dynamics, GravityTermsAreTheGradientOfPotentialEnergy) {
  // g(q) = -m Jcom^T gravity.
  const Model& model = model_named(GetParam());
  std::mt19937 rng(24);
  Data data(model);
  const VecX q = random_configuration(model, rng);
  const MatX Jcom = com_jacobian(model, data, q);
  const VecX expected = -data.mass * Jcom.transpose() * model.gravity;
  EXPECT_LT((gravity_terms(model, data, q) - expected).norm(), 1e-11);
}

TEST_P(Dynamics, ExternalPointForcesEnterAsJacobianTranspose) {
  const Model& model = model_named(GetParam());
  std::mt19937 rng(25);
  Data data(model);
  const VecX q = random_configuration(model, rng);
  const VecX v = random_vector(rng, model.nv);
  const VecX a = random_vector(rng, model.nv);
  const VecX free = rnea(model, data, q, v, a);
  std::vector<PointForce> forces;
  VecX expected = free;
  MatX J(3, model.nv);
  forward_kinematics(model, data, q);
  for (const FrameIndex f : test_frames(model)) {
    forces.push_back({f, random_vector(rng, 3, 10.0)});
    frame_point_jacobian(model, data, f, J);
    expected -= J.transpose() * forces.back().force;
  }
  EXPECT_LT((rnea(model, data, q, v, a, forces) - expected).norm(), 1e-11);
}

TEST_P(Dynamics, ForwardDynamicsInvertsRnea) {
  const Model& model = model_named(GetParam());
  std::mt19937 rng(26);
  Data data(model);
  for (int trial = 0; trial < 5; ++trial) {
    const VecX q = random_configuration(model, rng);
    const VecX v = random_vector(rng, model.nv, 2.0);
    const VecX a = random_vector(rng, model.nv, 5.0);
    const VecX tau = rnea(model, data, q, v, a);
    EXPECT_LT((forward_dynamics(model, data, q, v, tau) - a).norm(), 1e-9);
  }
}

TEST_P(Dynamics, TreeCholeskyMatchesDenseSolve) {
  const Model& model = model_named(GetParam());
  std::mt19937 rng(27);
  Data data(model);
  const MatX M = crba(model, data, random_configuration(model, rng));
  cholesky_decompose(model, data);
  const VecX b = random_vector(rng, model.nv);
  VecX x = b;
  cholesky_solve(model, data, x);
  EXPECT_LT((x - M.llt().solve(b)).norm(), 1e-10 * x.norm());
  EXPECT_LT((M * x - b).norm(), 1e-10);
}

TEST_P(Dynamics, FreeFallHasNoRelativeMotion) {
  // From rest with gravity and no torque every body falls with g: dp/dt' = g, the rest zero.
  const Model& model = model_named(GetParam());
  std::mt19937 rng(28);
  Data data(model);
  const VecX q = random_configuration(model, rng);
  const VecX zero = VecX::Zero(model.nv);
  VecX expected = zero;
  expected.head<3>() = model.gravity;
  EXPECT_LT((forward_dynamics(model, data, q, zero, zero) - expected).norm(), 1e-10);
}

// Classical RK4 in the embedding coordinates of q (the quaternion obeys dq/dt = 1/2 w q with
// the world-frame w); the algorithms renormalise it at their boundary.
struct State {
  VecX q, v;
};

State derivative(const Model& model, Data& data, const State& s) {
  State d{VecX::Zero(model.nq), VecX::Zero(model.nv)};
  d.q.head<3>() = s.v.head<3>();
  const Quat quat(s.q[6], s.q[3], s.q[4], s.q[5]);
  const Vec3 w = s.v.segment<3>(3);
  const Quat rate = Quat(0.0, w.x(), w.y(), w.z()) * quat;
  d.q.segment<4>(3) = 0.5 * Vec4(rate.x(), rate.y(), rate.z(), rate.w());
  d.q.tail(model.nq - 7) = s.v.tail(model.nv - 6);
  d.v = forward_dynamics(model, data, s.q, s.v, VecX::Zero(model.nv));
  return d;
}

State rk4_step(const Model& model, Data& data, const State& s, double dt) {
  auto add = [](const State& a, const State& b, double k) {
    return State{a.q + k * b.q, a.v + k * b.v};
  };
  const State k1 = derivative(model, data, s);
  const State k2 = derivative(model, data, add(s, k1, dt / 2));
  const State k3 = derivative(model, data, add(s, k2, dt / 2));
  const State k4 = derivative(model, data, add(s, k3, dt));
  State next{s.q + dt / 6 * (k1.q + 2 * k2.q + 2 * k3.q + k4.q),
             s.v + dt / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v)};
  next.q.segment<4>(3).normalize();
  return next;
}

double energy(const Model& model, Data& data, const State& s) {
  const MatX& M = crba(model, data, s.q);
  const double kinetic = 0.5 * s.v.dot(M * s.v);
  center_of_mass(model, data, s.q);
  return kinetic - data.mass * model.gravity.dot(data.com);
}

TEST_P(Dynamics, PassiveMotionConservesEnergyAndMomentumInZeroGravity) {
  Model model = model_named(GetParam());
  model.gravity.setZero();
  Data data(model);
  std::mt19937 rng(29);
  State s{random_configuration(model, rng), random_vector(rng, model.nv, 2.0)};
  const double e0 = energy(model, data, s);
  const Vec6 h0 = centroidal_momentum(model, data, s.q, s.v);
  const Vec3 c0 = center_of_mass(model, data, s.q);
  const double dt = 1e-3;
  const int steps = 500;
  for (int k = 0; k < steps; ++k) s = rk4_step(model, data, s, dt);
  const double e1 = energy(model, data, s);
  const Vec6 h1 = centroidal_momentum(model, data, s.q, s.v);
  EXPECT_NEAR(e1, e0, 1e-9 * e0);
  EXPECT_LT((h1 - h0).norm(), 1e-9 * (1 + h0.norm())) << h0.transpose() << "\n" << h1.transpose();
  // The CoM drifts with constant velocity k / m.
  const Vec3 c1 = center_of_mass(model, data, s.q);
  EXPECT_LT((c1 - (c0 + h0.head<3>() / data.mass * dt * steps)).norm(), 1e-9);
}

TEST_P(Dynamics, PassiveMotionConservesEnergyWithGravity) {
  const Model& model = model_named(GetParam());
  Data data(model);
  std::mt19937 rng(30);
  State s{random_configuration(model, rng), random_vector(rng, model.nv, 2.0)};
  const double e0 = energy(model, data, s);
  for (int k = 0; k < 500; ++k) s = rk4_step(model, data, s, 1e-3);
  EXPECT_NEAR(energy(model, data, s), e0, 1e-9 * (1 + std::abs(e0)));
}

INSTANTIATE_TEST_SUITE_P(Models, Dynamics, ::testing::ValuesIn(kModelNames));

}  // namespace
}  // namespace mato::model::test
