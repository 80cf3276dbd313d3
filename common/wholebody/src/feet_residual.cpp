#include "mato/wholebody/feet_residual.hpp"

#include "contact_geometry.hpp"
#include "mato/model/jacobian.hpp"

namespace mato::wholebody {

FeetResidual::FeetResidual(std::shared_ptr<const model::Model> model,
                           std::array<model::FrameIndex, kNumLegs> feet, int nu,
                           motion::LegVectors targets)
    : ocp::Residual(3 * kNumLegs, 2 * model->nv, nu, {0, model->nv}, false),
      model_(std::move(model)), feet_(feet), targets_(std::move(targets)) {}

void FeetResidual::calc(ocp::ResidualData& data, const ConstVecRef&, const ConstVecRef&) const {
  const model::Data& pin = *static_cast<const KnotShared&>(*data.shared).pin;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    data.r.segment<3>(3 * leg) =
        detail::foot_position(*model_, pin, feet_[static_cast<std::size_t>(leg)]) -
        targets_.col(leg);
  }
}

void FeetResidual::calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                             const ConstVecRef& u) const {
  calc(data, x, u);
  const model::Data& pin = *static_cast<const KnotShared&>(*data.shared).pin;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    model::frame_point_jacobian(*model_, pin, feet_[static_cast<std::size_t>(leg)],
                                data.Rx.middleRows(3 * leg, 3));
  }
}

}  // namespace mato::wholebody
