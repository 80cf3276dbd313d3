#include "mato/wholebody/state_residuals.hpp"

#include "mato/core/error.hpp"
#include "mato/model/configuration.hpp"
#include "so3.hpp"

namespace mato::wholebody {

PostureResidual::PostureResidual(std::shared_ptr<const model::Model> model, int nu, VecX posture)
    : ocp::Residual(model->nv, 2 * model->nv, nu, {0, model->nv}, false), model_(std::move(model)),
      posture_(std::move(posture)) {
  ensure(posture_.size() == model_->nq, "PostureResidual: posture has {} entries, expected nq = {}",
         posture_.size(), model_->nq);
}

std::unique_ptr<ocp::ResidualData> PostureResidual::create_data(ocp::SharedData* shared) const {
  auto data = ocp::Residual::create_data(shared);
  data->Rx.setIdentity();  // calc_diff writes only the base rotation block
  return data;
}

void PostureResidual::calc(ocp::ResidualData& data, const ConstVecRef& x,
                           const ConstVecRef&) const {
  model::difference(*model_, posture_, x.head(model_->nq), data.r);
}

void PostureResidual::calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                                const ConstVecRef& u) const {
  calc(data, x, u);
  data.Rx.block<3, 3>(3, 3) = so3::left_jacobian_inverse(data.r.segment<3>(3));
}

std::shared_ptr<const ocp::Residual> velocity_residual(const model::Model& model, int nu,
                                                       VecX target) {
  ensure(target.size() == model.nv, "velocity residual: target has {} entries, expected nv = {}",
         target.size(), model.nv);
  return std::make_shared<ocp::CoordinateResidual>(2 * model.nv, nu, model.nq, model.nv,
                                                   std::move(target));
}

std::shared_ptr<const ocp::Residual> joint_position_residual(const model::Model& model, int nu) {
  // The joint angles follow the base's position and quaternion in q, its 6 columns in the tangent.
  return std::make_shared<ocp::CoordinateResidual>(2 * model.nv, nu, 7, 6,
                                                   VecX::Zero(model.nv - 6));
}

}  // namespace mato::wholebody
