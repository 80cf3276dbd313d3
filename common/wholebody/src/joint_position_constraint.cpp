#include "mato/wholebody/joint_position_constraint.hpp"

#include "constraint_support.hpp"

namespace mato::wholebody {

// The joint angles follow the base's position and quaternion in q (7 entries), its 6 columns in
// the tangent.
JointPositionConstraint::JointPositionConstraint(std::shared_ptr<const model::Model> model, int nu)
    : ocp::Residual(2 * (model->nv - 6), 2 * model->nv, nu, {6, model->nv - 6}, false),
      model_(std::move(model)) {}

std::unique_ptr<ocp::ResidualData> JointPositionConstraint::create_data(
    ocp::SharedData* shared) const {
  auto data = ocp::Residual::create_data(shared);
  for (int j = 0; j < nr() / 2; ++j) {
    data->Rx(2 * j, j) = 1.0 / detail::kAngleUnit;
    data->Rx(2 * j + 1, j) = -1.0 / detail::kAngleUnit;
  }
  return data;
}

void JointPositionConstraint::calc(ocp::ResidualData& data, const ConstVecRef& x,
                                   const ConstVecRef&) const {
  const model::Model& m = *model_;
  for (int j = 0; j < nr() / 2; ++j) {
    const int iq = 7 + j;
    data.r[2 * j] = (x[iq] - m.upper_position_limit[iq]) / detail::kAngleUnit;
    data.r[2 * j + 1] = (m.lower_position_limit[iq] - x[iq]) / detail::kAngleUnit;
  }
}

void JointPositionConstraint::calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                                        const ConstVecRef& u) const {
  calc(data, x, u);  // Rx constant since create_data
}

}  // namespace mato::wholebody
