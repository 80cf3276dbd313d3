#include "mato/wholebody/force_step_constraint.hpp"

#include <cmath>

#include "constraint_support.hpp"

namespace mato::wholebody {

namespace {

int neighbours_of(const motion::ContactSet& contacts, const motion::ContactSet& previous,
                  const motion::ContactSet& next) {
  int n = 0;
  for (std::size_t leg = 0; leg < contacts.size(); ++leg) {
    if (!contacts[leg]) continue;
    n += (previous[leg] ? 1 : 0) + (next[leg] ? 1 : 0);
  }
  return n;
}

// The neighbour's force for the leg's block, checked against the contact count.
const Vec3& neighbour_force(const KnotShared& s, int block, bool next, int contacts) {
  const std::span<const Vec3>& forces = next ? s.next_forces : s.previous_forces;
  ensure(static_cast<int>(forces.size()) == contacts,
         "ForceStepConstraint: {} {} forces for {} contacts", forces.size(),
         next ? "next" : "previous", contacts);
  return forces[static_cast<std::size_t>(block)];
}

}  // namespace

ForceStepConstraint::ForceStepConstraint(int ndx, int nu, const motion::ContactSet& contacts,
                                         const motion::ContactSet& previous,
                                         const motion::ContactSet& next, double step, double unit)
    : ocp::Residual(6 * neighbours_of(contacts, previous, next), ndx, nu, {0, ndx}, nu > 0),
      contacts_(motion::count(contacts)), step_(step), unit_(unit) {
  ensure(unit > 0.0, "ForceStepConstraint: unit must be positive, got {}", unit);
  ensure(std::isfinite(step) && step >= 0.0,
         "ForceStepConstraint: step must be a finite force >= 0, got {} N", step);
  int block = 0;
  for (std::size_t leg = 0; leg < contacts.size(); ++leg) {
    if (!contacts[leg]) continue;
    if (previous[leg]) neighbours_.push_back({block, false});
    if (next[leg]) neighbours_.push_back({block, true});
    ++block;
  }
}

void ForceStepConstraint::calc(ocp::ResidualData& data, const ConstVecRef&,
                               const ConstVecRef&) const {
  const KnotShared& s = detail::knot_forces(data, "ForceStepConstraint", contacts_);
  int row = 0;
  for (const Neighbour& n : neighbours_) {
    const Vec3 change =
        s.lambda->segment<3>(3 * n.block) - neighbour_force(s, n.block, n.next, contacts_);
    for (int axis = 0; axis < 3; ++axis) {
      data.r[row++] = (change[axis] - step_) / unit_;
      data.r[row++] = (-change[axis] - step_) / unit_;
    }
  }
}

void ForceStepConstraint::calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                                    const ConstVecRef& u) const {
  calc(data, x, u);
  const KnotShared& s =
      detail::knot_force_derivatives(data, "ForceStepConstraint", contacts_, uses_u());
  int row = 0;
  for (const Neighbour& n : neighbours_) {
    for (int axis = 0; axis < 3; ++axis) {
      const Vec3 w = Vec3::Unit(axis) / unit_;
      detail::force_row_jacobian(data, row++, w, s, n.block, uses_u());
      detail::force_row_jacobian(data, row++, -w, s, n.block, uses_u());
    }
  }
}

}  // namespace mato::wholebody
