#pragma once
// Semi-implicit Euler on the floating-base manifold: v' = v + dt a, q' = q (+) dt v'. Its
// Jacobians: dv'/dq = dt a_q, dv'/dv = I + dt a_v, dv'/du = dt a_u; dq'/dq = I and
// dq'/d(dt v') = I except for the base rotation, exp(dt w') and J_left(dt w')
// (MultibodyState::integrate_rotation_blocks).
#include "mato/wholebody/integrator.hpp"

namespace mato::wholebody {

class SemiImplicitEuler final : public Integrator {
 public:
  std::unique_ptr<IntegratorData> create_data(const model::Model& model) const override;
  void step(const model::Model& model, IntegratorData& data, const ConstVecRef& q,
            const ConstVecRef& v, const ConstVecRef& a, double dt, VecRef x_next) const override;
  // Leaves x_next alone.
  void step_derivatives(const model::Model& model, IntegratorData& data, const ConstVecRef& q,
                        const ConstVecRef& v, const ConstVecRef& a, const ConstMatRef& a_q,
                        const ConstMatRef& a_v, const ConstMatRef& a_u, double dt, VecRef x_next,
                        MatRef Fx, MatRef Fu) const override;
  bool flight_only() const override { return false; }
  std::string name() const override { return "semi-implicit Euler"; }
};

}  // namespace mato::wholebody
