#include "mato/wholebody/centroidal_residuals.hpp"

namespace mato::wholebody {

namespace {

const KnotShared& shared_of(const ocp::ResidualData& data) {
  return static_cast<const KnotShared&>(*data.shared);
}

}  // namespace

ComResidual::ComResidual(std::shared_ptr<const model::Model> model, int nu, Vec3 target)
    : ocp::Residual(3, 2 * model->nv, nu, {0, model->nv}, false), model_(std::move(model)),
      target_(std::move(target)) {}

void ComResidual::calc(ocp::ResidualData& data, const ConstVecRef&, const ConstVecRef&) const {
  data.r = shared_of(data).pin->com - target_;
}

void ComResidual::calc_diff(ocp::ResidualData& data, const ConstVecRef&, const ConstVecRef&) const {
  const KnotShared& s = shared_of(data);
  data.r = s.pin->com - target_;
  data.Rx = s.dh_dv.topRows<3>() / s.pin->mass;  // the linear momentum is m dc/dt
}

MomentumResidual::MomentumResidual(std::shared_ptr<const model::Model> model, int nu, Vec6 target)
    : ocp::Residual(6, 2 * model->nv, nu, {0, 2 * model->nv}, false), model_(std::move(model)),
      target_(std::move(target)) {}

void MomentumResidual::calc(ocp::ResidualData& data, const ConstVecRef&, const ConstVecRef&) const {
  data.r = shared_of(data).pin->hg - target_;
}

void MomentumResidual::calc_diff(ocp::ResidualData& data, const ConstVecRef&,
                                 const ConstVecRef&) const {
  const KnotShared& s = shared_of(data);
  const int nv = model_->nv;
  data.r = s.pin->hg - target_;
  data.Rx.leftCols(nv) = s.dh_dq;
  data.Rx.rightCols(nv) = s.dh_dv;
}

}  // namespace mato::wholebody
