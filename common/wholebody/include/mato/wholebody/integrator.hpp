#pragma once
// How a running node of Formulation 2 turns the acceleration at the start of its step into the
// next state, x = [q; v] -> x' on MultibodyState's manifold. The contact action model
// (wholebody_actions.hpp) computes the acceleration a(q, v, tau) of its contact or free
// dynamics and its derivatives, and hands them to its integrator:
//
//  * SemiImplicitEuler (semi_implicit_euler.hpp): v' = v + dt a, q' = q (+) dt v';
//  * MomentumConservingStep (flight_step.hpp): joints as Euler, the base moved so that the
//    centroidal momentum follows dh/dt = [m g; 0] exactly; flight nodes only.
#include <memory>
#include <string>

#include "mato/model/model.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

using ConstMatRef = Eigen::Ref<const Eigen::MatrixXd>;

// An integrator's workspace for one node.
struct IntegratorData {
  virtual ~IntegratorData() = default;
};

class Integrator {
 public:
  virtual ~Integrator() = default;

  virtual std::unique_ptr<IntegratorData> create_data(const model::Model& model) const = 0;
  // x' from (q, v) and the acceleration a over a step of dt.
  virtual void step(const model::Model& model, IntegratorData& data, const ConstVecRef& q,
                    const ConstVecRef& v, const ConstVecRef& a, double dt, VecRef x_next) const = 0;
  // The Jacobians of x' in the state tangent (Fx, 2 nv x 2 nv) and the controls (Fu,
  // 2 nv x nu) from those of the acceleration: a_q, a_v (nv x nv), a_u (nv x nu). An
  // integrator may write x' into x_next on the way (the momentum-conserving step does).
  virtual void step_derivatives(const model::Model& model, IntegratorData& data,
                                const ConstVecRef& q, const ConstVecRef& v, const ConstVecRef& a,
                                const ConstMatRef& a_q, const ConstMatRef& a_v,
                                const ConstMatRef& a_u, double dt, VecRef x_next, MatRef Fx,
                                MatRef Fu) const = 0;
  // True when the step assumes that no contact force acts (a node with contacts refuses it).
  virtual bool flight_only() const = 0;
  virtual std::string name() const = 0;
};

}  // namespace mato::wholebody
