#include "mato/ocp/bound_constraint.hpp"

#include <cmath>

#include "mato/core/error.hpp"

namespace mato::ocp {

namespace {

int bound_count(const VecX& lower) { return static_cast<int>(lower.size()); }

Residual::Columns bound_columns(const BoundConstraint::Slice& slice, int n) {
  if (slice.over == BoundConstraint::Over::Control) return {0, 0};
  return {slice.column, n};
}

}  // namespace

BoundConstraint::BoundConstraint(int ndx, int nu, Slice slice, VecX lower, VecX upper, VecX scale)
    : Residual(2 * bound_count(lower), ndx, nu, bound_columns(slice, bound_count(lower)),
               slice.over == Over::Control),
      slice_(slice), lower_(std::move(lower)), upper_(std::move(upper)), scale_(std::move(scale)) {
  const auto n = lower_.size();
  ensure(upper_.size() == n && scale_.size() == n,
         "BoundConstraint: lower, upper and scale have sizes {}, {} and {}", n, upper_.size(),
         scale_.size());
  ensure(slice_.first >= 0, "BoundConstraint: first coordinate {} < 0", slice_.first);
  if (slice_.over == Over::Control) {
    ensure(slice_.first + n <= nu, "BoundConstraint: controls [{}, {}) outside the node's {}",
           slice_.first, slice_.first + n, nu);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    ensure(lower_[i] <= upper_[i], "BoundConstraint: coordinate {} has lower {} > upper {}", i,
           lower_[i], upper_[i]);
    ensure(scale_[i] > 0.0 && std::isfinite(scale_[i]),
           "BoundConstraint: coordinate {} has scale {}, not positive and finite", i, scale_[i]);
  }
}

std::unique_ptr<ResidualData> BoundConstraint::create_data(SharedData* shared) const {
  auto data = Residual::create_data(shared);
  MatX& J = slice_.over == Over::Control ? data->Ru : data->Rx;
  const int column0 = slice_.over == Over::Control ? slice_.first : 0;
  for (Eigen::Index i = 0; i < lower_.size(); ++i) {
    J(2 * i, column0 + i) = 1.0 / scale_[i];
    J(2 * i + 1, column0 + i) = -1.0 / scale_[i];
  }
  return data;
}

void BoundConstraint::calc(ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const {
  const ConstVecRef& source = slice_.over == Over::Control ? u : x;
  ensure(slice_.first + lower_.size() <= source.size(),
         "BoundConstraint: coordinates [{}, {}) outside a {} of size {}", slice_.first,
         slice_.first + lower_.size(), slice_.over == Over::Control ? "control" : "state",
         source.size());
  for (Eigen::Index i = 0; i < lower_.size(); ++i) {
    const double z = source[slice_.first + i];
    data.r[2 * i] = (z - upper_[i]) / scale_[i];
    data.r[2 * i + 1] = (lower_[i] - z) / scale_[i];
  }
}

void BoundConstraint::calc_diff(ResidualData& data, const ConstVecRef& x,
                                const ConstVecRef& u) const {
  calc(data, x, u);  // Rx or Ru constant since create_data
}

}  // namespace mato::ocp
