#pragma once
// The centroidal tracking residuals of Formulation 2's Psi_wbd: the CoM X_r(q) - r_ref and the
// centroidal momentum A(q) v - h_ref ([linear; angular], angular about the CoM). Both read the
// knot's kinematics from KnotShared (knot_shared.hpp).
#include <memory>

#include "mato/model/model.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/knot_shared.hpp"

namespace mato::wholebody {

// r = c(q) - target (3), over the configuration columns; dc/dq = A_linear(q) / m.
class ComResidual final : public ocp::Residual {
 public:
  ComResidual(std::shared_ptr<const model::Model> model, int nu, Vec3 target);
  void calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                 const ConstVecRef& u) const override;

 private:
  std::shared_ptr<const model::Model> model_;
  Vec3 target_;
};

// r = h(q, v) - target (6), over the whole state; Jacobian [dh/dq, A(q)].
class MomentumResidual final : public ocp::Residual {
 public:
  MomentumResidual(std::shared_ptr<const model::Model> model, int nu, Vec6 target);
  void calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                 const ConstVecRef& u) const override;

 private:
  std::shared_ptr<const model::Model> model_;
  Vec6 target_;
};

}  // namespace mato::wholebody
