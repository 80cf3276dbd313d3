#include "mato/wholebody/force_residuals.hpp"

#include "contact_geometry.hpp"
#include "mato/core/error.hpp"

namespace mato::wholebody {

namespace {

const KnotShared& shared_of(const ocp::ResidualData& data) {
  return static_cast<const KnotShared&>(*data.shared);
}

void check_forces(const KnotShared& s, int rows) {
  ensure(s.lambda && s.lambda->size() == rows,
         "force residual: {} contact forces for {} stance entries", s.lambda ? s.lambda->size() : 0,
         rows);
}

void check_force_derivatives(const KnotShared& s) {
  ensure(s.lambda_x && s.lambda_u, "force residual: derivatives without the forces' derivatives");
}

}  // namespace

FrictionPyramidResidual::FrictionPyramidResidual(int ndx, int nu, const motion::ContactSet& stance,
                                                 const std::array<Vec3, kNumLegs>& normals,
                                                 double friction)
    : ocp::Residual(5 * motion::count(stance), ndx, nu, {0, ndx}, nu > 0) {
  ensure(friction > 0.0, "FrictionPyramidResidual: friction coefficient must be positive");
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!stance[static_cast<std::size_t>(leg)]) continue;
    const Vec3& n = normals[static_cast<std::size_t>(leg)];
    Vec3 t1, t2;
    detail::tangents(n, t1, t2);
    for (const Vec3& row : {Vec3(n), Vec3(friction * n - t1), Vec3(friction * n + t1),
                            Vec3(friction * n - t2), Vec3(friction * n + t2)}) {
      rows_.push_back(row);
    }
  }
}

void FrictionPyramidResidual::calc(ocp::ResidualData& data, const ConstVecRef&,
                                   const ConstVecRef&) const {
  const KnotShared& s = shared_of(data);
  check_forces(s, 3 * (nr() / 5));
  for (int i = 0; i < nr(); ++i) {
    data.r[i] = rows_[static_cast<std::size_t>(i)].dot(s.lambda->segment<3>(3 * (i / 5)));
  }
}

void FrictionPyramidResidual::calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                                        const ConstVecRef& u) const {
  calc(data, x, u);
  const KnotShared& s = shared_of(data);
  check_force_derivatives(s);
  for (int i = 0; i < nr(); ++i) {
    const Vec3& row = rows_[static_cast<std::size_t>(i)];
    data.Rx.row(i).noalias() = row.transpose() * s.lambda_x->middleRows(3 * (i / 5), 3);
    if (uses_u())
      data.Ru.row(i).noalias() = row.transpose() * s.lambda_u->middleRows(3 * (i / 5), 3);
  }
}

ContactForceResidual::ContactForceResidual(int ndx, int nu, const motion::ContactSet& stance,
                                           const motion::LegVectors& targets)
    : ocp::Residual(3 * motion::count(stance), ndx, nu, {0, ndx}, nu > 0),
      target_(VecX::Zero(nr())) {
  int c = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (stance[static_cast<std::size_t>(leg)]) target_.segment<3>(3 * c++) = targets.col(leg);
  }
}

void ContactForceResidual::calc(ocp::ResidualData& data, const ConstVecRef&,
                                const ConstVecRef&) const {
  const KnotShared& s = shared_of(data);
  check_forces(s, nr());
  data.r = *s.lambda - target_;
}

void ContactForceResidual::calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                                     const ConstVecRef& u) const {
  calc(data, x, u);
  const KnotShared& s = shared_of(data);
  check_force_derivatives(s);
  data.Rx = *s.lambda_x;
  if (uses_u()) data.Ru = *s.lambda_u;
}

}  // namespace mato::wholebody
