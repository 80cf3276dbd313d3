// Centre of mass, centroidal momentum matrix, I_crb and dA/dt v, against quantities computed
// body by body from forward kinematics (finite differences for velocities).
#include "test_support.hpp"

namespace mato::model::test {
namespace {

// World CoM of each body at configuration q.
std::vector<Vec3> body_coms(const Model& model, const VecX& q) {
  Data data(model);
  forward_kinematics(model, data, q);
  std::vector<Vec3> out;
  for (int i = 0; i < model.nbodies; ++i) out.push_back(data.oMi[i].act(model.inertias[i].lever));
  return out;
}

Vec3 com_by_hand(const Model& model, const VecX& q) {
  const std::vector<Vec3> coms = body_coms(model, q);
  Vec3 sum = Vec3::Zero();
  double mass = 0.0;
  for (int i = 0; i < model.nbodies; ++i) {
    sum += model.inertias[i].mass * coms[i];
    mass += model.inertias[i].mass;
  }
  return sum / mass;
}

// Sum of body momenta about the CoM, [linear; angular], body velocities by finite differences.
Vec6 momentum_by_hand(const Model& model, const VecX& q, const VecX& v) {
  Data data(model);
  forward_kinematics(model, data, q);
  const Vec3 c = com_by_hand(model, q);
  Vec6 h = Vec6::Zero();
  for (int i = 0; i < model.nbodies; ++i) {
    const Inertia& y = model.inertias[i];
    const Vec6 rate = placement_rate([&](double t) {
      Data d(model);
      forward_kinematics(model, d, integrate(model, q, v, t));
      return d.oMi[i] * SE3{Mat3::Identity(), y.lever};
    });
    const Vec3 ci = data.oMi[i].act(y.lever);
    const Mat3 r = data.oMi[i].rotation;
    const Vec3 p = y.mass * rate.head<3>();
    h.head<3>() += p;
    h.tail<3>() += (ci - c).cross(p) + r * y.rotational * r.transpose() * rate.tail<3>();
  }
  return h;
}

class Centroidal : public ::testing::TestWithParam<std::string> {};

TEST_P(Centroidal, CenterOfMassAndMass) {
  const Model& model = model_named(GetParam());
  std::mt19937 rng(40);
  Data data(model);
  const VecX q = random_configuration(model, rng);
  EXPECT_LT((center_of_mass(model, data, q) - com_by_hand(model, q)).norm(), 1e-14);
  EXPECT_NEAR(data.mass, total_mass(model), 1e-14);
}

TEST_P(Centroidal, ComJacobianAndVelocityMatchFiniteDifferences) {
  const Model& model = model_named(GetParam());
  std::mt19937 rng(41);
  Data data(model);
  const VecX q = random_configuration(model, rng);
  const VecX v = random_vector(rng, model.nv);
  const MatX Jcom = com_jacobian(model, data, q);
  const double eps = 1e-6;
  const Vec3 fd = (com_by_hand(model, integrate(model, q, v, eps)) -
                   com_by_hand(model, integrate(model, q, v, -eps))) /
                  (2 * eps);
  EXPECT_LT((Jcom * v - fd).norm(), 1e-8);
  center_of_mass(model, data, q, v);
  EXPECT_LT((data.vcom - fd).norm(), 1e-8);
}

TEST_P(Centroidal, MomentumMatrixTimesVIsTheSumOfBodyMomenta) {
  const Model& model = model_named(GetParam());
  std::mt19937 rng(42);
  Data data(model);
  for (int trial = 0; trial < 3; ++trial) {
    const VecX q = random_configuration(model, rng);
    const VecX v = random_vector(rng, model.nv, 2.0);
    const Vec6 expected = momentum_by_hand(model, q, v);
    const MatX A = centroidal_momentum_matrix(model, data, q);
    EXPECT_LT((A * v - expected).norm(), 1e-7 * (1 + expected.norm()))
        << (A * v).transpose() << "\n"
        << expected.transpose();
    EXPECT_LT((centroidal_momentum(model, data, q, v) - A * v).norm(), 1e-13);
  }
}

TEST_P(Centroidal, LinearBlockIsMassTimesComJacobian) {
  const Model& model = model_named(GetParam());
  std::mt19937 rng(43);
  Data data(model);
  const VecX q = random_configuration(model, rng);
  const MatX A = centroidal_momentum_matrix(model, data, q);
  const MatX Jcom = com_jacobian(model, data, q);
  EXPECT_LT((A.topRows<3>() - data.mass * Jcom).norm(), 1e-12);
}

TEST_P(Centroidal, CompositeInertiaIsTheParallelAxisSum) {
  const Model& model = model_named(GetParam());
  std::mt19937 rng(44);
  Data data(model);
  const VecX q = random_configuration(model, rng);
  forward_kinematics(model, data, q);
  const Vec3 c = com_by_hand(model, q);
  Mat3 expected = Mat3::Zero();
  for (int i = 0; i < model.nbodies; ++i) {
    const Inertia& y = model.inertias[i];
    const Mat3 r = data.oMi[i].rotation;
    const Vec3 d = data.oMi[i].act(y.lever) - c;
    expected += r * y.rotational * r.transpose() +
                y.mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  }
  const Mat3 Icrb = composite_inertia_at_com(model, data, q);
  EXPECT_LT((Icrb - expected).norm(), 1e-13);
  const MatX A = centroidal_momentum_matrix(model, data, q);
  EXPECT_LT((A.block<3, 3>(3, 3) - expected).norm(), 1e-13);
}

TEST_P(Centroidal, MomentumRateBiasMatchesFiniteDifferences) {
  // dA/dt v = d/dt (A(q(t)) v) along q(t) = integrate(q, v t).
  const Model& model = model_named(GetParam());
  std::mt19937 rng(45);
  Data data(model);
  for (int trial = 0; trial < 3; ++trial) {
    const VecX q = random_configuration(model, rng);
    const VecX v = random_vector(rng, model.nv, 2.0);
    const double eps = 1e-6;
    const MatX Ap = centroidal_momentum_matrix(model, data, integrate(model, q, v, eps));
    const MatX Am = centroidal_momentum_matrix(model, data, integrate(model, q, v, -eps));
    const Vec6 fd = (Ap - Am) * v / (2 * eps);
    const Vec6 bias = centroidal_momentum_bias(model, data, q, v);
    EXPECT_LT((bias - fd).norm(), 1e-6 * (1 + fd.norm())) << bias.transpose() << "\n"
                                                          << fd.transpose();
  }
}

TEST_P(Centroidal, MomentumRateEqualsExternalWrench) {
  // Newton-Euler about the CoM, eq. (2): A ddq + dA/dt v = [m g; 0] for a passive robot.
  const Model& model = model_named(GetParam());
  std::mt19937 rng(46);
  Data data(model);
  const VecX q = random_configuration(model, rng);
  const VecX v = random_vector(rng, model.nv, 2.0);
  const VecX ddq = forward_dynamics(model, data, q, v, VecX::Zero(model.nv));
  const MatX A = centroidal_momentum_matrix(model, data, q);
  const Vec6 bias = centroidal_momentum_bias(model, data, q, v);
  Vec6 expected = Vec6::Zero();
  expected.head<3>() = data.mass * model.gravity;
  EXPECT_LT((A * ddq + bias - expected).norm(), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Models, Centroidal, ::testing::ValuesIn(kModelNames));

}  // namespace
}  // namespace mato::model::test
