#include "mato/wholebody/stance_speed_constraint.hpp"

#include "constraint_support.hpp"
#include "mato/model/jacobian.hpp"

namespace mato::wholebody {

StanceSpeedConstraint::StanceSpeedConstraint(std::shared_ptr<const model::Model> model,
                                             std::array<model::FrameIndex, kNumLegs> feet, int nu,
                                             const motion::ContactSet& contacts, double band)
    : ocp::Residual(6 * motion::count(contacts), 2 * model->nv, nu, {0, 2 * model->nv}, false),
      model_(std::move(model)), feet_(feet), band_(band / detail::kSpeedUnit) {
  ensure(band > 0.0, "StanceSpeedConstraint: band must be positive, got {}", band);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (contacts[static_cast<std::size_t>(leg)]) legs_.push_back(leg);
  }
}

std::unique_ptr<ocp::ResidualData> StanceSpeedConstraint::create_data(
    ocp::SharedData* shared) const {
  return std::make_unique<detail::PointJacobianData>(*this, shared, model_->nv);
}

template <bool Diff>
void StanceSpeedConstraint::compute(ocp::ResidualData& data, const ConstVecRef& x) const {
  const int nv = model_->nv;
  const KnotShared& s = detail::knot_shared(data, "StanceSpeedConstraint");
  const auto v = x.tail(nv);
  if (Diff) {
    ensure(s.contact_dv_dq && s.contact_dv_dq->rows() >= nr() / 2 && s.contact_dv_dq->cols() == nv,
           "StanceSpeedConstraint: derivatives without the stance feet's d(J v)/dq");
  }
  MatX& J = detail::point_jacobian_scratch(data);
  for (std::size_t c = 0; c < legs_.size(); ++c) {
    model::frame_point_jacobian(*model_, *s.pin, feet_[static_cast<std::size_t>(legs_[c])], J);
    const Vec3 speed = J * v / detail::kSpeedUnit;
    const auto row = static_cast<Eigen::Index>(6 * c);
    for (int i = 0; i < 3; ++i) {
      data.r[row + i] = speed[i] - band_;
      data.r[row + 3 + i] = -speed[i] - band_;
      if (Diff) {
        const auto dq =
            s.contact_dv_dq->row(static_cast<Eigen::Index>(3 * c) + i) / detail::kSpeedUnit;
        const auto dv = J.row(i) / detail::kSpeedUnit;
        data.Rx.row(row + i).head(nv) = dq;
        data.Rx.row(row + i).tail(nv) = dv;
        data.Rx.row(row + 3 + i).head(nv) = -dq;
        data.Rx.row(row + 3 + i).tail(nv) = -dv;
      }
    }
  }
}

void StanceSpeedConstraint::calc(ocp::ResidualData& data, const ConstVecRef& x,
                                 const ConstVecRef&) const {
  compute<false>(data, x);
}

void StanceSpeedConstraint::calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                                      const ConstVecRef&) const {
  compute<true>(data, x);
}

}  // namespace mato::wholebody
