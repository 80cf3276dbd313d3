#include "mato/ocp/constraint_set.hpp"

#include <cmath>

#include "mato/core/error.hpp"
#include "mato/ocp/constraint_penalty.hpp"

namespace mato::ocp {

ConstraintSet::ConstraintSet(int ndx, int nu, double margin)
    : ndx_(ndx), nu_(nu), margin_(margin), multipliers_(std::make_shared<ConstraintMultipliers>()) {
  ensure(ndx >= 0 && nu >= 0, "ConstraintSet: ndx {} and nu {} must be >= 0", ndx, nu);
  ensure(std::isfinite(margin), "ConstraintSet: margin {} is not finite", margin);
  multipliers_->lambda = VecX::Zero(0);
}

void ConstraintSet::add(std::string name, std::shared_ptr<const Residual> residual,
                        ConstraintKind kind) {
  ensure(residual != nullptr, "ConstraintSet: term '{}' needs a residual", name);
  ensure(find(name) < 0, "ConstraintSet: a term '{}' is already there", name);
  ensure(residual->ndx() == ndx_ && residual->nu() == nu_,
         "ConstraintSet: term '{}' is for ndx {}, nu {}; the set for ndx {}, nu {}", name,
         residual->ndx(), residual->nu(), ndx_, nu_);
  ensure(residual->nr() > 0, "ConstraintSet: term '{}' has no rows", name);
  const int n = residual->nr();
  groups_.push_back({name, kind, rows_, n});
  row_kind_.insert(row_kind_.end(), static_cast<std::size_t>(n), kind);
  rows_ += n;
  terms_.push_back({std::move(name), std::move(residual), kind});
  multipliers_->lambda = VecX::Zero(rows_);
}

int ConstraintSet::find(std::string_view name) const {
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    if (terms_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

ConstraintSetData ConstraintSet::create_data(SharedData* shared) const {
  ConstraintSetData data;
  data.terms.reserve(terms_.size());
  for (const ConstraintTerm& term : terms_)
    data.terms.push_back(term.residual->create_data(shared));
  data.g = VecX::Zero(rows_);
  data.Gx = MatX::Zero(rows_, ndx_);
  data.Gu = MatX::Zero(rows_, nu_);
  return data;
}

void ConstraintSet::tighten(ConstraintSetData& data) const {
  if (margin_ == 0.0) return;
  for (int i = 0; i < rows_; ++i) {
    if (row_kind_[static_cast<std::size_t>(i)] == ConstraintKind::Inequality) data.g[i] += margin_;
  }
}

void ConstraintSet::calc(ConstraintSetData& data, const ConstVecRef& x,
                         const ConstVecRef& u) const {
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    ResidualData& rd = *data.terms[k];
    terms_[k].residual->calc(rd, x, u);
    data.g.segment(groups_[k].offset, groups_[k].size) = rd.r;
  }
  tighten(data);
}

void ConstraintSet::calc_diff(ConstraintSetData& data, const ConstVecRef& x,
                              const ConstVecRef& u) const {
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    const Residual& residual = *terms_[k].residual;
    ResidualData& rd = *data.terms[k];
    residual.calc_diff(rd, x, u);
    const ConstraintGroup& group = groups_[k];
    data.g.segment(group.offset, group.size) = rd.r;
    const auto [offset, n] = residual.x_columns();
    if (n > 0) data.Gx.block(group.offset, offset, group.size, n) = rd.Rx;
    if (residual.uses_u() && nu_ > 0) data.Gu.middleRows(group.offset, group.size) = rd.Ru;
  }
  tighten(data);
}

double ConstraintSet::penalty_value(const ConstraintSetData& data) const {
  return ocp::penalty_value(data.g, row_kind_, *multipliers_);
}

void ConstraintSet::add_penalty_derivatives(const ConstraintSetData& data, ActionData& out) const {
  ocp::add_penalty_derivatives(data.g, data.Gx, data.Gu, row_kind_, *multipliers_, out);
}

std::vector<double> ConstraintSet::violations(const ConstraintSetData& data) const {
  return group_violations(data.g, groups_);
}

void ConstraintSet::update_multipliers(const ConstraintSetData& data) const {
  ocp::update_multipliers(data.g, row_kind_, *multipliers_);
}

}  // namespace mato::ocp
