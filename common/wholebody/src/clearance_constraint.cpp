#include "mato/wholebody/clearance_constraint.hpp"

#include "constraint_support.hpp"
#include "mato/model/jacobian.hpp"

namespace mato::wholebody {

ClearanceConstraint::ClearanceConstraint(std::shared_ptr<const model::Model> model,
                                         std::array<model::FrameIndex, kNumLegs> feet, int nu,
                                         const motion::ContactSet& legs,
                                         std::shared_ptr<const motion::Terrain> terrain,
                                         double foot_radius,
                                         const std::array<double, kNumLegs>& clearance)
    : ocp::Residual(motion::count(legs), 2 * model->nv, nu, {0, model->nv}, false),
      model_(std::move(model)), feet_(feet), terrain_(std::move(terrain)),
      foot_radius_(foot_radius), clearance_(clearance) {
  ensure(terrain_ != nullptr, "ClearanceConstraint: needs a terrain");
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (legs[static_cast<std::size_t>(leg)]) legs_.push_back(leg);
  }
}

std::unique_ptr<ocp::ResidualData> ClearanceConstraint::create_data(ocp::SharedData* shared) const {
  return std::make_unique<detail::PointJacobianData>(*this, shared, model_->nv);
}

template <bool Diff> void ClearanceConstraint::compute(ocp::ResidualData& data) const {
  const model::Data& pin = *detail::knot_shared(data, "ClearanceConstraint").pin;
  for (int i = 0; i < nr(); ++i) {
    const auto leg = static_cast<std::size_t>(legs_[static_cast<std::size_t>(i)]);
    Vec3 grad;
    const Vec3 foot = detail::foot_position(*model_, pin, feet_[leg]);
    const double d = detail::sphere_distance(*terrain_, foot, foot_radius_, grad);
    if (!std::isfinite(d)) {
      data.r[i] = -1.0;  // no terrain anywhere: a swing foot is free
      if (Diff) data.Rx.row(i).setZero();
      continue;
    }
    data.r[i] = -(d - clearance_[leg]) / detail::kDistanceUnit;
    if (Diff) {
      MatX& J = detail::point_jacobian_scratch(data);
      model::frame_point_jacobian(*model_, pin, feet_[leg], J);
      data.Rx.row(i).noalias() = (-1.0 / detail::kDistanceUnit) * grad.transpose() * J;
    }
  }
}

void ClearanceConstraint::calc(ocp::ResidualData& data, const ConstVecRef&,
                               const ConstVecRef&) const {
  compute<false>(data);
}

void ClearanceConstraint::calc_diff(ocp::ResidualData& data, const ConstVecRef&,
                                    const ConstVecRef&) const {
  compute<true>(data);
}

}  // namespace mato::wholebody
