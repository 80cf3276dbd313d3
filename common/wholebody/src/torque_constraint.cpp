#include "mato/wholebody/torque_constraint.hpp"

#include "constraint_support.hpp"

namespace mato::wholebody {

TorqueConstraint::TorqueConstraint(std::shared_ptr<const model::Model> model)
    : ocp::Residual(2 * (model->nv - 6), 2 * model->nv, model->nv - 6, {0, 0}, true),
      model_(std::move(model)) {
  for (int j = 6; j < model_->nv; ++j) {
    ensure(model_->effort_limit[j] > 0.0, "TorqueConstraint: dof {} has effort limit {}", j,
           model_->effort_limit[j]);
  }
}

std::unique_ptr<ocp::ResidualData> TorqueConstraint::create_data(ocp::SharedData* shared) const {
  auto data = ocp::Residual::create_data(shared);
  for (int j = 0; j < nu(); ++j) {
    const double limit = model_->effort_limit[6 + j];
    data->Ru(2 * j, j) = 1.0 / limit;
    data->Ru(2 * j + 1, j) = -1.0 / limit;
  }
  return data;
}

void TorqueConstraint::calc(ocp::ResidualData& data, const ConstVecRef&,
                            const ConstVecRef& u) const {
  for (int j = 0; j < nu(); ++j) {
    const double limit = model_->effort_limit[6 + j];
    data.r[2 * j] = (u[j] - limit) / limit;
    data.r[2 * j + 1] = (-u[j] - limit) / limit;
  }
}

void TorqueConstraint::calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                                 const ConstVecRef& u) const {
  calc(data, x, u);  // Ru constant since create_data
}

}  // namespace mato::wholebody
