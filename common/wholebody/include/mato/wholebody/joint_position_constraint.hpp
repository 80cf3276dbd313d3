#pragma once
// Constraint term (knot_constraints.hpp) `joint_position`: every joint angle within the robot
// YAML's limits, (q_j - upper_j) / 1 rad <= 0 and (lower_j - q_j) / 1 rad <= 0 (2 rows per
// joint: upper, lower), over the joints' configuration columns. Its Jacobian is constant (+-1),
// set when its data is made.
#include <memory>

#include "mato/model/model.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

class JointPositionConstraint final : public ocp::Residual {
 public:
  JointPositionConstraint(std::shared_ptr<const model::Model> model, int nu);
  std::unique_ptr<ocp::ResidualData> create_data(ocp::SharedData* shared) const override;
  void calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                 const ConstVecRef& u) const override;

 private:
  std::shared_ptr<const model::Model> model_;
};

}  // namespace mato::wholebody
