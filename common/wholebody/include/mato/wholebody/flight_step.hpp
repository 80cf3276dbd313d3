#pragma once
// Momentum-conserving time step of a flight knot (no contact), x = [q; v] -> x'.
//
// With no contact the centroidal momentum h = A(q) v obeys dh/dt = [m g; 0] exactly, whatever
// the joint torques. The semi-implicit Euler step v' = v + dt a, q' = q (+) dt v' conserves it
// only to O(dt^2 |v| |a|) per step, and an optimiser with light legs and bang-bang torques turns
// that error into real momentum (the zero-g reorientation turned its trunk with |h| ~ 0.2 when h
// must stay 0). This step keeps the joints of semi-implicit Euler and gives the base the
// velocity the momentum dictates:
//
//   a = M^-1 ([0; tau] - b),   vj' = vj + dt aj,   h' = A(q) v + dt [m g; 0]
//   qm = q (+) (dt / 2) (v + dt a)                      (joints exactly at the step's midpoint)
//   vm = [base(qm, h + dt/2 [m g; 0], vj'); vj']          base(q, h, vj) = A_b(q)^-1 (h - A_j(q)
//   vj) q' = q (+) dt vm,   v' = [base(q', h', vj'); vj']
//
// so A(q') v' = h' holds to round-off at every knot, and the base moves by the midpoint rule of
// the momentum map (a joint motion that goes back and forth turns the trunk by nothing, as in
// continuous time, while Euler's left-point rule would turn it by O(dt^2 |vj|^2) per stroke).
#include "mato/core/types.hpp"
#include "mato/model/data.hpp"
#include "mato/model/model.hpp"
#include "mato/wholebody/centroidal_derivatives.hpp"
#include "mato/wholebody/integrator.hpp"

namespace mato::wholebody {

// Workspace (one per node): its own model::Data, so the caller's kinematics stay untouched.
struct FlightStepData final : IntegratorData {
  explicit FlightStepData(const model::Model& model);
  model::Data pin;
  MomentumDerivativeData momentum;
  VecX vbar, vm, qm, qn, vn;  // Euler velocity, midpoint velocity, midpoint / next configuration
  Vec6 h0;                    // A(q) v
  MatX A, Hq;                 // 6 x nv scratch: A(.) and d(A(.) v)/dq
  MatX Dvbar, Dh, Dqm, Dvm, Dqn;  // nv (or 6) x (2 nv + nu): linearisations in [dq; dv; du]
};

// x' of the step above, given a = forward dynamics at (q, v, tau).
void flight_step(const model::Model& model, FlightStepData& data, const ConstVecRef& q,
                 const ConstVecRef& v, const ConstVecRef& a, double dt, VecRef x_next);

// x' and its Jacobians (tangent space, as MultibodyState): a_q, a_v (nv x nv), a_u (nv x nu)
// are the derivatives of the acceleration in the state tangent and the controls.
void flight_step_derivatives(const model::Model& model, FlightStepData& data, const ConstVecRef& q,
                             const ConstVecRef& v, const ConstVecRef& a, const ConstMatRef& a_q,
                             const ConstMatRef& a_v, const ConstMatRef& a_u, double dt,
                             VecRef x_next, MatRef Fx, MatRef Fu);

// The step above as a flight node's integrator (wholebody_actions.hpp).
class MomentumConservingStep final : public Integrator {
 public:
  std::unique_ptr<IntegratorData> create_data(const model::Model& model) const override;
  void step(const model::Model& model, IntegratorData& data, const ConstVecRef& q,
            const ConstVecRef& v, const ConstVecRef& a, double dt, VecRef x_next) const override;
  // Writes x' into x_next.
  void step_derivatives(const model::Model& model, IntegratorData& data, const ConstVecRef& q,
                        const ConstVecRef& v, const ConstVecRef& a, const ConstMatRef& a_q,
                        const ConstMatRef& a_v, const ConstMatRef& a_u, double dt, VecRef x_next,
                        MatRef Fx, MatRef Fu) const override;
  bool flight_only() const override { return true; }
  std::string name() const override { return "momentum-conserving"; }
};

}  // namespace mato::wholebody
