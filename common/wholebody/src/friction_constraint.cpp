#include "mato/wholebody/friction_constraint.hpp"

#include "constraint_support.hpp"

namespace mato::wholebody {

FrictionConstraint::FrictionConstraint(int ndx, int nu, const motion::ContactSet& contacts,
                                       const std::array<Vec3, kNumLegs>& normals, double friction,
                                       double unit)
    : ocp::Residual(5 * motion::count(contacts), ndx, nu, {0, ndx}, nu > 0), unit_(unit) {
  ensure(friction > 0.0 && std::isfinite(friction),
         "FrictionConstraint: friction coefficient must be positive, got {}", friction);
  ensure(unit > 0.0, "FrictionConstraint: unit must be positive, got {}", unit);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!contacts[static_cast<std::size_t>(leg)]) continue;
    for (const Vec3& a :
         detail::inscribed_pyramid(normals[static_cast<std::size_t>(leg)], friction)) {
      rows_.push_back(a);
    }
  }
}

void FrictionConstraint::calc(ocp::ResidualData& data, const ConstVecRef&,
                              const ConstVecRef&) const {
  const KnotShared& s = detail::knot_forces(data, "FrictionConstraint", nr() / 5);
  for (int i = 0; i < nr(); ++i) {
    const Vec3 f = s.lambda->segment<3>(3 * (i / 5));
    data.r[i] = rows_[static_cast<std::size_t>(i)].dot(f) / unit_;
  }
}

void FrictionConstraint::calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                                   const ConstVecRef& u) const {
  calc(data, x, u);
  const KnotShared& s =
      detail::knot_force_derivatives(data, "FrictionConstraint", nr() / 5, uses_u());
  for (int i = 0; i < nr(); ++i)
    detail::force_row_jacobian(data, i, rows_[static_cast<std::size_t>(i)] / unit_, s, i / 5,
                               uses_u());
}

}  // namespace mato::wholebody
