#include "mato/wholebody/liftoff_ramp_constraint.hpp"

#include <cmath>

#include "constraint_support.hpp"

namespace mato::wholebody {

namespace {

int rows_for(const motion::ContactSet& contacts, const std::array<double, kNumLegs>& caps) {
  int n = 0;
  for (int leg = 0; leg < kNumLegs; ++leg)
    if (contacts[static_cast<std::size_t>(leg)] &&
        std::isfinite(caps[static_cast<std::size_t>(leg)]))
      ++n;
  return n;
}

}  // namespace

LiftoffRampConstraint::LiftoffRampConstraint(int ndx, int nu, const motion::ContactSet& contacts,
                                             const std::array<Vec3, kNumLegs>& normals,
                                             const std::array<double, kNumLegs>& caps, double unit)
    : ocp::Residual(rows_for(contacts, caps), ndx, nu, {0, ndx}, nu > 0),
      contacts_(motion::count(contacts)), unit_(unit) {
  ensure(unit > 0.0, "LiftoffRampConstraint: unit must be positive, got {}", unit);
  int block = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<std::size_t>(leg);
    if (!contacts[l]) continue;
    ensure(caps[l] >= 0.0, "LiftoffRampConstraint: cap of leg {} is {} N, not >= 0 (+inf: none)",
           leg, caps[l]);
    if (std::isfinite(caps[l])) {
      rows_.push_back({block, normals[l].normalized(), caps[l]});
    }
    ++block;
  }
}

void LiftoffRampConstraint::calc(ocp::ResidualData& data, const ConstVecRef&,
                                 const ConstVecRef&) const {
  const KnotShared& s = detail::knot_forces(data, "LiftoffRampConstraint", contacts_);
  for (int i = 0; i < nr(); ++i) {
    const Row& row = rows_[static_cast<std::size_t>(i)];
    data.r[i] = (row.normal.dot(s.lambda->segment<3>(3 * row.block)) - row.cap) / unit_;
  }
}

void LiftoffRampConstraint::calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                                      const ConstVecRef& u) const {
  calc(data, x, u);
  const KnotShared& s =
      detail::knot_force_derivatives(data, "LiftoffRampConstraint", contacts_, uses_u());
  for (int i = 0; i < nr(); ++i) {
    const Row& row = rows_[static_cast<std::size_t>(i)];
    detail::force_row_jacobian(data, i, row.normal / unit_, s, row.block, uses_u());
  }
}

}  // namespace mato::wholebody
