#pragma once
// The activation a(r) of a cost term: what the term makes of its residual r (residual.hpp).
// Activations here are separable, a(r) = sum_i a_i(r_i), so d2a/dr2 is diagonal and kept as a
// vector; a term's Gauss-Newton Hessian is then R^T diag(Arr) R (cost_sum.hpp).
#include "mato/ocp/state.hpp"

namespace mato::ocp {

struct ActivationData {
  explicit ActivationData(int nr);
  VecX Ar;   // da/dr
  VecX Arr;  // the diagonal of d2a/dr2 (0 where a is flat)
};

class Activation {
 public:
  explicit Activation(int nr);
  virtual ~Activation() = default;

  int nr() const { return nr_; }
  virtual double value(const ConstVecRef& r) const = 0;
  virtual void derivatives(ActivationData& data, const ConstVecRef& r) const = 0;

 private:
  int nr_;
};

// a(r) = sum_i w_i r_i^2 / 2: weighted least squares.
class QuadraticActivation final : public Activation {
 public:
  explicit QuadraticActivation(VecX weights);
  const VecX& weights() const { return weights_; }
  double value(const ConstVecRef& r) const override;
  void derivatives(ActivationData& data, const ConstVecRef& r) const override;

 private:
  VecX weights_;
};

// a(r) = sum_i w_i e_i^2 / 2 with e_i = r_i - clamp(r_i, lower_i, upper_i): zero inside the
// bounds, quadratic outside (a soft bound; an infinite bound is absent). At a bound and inside,
// Arr is 0, so an inactive bound adds nothing to the Hessian.
class QuadraticBarrierActivation final : public Activation {
 public:
  QuadraticBarrierActivation(VecX weights, VecX lower, VecX upper);
  double value(const ConstVecRef& r) const override;
  void derivatives(ActivationData& data, const ConstVecRef& r) const override;

 private:
  double excess(int i, double r) const;
  VecX weights_, lower_, upper_;
};

}  // namespace mato::ocp
