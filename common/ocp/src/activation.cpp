#include "mato/ocp/activation.hpp"

#include <algorithm>

#include "mato/core/error.hpp"

namespace mato::ocp {

ActivationData::ActivationData(int nr) : Ar(VecX::Zero(nr)), Arr(VecX::Zero(nr)) {}

Activation::Activation(int nr) : nr_(nr) { ensure(nr >= 0, "Activation: {} entries", nr); }

QuadraticActivation::QuadraticActivation(VecX weights)
    : Activation(static_cast<int>(weights.size())), weights_(std::move(weights)) {
  ensure((weights_.array() >= 0.0).all() && weights_.allFinite(),
         "QuadraticActivation: weights must be finite and >= 0");
}

double QuadraticActivation::value(const ConstVecRef& r) const {
  return 0.5 * (weights_.array() * r.array().square()).sum();
}

void QuadraticActivation::derivatives(ActivationData& data, const ConstVecRef& r) const {
  data.Ar = weights_.cwiseProduct(r);
  data.Arr = weights_;
}

QuadraticBarrierActivation::QuadraticBarrierActivation(VecX weights, VecX lower, VecX upper)
    : Activation(static_cast<int>(weights.size())), weights_(std::move(weights)),
      lower_(std::move(lower)), upper_(std::move(upper)) {
  ensure(lower_.size() == nr() && upper_.size() == nr(),
         "QuadraticBarrierActivation: {} weights but {} lower and {} upper bounds", nr(),
         lower_.size(), upper_.size());
  ensure((weights_.array() >= 0.0).all() && weights_.allFinite(),
         "QuadraticBarrierActivation: weights must be finite and >= 0");
  ensure((lower_.array() <= upper_.array()).all(),
         "QuadraticBarrierActivation: a lower bound above its upper");
}

double QuadraticBarrierActivation::excess(int i, double r) const {
  return r - std::clamp(r, lower_[i], upper_[i]);
}

double QuadraticBarrierActivation::value(const ConstVecRef& r) const {
  double sum = 0.0;
  for (int i = 0; i < nr(); ++i) {
    const double e = excess(i, r[i]);
    sum += weights_[i] * e * e;
  }
  return 0.5 * sum;
}

void QuadraticBarrierActivation::derivatives(ActivationData& data, const ConstVecRef& r) const {
  for (int i = 0; i < nr(); ++i) {
    const double e = excess(i, r[i]);
    data.Ar[i] = weights_[i] * e;
    data.Arr[i] = e == 0.0 ? 0.0 : weights_[i];
  }
}

}  // namespace mato::ocp
