#pragma once
// Constraint term (knot_constraints.hpp) `torque`, running knots: every joint torque within the
// robot YAML's effort limit, (u_j - effort_j) / effort_j <= 0 and (-u_j - effort_j) / effort_j
// <= 0 (2 rows per joint). It depends on u only; its Jacobian is constant (+-1 / effort), set
// when its data is made.
#include <memory>

#include "mato/model/model.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

class TorqueConstraint final : public ocp::Residual {
 public:
  // nu = nv - 6: u are the joint torques.
  explicit TorqueConstraint(std::shared_ptr<const model::Model> model);
  std::unique_ptr<ocp::ResidualData> create_data(ocp::SharedData* shared) const override;
  void calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                 const ConstVecRef& u) const override;

 private:
  std::shared_ptr<const model::Model> model_;
};

}  // namespace mato::wholebody
