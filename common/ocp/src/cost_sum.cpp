#include "mato/ocp/cost_sum.hpp"

#include <cmath>

#include "mato/core/error.hpp"

namespace mato::ocp {

CostTermData::CostTermData(const CostTerm& term, SharedData* shared)
    : residual(term.residual->create_data(shared)), activation(term.residual->nr()),
      wAr(VecX::Zero(term.residual->nr())), wArr(VecX::Zero(term.residual->nr())),
      WRx(MatX::Zero(term.residual->nr(), term.residual->x_columns().size)),
      WRu(MatX::Zero(term.residual->nr(), term.residual->uses_u() ? term.residual->nu() : 0)) {}

CostSum::CostSum(int ndx, int nu) : ndx_(ndx), nu_(nu) {
  ensure(ndx >= 0 && nu >= 0, "CostSum: ndx {} and nu {} must be >= 0", ndx, nu);
}

void CostSum::add(std::string name, std::shared_ptr<const Residual> residual,
                  std::shared_ptr<const Activation> activation, double weight) {
  ensure(residual && activation, "CostSum: term '{}' needs a residual and an activation", name);
  ensure(find(name) < 0, "CostSum: a term '{}' is already there", name);
  ensure(residual->ndx() == ndx_ && residual->nu() == nu_,
         "CostSum: term '{}' is for ndx {}, nu {}; the sum for ndx {}, nu {}", name,
         residual->ndx(), residual->nu(), ndx_, nu_);
  ensure(activation->nr() == residual->nr(),
         "CostSum: term '{}': activation of {} entries on a residual of {}", name, activation->nr(),
         residual->nr());
  ensure(std::isfinite(weight) && weight >= 0.0, "CostSum: term '{}' has weight {}", name, weight);
  terms_.push_back({std::move(name), std::move(residual), std::move(activation), weight});
}

int CostSum::find(std::string_view name) const {
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    if (terms_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

CostSumData CostSum::create_data(SharedData* shared) const {
  CostSumData data;
  data.terms.reserve(terms_.size());
  for (const CostTerm& term : terms_) data.terms.emplace_back(term, shared);
  return data;
}

double CostSum::calc(CostSumData& data, const ConstVecRef& x, const ConstVecRef& u) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const CostTerm& term = terms_[i];
    CostTermData& d = data.terms[i];
    term.residual->calc(*d.residual, x, u);
    d.value = term.weight * term.activation->value(d.residual->r);
    sum += d.value;
  }
  data.value = sum;
  return sum;
}

void CostSum::calc_diff(CostSumData& data, const ConstVecRef& x, const ConstVecRef& u,
                        ActionData& out) const {
  out.Lx.setZero();
  out.Lxx.setZero();
  out.Lu.setZero();
  out.Luu.setZero();
  out.Lxu.setZero();
  double sum = 0.0;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const CostTerm& term = terms_[i];
    CostTermData& d = data.terms[i];
    ResidualData& rd = *d.residual;
    term.residual->calc_diff(rd, x, u);
    term.activation->derivatives(d.activation, rd.r);
    d.value = term.weight * term.activation->value(rd.r);
    sum += d.value;
    d.wAr = term.weight * d.activation.Ar;
    d.wArr = term.weight * d.activation.Arr;
    // A barrier inside its bounds is flat: nothing to add.
    if (d.wAr.isZero(0.0) && d.wArr.isZero(0.0)) continue;
    const auto [offset, n] = term.residual->x_columns();
    if (n > 0) {
      out.Lx.segment(offset, n).noalias() += rd.Rx.transpose() * d.wAr;
      d.WRx.noalias() = d.wArr.asDiagonal() * rd.Rx;
      out.Lxx.block(offset, offset, n, n).noalias() += rd.Rx.transpose() * d.WRx;
    }
    if (term.residual->uses_u() && nu_ > 0) {
      out.Lu.noalias() += rd.Ru.transpose() * d.wAr;
      d.WRu.noalias() = d.wArr.asDiagonal() * rd.Ru;
      out.Luu.noalias() += rd.Ru.transpose() * d.WRu;
      if (n > 0) out.Lxu.middleRows(offset, n).noalias() += rd.Rx.transpose() * d.WRu;
    }
  }
  data.value = sum;
}

double CostSum::value(const CostSumData& data, std::string_view name) const {
  const int i = find(name);
  ensure(i >= 0, "CostSum: no term '{}'", name);
  return data.terms[static_cast<std::size_t>(i)].value;
}

}  // namespace mato::ocp
