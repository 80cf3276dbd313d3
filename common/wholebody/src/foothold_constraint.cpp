#include "mato/wholebody/foothold_constraint.hpp"

#include "constraint_support.hpp"
#include "mato/model/jacobian.hpp"

namespace mato::wholebody {

FootholdConstraint::FootholdConstraint(std::shared_ptr<const model::Model> model,
                                       std::array<model::FrameIndex, kNumLegs> feet, int nu,
                                       const motion::ContactSet& contacts,
                                       const motion::ContactSet& landing)
    : ocp::Residual(2 * motion::count(landing), 2 * model->nv, nu, {0, model->nv}, false),
      model_(std::move(model)), feet_(feet) {
  int c = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const bool stance = contacts[static_cast<std::size_t>(leg)];
    const bool landed = landing[static_cast<std::size_t>(leg)];
    ensure(stance || !landed, "FootholdConstraint: leg {} lands but is not in stance", leg);
    if (landed) landed_.push_back({leg, c});
    if (stance) ++c;
  }
}

std::unique_ptr<ocp::ResidualData> FootholdConstraint::create_data(ocp::SharedData* shared) const {
  return std::make_unique<detail::PointJacobianData>(*this, shared, model_->nv);
}

template <bool Diff> void FootholdConstraint::compute(ocp::ResidualData& data) const {
  const KnotShared& s = detail::knot_shared(data, "FootholdConstraint");
  for (std::size_t i = 0; i < landed_.size(); ++i) {
    const auto [leg, contact] = landed_[i];
    ensure(static_cast<int>(s.anchors.size()) > contact, "FootholdConstraint: no anchor for leg {}",
           leg);
    const auto row = static_cast<Eigen::Index>(2 * i);
    const model::FrameIndex frame = feet_[static_cast<std::size_t>(leg)];
    const Vec3 e = (detail::foot_position(*model_, *s.pin, frame) -
                    s.anchors[static_cast<std::size_t>(contact)]) /
                   detail::kDistanceUnit;
    data.r.segment<2>(row) = e.head<2>();
    if (Diff) {
      MatX& J = detail::point_jacobian_scratch(data);
      model::frame_point_jacobian(*model_, *s.pin, frame, J);
      data.Rx.middleRows<2>(row) = J.topRows<2>() / detail::kDistanceUnit;
    }
  }
}

void FootholdConstraint::calc(ocp::ResidualData& data, const ConstVecRef&,
                              const ConstVecRef&) const {
  compute<false>(data);
}

void FootholdConstraint::calc_diff(ocp::ResidualData& data, const ConstVecRef&,
                                   const ConstVecRef&) const {
  compute<true>(data);
}

}  // namespace mato::wholebody
