#include "mato/wholebody/flight_step.hpp"

#include <Eigen/LU>

#include "mato/model/center_of_mass.hpp"
#include "mato/model/centroidal.hpp"
#include "mato/model/configuration.hpp"
#include "mato/wholebody/multibody_state.hpp"

namespace mato::wholebody {

namespace {

// dh/dt in flight: gravity on the total mass, no moment about the CoM.
Vec6 gravity_rate(const model::Model& m) {
  Vec6 g;
  g << model::total_mass(m) * m.gravity, Vec3::Zero();
  return g;
}

// v.head(6) <- A_b(q)^-1 (h - A_j(q) v.tail(nj)): the base velocity that gives v momentum h.
// A_b (the composite inertia of the locked robot, in CoM coordinates) is always invertible.
Eigen::PartialPivLU<Mat6> set_base_velocity(const model::Model& m, FlightStepData& d,
                                            const ConstVecRef& q, const Vec6& h, VecRef v) {
  const int nj = m.nv - 6;
  d.A = model::centroidal_momentum_matrix(m, d.pin, q);
  Eigen::PartialPivLU<Mat6> lu(Mat6(d.A.leftCols<6>()));
  v.head<6>() = lu.solve(h - d.A.rightCols(nj) * v.tail(nj));
  return lu;
}

// Linearisation of q (+) s from those of q (Dq) and of the step s (Ds), s's rotation s_ang.
void integrate_linearisation(const Eigen::Vector3d& s_ang, const MatX& Dq, const MatX& Ds,
                             MatX& out) {
  Eigen::Matrix3d r_q, r_w;
  MultibodyState::integrate_rotation_blocks(s_ang, r_q, r_w);
  out = Dq + Ds;
  out.middleRows<3>(3) = r_q * Dq.middleRows<3>(3) + r_w * Ds.middleRows<3>(3);
}

// Linearisation of the base velocity set by set_base_velocity at (q, v) from those of h (Dh),
// of q (Dq) and of the joint rates (Dv.bottomRows(nj)); writes Dv.topRows(6).
void base_velocity_linearisation(const model::Model& m, FlightStepData& d,
                                 const Eigen::PartialPivLU<Mat6>& lu, const ConstVecRef& q,
                                 const ConstVecRef& v, const MatX& Dq, MatX& Dv) {
  const int nj = m.nv - 6;
  centroidal_momentum_derivatives(m, d.pin, d.momentum, q, v, d.Hq, d.A);
  // A(q) v = h  =>  A_b dvb + A_j dvj + (d(A v)/dq) dq = dh.
  Dv.topRows<6>() = lu.solve(d.Dh - d.A.rightCols(nj) * Dv.bottomRows(nj) - d.Hq * Dq);
}

}  // namespace

FlightStepData::FlightStepData(const model::Model& model)
    : pin(model), momentum(model), vbar(VecX::Zero(model.nv)), vm(VecX::Zero(model.nv)),
      qm(VecX::Zero(model.nq)), qn(VecX::Zero(model.nq)), vn(VecX::Zero(model.nv)),
      h0(Vec6::Zero()), A(MatX::Zero(6, model.nv)), Hq(MatX::Zero(6, model.nv)) {}

void flight_step(const model::Model& m, FlightStepData& d, const ConstVecRef& q,
                 const ConstVecRef& v, const ConstVecRef& a, double dt, VecRef x_next) {
  const Vec6 g = gravity_rate(m);
  d.vbar = v + dt * a;
  d.h0 = model::centroidal_momentum(m, d.pin, q, v);
  model::integrate(m, q, d.vbar, 0.5 * dt, d.qm);
  d.vm = d.vbar;
  set_base_velocity(m, d, d.qm, d.h0 + 0.5 * dt * g, d.vm);
  auto qn = x_next.head(m.nq);
  auto vn = x_next.tail(m.nv);
  model::integrate(m, q, d.vm, dt, qn);
  vn = d.vbar;
  d.qn = qn;
  set_base_velocity(m, d, d.qn, d.h0 + dt * g, vn);
}

void flight_step_derivatives(const model::Model& m, FlightStepData& d, const ConstVecRef& q,
                             const ConstVecRef& v, const ConstVecRef& a, const ConstMatRef& a_q,
                             const ConstMatRef& a_v, const ConstMatRef& a_u, double dt,
                             VecRef x_next, MatRef Fx, MatRef Fu) {
  const int nv = m.nv;
  const int nu = static_cast<int>(a_u.cols());
  const int cols = 2 * nv + nu;
  const Vec6 g = gravity_rate(m);
  // Columns of every linearisation: [dq; dv; du].
  MatX Dq0 = MatX::Zero(nv, cols);
  Dq0.leftCols(nv).setIdentity();
  d.Dvbar.resize(nv, cols);
  d.Dvbar << dt * a_q, dt * a_v, dt * a_u;
  d.Dvbar.middleCols(nv, nv).diagonal().array() += 1.0;
  d.vbar = v + dt * a;

  centroidal_momentum_derivatives(m, d.pin, d.momentum, q, v, d.Hq, d.A);
  d.h0 = d.A * v;
  d.Dh = MatX::Zero(6, cols);
  d.Dh.leftCols(nv) = d.Hq;
  d.Dh.middleCols(nv, nv) = d.A;

  // Midpoint configuration and the momentum-consistent velocity there.
  model::integrate(m, q, d.vbar, 0.5 * dt, d.qm);
  integrate_linearisation(0.5 * dt * d.vbar.segment<3>(3), Dq0, 0.5 * dt * d.Dvbar, d.Dqm);
  d.vm = d.vbar;
  const Eigen::PartialPivLU<Mat6> lu_m = set_base_velocity(m, d, d.qm, d.h0 + 0.5 * dt * g, d.vm);
  d.Dvm = d.Dvbar;
  base_velocity_linearisation(m, d, lu_m, d.qm, d.vm, d.Dqm, d.Dvm);

  // Next configuration and velocity.
  auto qn = x_next.head(m.nq);
  auto vn = x_next.tail(nv);
  model::integrate(m, q, d.vm, dt, qn);
  d.qn = qn;
  integrate_linearisation(dt * d.vm.segment<3>(3), Dq0, dt * d.Dvm, d.Dqn);
  vn = d.vbar;
  const Eigen::PartialPivLU<Mat6> lu_n = set_base_velocity(m, d, d.qn, d.h0 + dt * g, vn);
  d.vn = vn;
  MatX Dvn = d.Dvbar;
  base_velocity_linearisation(m, d, lu_n, d.qn, d.vn, d.Dqn, Dvn);

  Fx.topRows(nv) = d.Dqn.leftCols(2 * nv);
  Fx.bottomRows(nv) = Dvn.leftCols(2 * nv);
  Fu.topRows(nv) = d.Dqn.rightCols(nu);
  Fu.bottomRows(nv) = Dvn.rightCols(nu);
}

std::unique_ptr<IntegratorData> MomentumConservingStep::create_data(const model::Model& m) const {
  return std::make_unique<FlightStepData>(m);
}

void MomentumConservingStep::step(const model::Model& m, IntegratorData& data, const ConstVecRef& q,
                                  const ConstVecRef& v, const ConstVecRef& a, double dt,
                                  VecRef x_next) const {
  flight_step(m, static_cast<FlightStepData&>(data), q, v, a, dt, x_next);
}

void MomentumConservingStep::step_derivatives(const model::Model& m, IntegratorData& data,
                                              const ConstVecRef& q, const ConstVecRef& v,
                                              const ConstVecRef& a, const ConstMatRef& a_q,
                                              const ConstMatRef& a_v, const ConstMatRef& a_u,
                                              double dt, VecRef x_next, MatRef Fx,
                                              MatRef Fu) const {
  flight_step_derivatives(m, static_cast<FlightStepData&>(data), q, v, a, a_q, a_v, a_u, dt, x_next,
                          Fx, Fu);
}

}  // namespace mato::wholebody
