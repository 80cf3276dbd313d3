#pragma once
// Constraint term (knot_constraints.hpp) `joint_velocity`: every joint speed within the robot
// YAML's operating speed limit, (v_j - limit_j) / limit_j <= 0 and (-v_j - limit_j) / limit_j
// <= 0 (2 rows per joint), over the joints' velocity columns. Its Jacobian is constant
// (+-1 / limit), set when its data is made.
#include <memory>

#include "mato/model/model.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

class JointVelocityConstraint final : public ocp::Residual {
 public:
  JointVelocityConstraint(std::shared_ptr<const model::Model> model, int nu);
  std::unique_ptr<ocp::ResidualData> create_data(ocp::SharedData* shared) const override;
  void calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                 const ConstVecRef& u) const override;

 private:
  std::shared_ptr<const model::Model> model_;
};

}  // namespace mato::wholebody
