#include "mato/wholebody/semi_implicit_euler.hpp"

#include "mato/model/configuration.hpp"
#include "mato/wholebody/multibody_state.hpp"

namespace mato::wholebody {

std::unique_ptr<IntegratorData> SemiImplicitEuler::create_data(const model::Model&) const {
  return std::make_unique<IntegratorData>();
}

void SemiImplicitEuler::step(const model::Model& m, IntegratorData&, const ConstVecRef& q,
                             const ConstVecRef& v, const ConstVecRef& a, double dt,
                             VecRef x_next) const {
  auto v_next = x_next.tail(m.nv);
  v_next = v + dt * a;
  model::integrate(m, q, v_next, dt, x_next.head(m.nq));
}

void SemiImplicitEuler::step_derivatives(const model::Model& m, IntegratorData&, const ConstVecRef&,
                                         const ConstVecRef& v, const ConstVecRef& a,
                                         const ConstMatRef& a_q, const ConstMatRef& a_v,
                                         const ConstMatRef& a_u, double dt, VecRef, MatRef Fx,
                                         MatRef Fu) const {
  const int nv = m.nv;
  auto Fv = Fx.bottomRows(nv);
  Fv.leftCols(nv) = dt * a_q;
  Fv.rightCols(nv) = dt * a_v;
  Fv.rightCols(nv).diagonal().array() += 1.0;
  auto Fuv = Fu.bottomRows(nv);
  Fuv = dt * a_u;
  const Eigen::Vector3d w_step = dt * (v.segment<3>(3) + dt * a.segment<3>(3));
  Eigen::Matrix3d r_q, r_w;
  MultibodyState::integrate_rotation_blocks(w_step, r_q, r_w);
  auto Fq = Fx.topRows(nv);
  Fq = dt * Fv;
  Fq.middleRows<3>(3) = r_w.lazyProduct(dt * Fv.middleRows<3>(3));
  Fq.leftCols(nv).diagonal().array() += 1.0;
  Fq.block<3, 3>(3, 3) += r_q - Eigen::Matrix3d::Identity();
  auto Fuq = Fu.topRows(nv);
  Fuq = dt * Fuv;
  Fuq.middleRows<3>(3) = r_w.lazyProduct(dt * Fuv.middleRows<3>(3));
}

}  // namespace mato::wholebody
