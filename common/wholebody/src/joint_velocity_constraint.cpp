#include "mato/wholebody/joint_velocity_constraint.hpp"

#include "constraint_support.hpp"

namespace mato::wholebody {

JointVelocityConstraint::JointVelocityConstraint(std::shared_ptr<const model::Model> model, int nu)
    : ocp::Residual(2 * (model->nv - 6), 2 * model->nv, nu, {model->nv + 6, model->nv - 6}, false),
      model_(std::move(model)) {
  for (int j = 6; j < model_->nv; ++j) {
    ensure(model_->velocity_limit[j] > 0.0, "JointVelocityConstraint: dof {} has speed limit {}", j,
           model_->velocity_limit[j]);
  }
}

std::unique_ptr<ocp::ResidualData> JointVelocityConstraint::create_data(
    ocp::SharedData* shared) const {
  auto data = ocp::Residual::create_data(shared);
  for (int j = 0; j < nr() / 2; ++j) {
    const double limit = model_->velocity_limit[6 + j];
    data->Rx(2 * j, j) = 1.0 / limit;
    data->Rx(2 * j + 1, j) = -1.0 / limit;
  }
  return data;
}

void JointVelocityConstraint::calc(ocp::ResidualData& data, const ConstVecRef& x,
                                   const ConstVecRef&) const {
  const model::Model& m = *model_;
  for (int j = 0; j < nr() / 2; ++j) {
    const double w = x[m.nq + 6 + j];
    const double limit = m.velocity_limit[6 + j];
    data.r[2 * j] = (w - limit) / limit;
    data.r[2 * j + 1] = (-w - limit) / limit;
  }
}

void JointVelocityConstraint::calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                                        const ConstVecRef& u) const {
  calc(data, x, u);  // Rx constant since create_data
}

}  // namespace mato::wholebody
