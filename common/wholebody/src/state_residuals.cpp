#include "mato/wholebody/state_residuals.hpp"

#include "mato/core/error.hpp"
#include "mato/model/configuration.hpp"
#include "so3.hpp"

namespace mato::wholebody {

PostureResidual::PostureResidual(std::shared_ptr<const model::Model> model, int nu, VecX posture)
    : ocp::Residual(model->nv, 2 * model->nv, nu, {0, model->nv}, false),
      model_(std::move(model)),
      posture_(std::move(posture)) {
  ensure(posture_.size() == model_->nq, "PostureResidual: posture has {} entries, expected nq = {}",
         posture_.size(), model_->nq);
}

std::unique_ptr<ocp::ResidualData> PostureResidual::create_data(ocp::SharedData* shared) const {
  auto data = ocp::Residual::create_data(shared);
  data->Rx.setIdentity();  // calc_diff writes only the base rotation block
  return data;
}

void PostureResidual::calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef&) const {
  model::difference(*model_, posture_, x.head(model_->nq), data.r);
}

void PostureResidual::calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                                const ConstVecRef& u) const {
  calc(data, x, u);
  data.Rx.block<3, 3>(3, 3) = so3::left_jacobian_inverse(data.r.segment<3>(3));
}

VelocityResidual::VelocityResidual(std::shared_ptr<const model::Model> model, int nu, VecX target)
    : ocp::Residual(model->nv, 2 * model->nv, nu, {model->nv, model->nv}, false),
      model_(std::move(model)),
      target_(std::move(target)) {
  ensure(target_.size() == model_->nv, "VelocityResidual: target has {} entries, expected nv = {}",
         target_.size(), model_->nv);
}

std::unique_ptr<ocp::ResidualData> VelocityResidual::create_data(ocp::SharedData* shared) const {
  auto data = ocp::Residual::create_data(shared);
  data->Rx.setIdentity();
  return data;
}

void VelocityResidual::calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef&) const {
  data.r = x.tail(model_->nv) - target_;
}

void VelocityResidual::calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                                 const ConstVecRef& u) const {
  calc(data, x, u);  // Rx = I since create_data
}

JointPositionResidual::JointPositionResidual(std::shared_ptr<const model::Model> model, int nu)
    : ocp::Residual(model->nv - 6, 2 * model->nv, nu, {6, model->nv - 6}, false),
      model_(std::move(model)) {}

std::unique_ptr<ocp::ResidualData> JointPositionResidual::create_data(ocp::SharedData* shared) const {
  auto data = ocp::Residual::create_data(shared);
  data->Rx.setIdentity();
  return data;
}

void JointPositionResidual::calc(ocp::ResidualData& data, const ConstVecRef& x,
                                 const ConstVecRef&) const {
  data.r = x.segment(7, model_->nv - 6);  // after the base's position and quaternion
}

void JointPositionResidual::calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                                      const ConstVecRef& u) const {
  calc(data, x, u);  // Rx = I since create_data
}

}  // namespace mato::wholebody
