// The algorithms instantiated for ceres::Jet: derivatives by automatic differentiation
// against central finite differences of the double instantiation.
#include <ceres/jet.h>

#include "mato/model/autodiff.hpp"
#include "test_support.hpp"

namespace mato::model::test {
namespace {

constexpr int kDirections = 6;
using Jet = ceres::Jet<double, kDirections>;
using VecJ = VecXT<Jet>;

// q(t) = integrate(q, sum_k t_k dirs_k) and v + sum_k t_k dv_k as Jets with t = 0.
struct Seeded {
  VecJ q, v;
};

Seeded seed(const ModelTpl<Jet>& model_j, const VecX& q, const VecX& v, const MatX& dq,
            const MatX& dv) {
  VecJ tangent(model_j.nv), vj(model_j.nv);
  for (int i = 0; i < model_j.nv; ++i) {
    tangent[i] = Jet(0.0);
    vj[i] = Jet(v[i]);
    for (int k = 0; k < kDirections; ++k) {
      tangent[i].v[k] = dq(i, k);
      vj[i].v[k] = dv(i, k);
    }
  }
  const VecJ qj = q.cast<Jet>();
  return {integrate(model_j, qj, tangent, Jet(1.0)), vj};
}

TEST(Autodiff, RneaDerivativesMatchFiniteDifferences) {
  const Model& model = mini_cheetah().model;
  const ModelTpl<Jet> model_j = model.cast<Jet>();
  DataTpl<Jet> data_j(model_j);
  Data data(model);
  std::mt19937 rng(90);
  const VecX q = random_configuration(model, rng);
  const VecX v = random_vector(rng, model.nv);
  const VecX a = random_vector(rng, model.nv);
  // Directions: three in q (base rotation, a hip, a knee), three in v.
  MatX dq = MatX::Zero(model.nv, kDirections), dv = MatX::Zero(model.nv, kDirections);
  dq(4, 0) = 1.0;
  dq(7, 1) = 1.0;
  dq(17, 2) = 1.0;
  dv(3, 3) = 1.0;
  dv(8, 4) = 1.0;
  dv.col(5) = random_vector(rng, model.nv);
  const Seeded s = seed(model_j, q, v, dq, dv);
  const VecJ tau_j = rnea(model_j, data_j, s.q, s.v, a.cast<Jet>());

  const double eps = 1e-6;
  for (int k = 0; k < kDirections; ++k) {
    const VecX qp = integrate(model, q, VecX(dq.col(k)), eps),
               qm = integrate(model, q, VecX(dq.col(k)), -eps);
    const VecX vp = v + eps * dv.col(k), vm = v - eps * dv.col(k);
    const VecX plus = rnea(model, data, qp, vp, a);  // copies: rnea returns data.tau
    const VecX minus = rnea(model, data, qm, vm, a);
    const VecX fd = (plus - minus) / (2 * eps);
    const VecX tau = rnea(model, data, q, v, a);
    EXPECT_GT(fd.norm(), 1e-3);  // the direction does change tau
    for (int i = 0; i < model.nv; ++i) {
      EXPECT_NEAR(tau_j[i].v[k], fd[i], 1e-6 * (1 + std::abs(fd[i])))
          << "direction " << k << " row " << i;
      EXPECT_NEAR(tau_j[i].a, tau[i], 1e-12);
    }
  }
}

TEST(Autodiff, CentroidalMatrixDerivativeMatchesFiniteDifferences) {
  const Model& model = mini_cheetah().model;
  const ModelTpl<Jet> model_j = model.cast<Jet>();
  DataTpl<Jet> data_j(model_j);
  Data data(model);
  std::mt19937 rng(91);
  const VecX q = random_configuration(model, rng);
  const VecX v = random_vector(rng, model.nv);
  MatX dq(model.nv, kDirections);
  for (int k = 0; k < kDirections; ++k) dq.col(k) = random_vector(rng, model.nv);
  const Seeded s = seed(model_j, q, v, dq, MatX::Zero(model.nv, kDirections));
  const Vec6T<Jet> h_j = centroidal_momentum(model_j, data_j, s.q, s.v);
  const double eps = 1e-6;
  for (int k = 0; k < kDirections; ++k) {
    const Vec6 plus =
        centroidal_momentum(model, data, integrate(model, q, VecX(dq.col(k)), eps), v);
    const Vec6 minus =
        centroidal_momentum(model, data, integrate(model, q, VecX(dq.col(k)), -eps), v);
    const Vec6 fd = (plus - minus) / (2 * eps);
    EXPECT_GT(fd.norm(), 1e-3);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(h_j[i].v[k], fd[i], 1e-6 * (1 + std::abs(fd[i])));
  }
}

TEST(Autodiff, EveryAlgorithmRunsOnJets) {
  // Compiles and runs the whole API for Jets; values must equal the double results.
  const Robot& robot = mini_cheetah();
  const Model& model = robot.model;
  const ModelTpl<Jet> mj = model.cast<Jet>();
  DataTpl<Jet> dj(mj);
  Data d(model);
  std::mt19937 rng(92);
  VecX q = neutral(model);
  q[2] = robot.config.standing_base_height;
  for (int i = 0; i < kNumJoints; ++i) q[7 + i] = robot.config.standing_joints[i];
  const VecX v = random_vector(rng, model.nv), tau = random_vector(rng, model.nv);
  const VecJ qj = q.cast<Jet>(), vj = v.cast<Jet>(), tj = tau.cast<Jet>();
  const std::vector<FrameIndex> feet(robot.foot_frames.begin(), robot.foot_frames.end());
  auto values = [](const auto& m) {
    MatX out(m.rows(), m.cols());
    for (int i = 0; i < m.rows(); ++i)
      for (int j = 0; j < m.cols(); ++j) out(i, j) = m(i, j).a;
    return out;
  };
  EXPECT_LT((values(crba(mj, dj, qj)) - crba(model, d, q)).norm(), 1e-12);
  EXPECT_LT(
      (values(forward_dynamics(mj, dj, qj, vj, tj)) - forward_dynamics(model, d, q, v, tau)).norm(),
      1e-9);
  EXPECT_LT((values(contact_dynamics(mj, dj, qj, vj, tj, feet)) -
             contact_dynamics(model, d, q, v, tau, feet))
                .norm(),
            1e-9);
  EXPECT_LT(
      (values(impulse_dynamics(mj, dj, qj, vj, feet)) - impulse_dynamics(model, d, q, v, feet))
          .norm(),
      1e-9);
  EXPECT_LT((values(com_jacobian(mj, dj, qj)) - com_jacobian(model, d, q)).norm(), 1e-12);
  EXPECT_LT(
      (values(centroidal_momentum_bias(mj, dj, qj, vj)) - centroidal_momentum_bias(model, d, q, v))
          .norm(),
      1e-12);
  EXPECT_LT((values(frame_acceleration_bias(mj, dj, qj, vj, feet[0])) -
             frame_acceleration_bias(model, d, q, v, feet[0]))
                .norm(),
            1e-12);
  EXPECT_LT((values(gravity_terms(mj, dj, qj)) - gravity_terms(model, d, q)).norm(), 1e-12);
  EXPECT_LT((values(difference(mj, qj, integrate(mj, qj, vj, Jet(0.1)))) - 0.1 * v).norm(), 1e-12);
}

}  // namespace
}  // namespace mato::model::test
