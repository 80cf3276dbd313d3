#pragma once
// Independent references for the flight knots.
//
// rk4_flight: classical RK4 on q' = v, v' = forward_dynamics(q,
// v, tau) with fine steps (configurations moved by mato::model::integrate, the world-frame flow
// of the velocity). Only mato::model's forward dynamics, nothing of mato::wholebody.
#include <vector>

#include <Eigen/LU>

#include "mato/model/centroidal.hpp"
#include "mato/model/configuration.hpp"
#include "mato/model/forward_dynamics.hpp"

namespace mato::wholebody::test {

// x = [q; v] after `duration` under constant tau (nv, base entries 0), in `substeps` RK4 steps.
inline VecX rk4_flight(const model::Model& m, const VecX& x, const VecX& tau, double duration,
                       int substeps) {
  model::Data data(m);
  VecX q = x.head(m.nq), v = x.tail(m.nv);
  const double h = duration / substeps;
  auto acc = [&](const VecX& qs, const VecX& vs) -> VecX {
    return model::forward_dynamics(m, data, qs, vs, tau);
  };
  for (int i = 0; i < substeps; ++i) {
    const VecX a1 = acc(q, v);
    const VecX v2 = v + 0.5 * h * a1;
    const VecX a2 = acc(model::integrate(m, q, v, 0.5 * h), v2);
    const VecX v3 = v + 0.5 * h * a2;
    const VecX a3 = acc(model::integrate(m, q, v2, 0.5 * h), v3);
    const VecX v4 = v + h * a3;
    const VecX a4 = acc(model::integrate(m, q, v3, h), v4);
    q = model::integrate(m, q, VecX((v + 2.0 * v2 + 2.0 * v3 + v4) / 6.0), h);
    v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  }
  VecX out(m.nq + m.nv);
  out << q, v;
  return out;
}

// What a joint path does to the trunk with nothing to push on: the joints go linearly from
// knot to knot (joints[k], nj each, dt apart), the base moves with the velocity that keeps the
// momentum at h (A(q) v = h, the base velocity solved at every instant), integrated by RK4 with
// `substeps` per knot. Returns the configurations at the knots (the first is q0).
inline std::vector<VecX> follow_joint_path(const model::Model& m, const VecX& q0, const Vec6& h,
                                           const std::vector<VecX>& joints, double dt,
                                           int substeps) {
  model::Data data(m);
  const int nj = m.nv - 6;
  std::vector<VecX> out{q0};
  VecX q = q0;
  const double step = dt / substeps;
  for (std::size_t k = 0; k + 1 < joints.size(); ++k) {
    const VecX rate = (joints[k + 1] - joints[k]) / dt;
    auto velocity = [&](const VecX& qs) -> VecX {
      const MatX A = model::centroidal_momentum_matrix(m, data, qs);
      VecX v(m.nv);
      v.tail(nj) = rate;
      v.head<6>() = A.leftCols<6>().partialPivLu().solve(h - A.rightCols(nj) * rate);
      return v;
    };
    for (int i = 0; i < substeps; ++i) {
      const VecX v1 = velocity(q);
      const VecX v2 = velocity(model::integrate(m, q, v1, 0.5 * step));
      const VecX v3 = velocity(model::integrate(m, q, v2, 0.5 * step));
      const VecX v4 = velocity(model::integrate(m, q, v3, step));
      q = model::integrate(m, q, VecX((v1 + 2.0 * v2 + 2.0 * v3 + v4) / 6.0), step);
    }
    q.tail(nj) = joints[k + 1];  // round-off of the joint sums
    out.push_back(q);
  }
  return out;
}

}  // namespace mato::wholebody::test
