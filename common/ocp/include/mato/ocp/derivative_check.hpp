#pragma once
// Central differences on the state manifold against the analytic derivatives of a residual, a
// cost sum or a constraint set: the check each term's test runs on its own (a constraint term is
// a residual, constraint_set.hpp). A perturbation of x is x (+) h e_i
// (State::integrate), of u is u + h e_j. A residual's Jacobian is compared over every tangent
// column, so one that depends on a column it did not declare (Residual::x_columns) fails too.
#include <functional>

#include "mato/ocp/constraint_set.hpp"
#include "mato/ocp/cost_sum.hpp"

namespace mato::ocp {

struct DerivativeError {
  double abs = 0.0;  // the largest |analytic - finite difference|
  double rel = 0.0;  // abs over max(1, the largest |finite difference|)
};

struct DerivativeCheck {
  DerivativeError x, u;  // against the state tangent, the controls
  double worst_rel() const { return x.rel > u.rel ? x.rel : u.rel; }
};

// Called before the residuals are evaluated at each point of a check, to refresh what they share
// (residual.hpp) at (x, u); `diff` is true at the point whose derivatives are checked.
using SharedUpdate = std::function<void(const ConstVecRef& x, const ConstVecRef& u, bool diff)>;

// Rx, Ru of `residual` at (x, u) against central differences of its r.
DerivativeCheck check_residual_jacobian(const Residual& residual, ResidualData& data,
                                        const State& state, const ConstVecRef& x,
                                        const ConstVecRef& u, const SharedUpdate& update = {},
                                        double step = 1e-6);

// The gradient (Lx, Lu) of `costs` at (x, u) against central differences of its value.
DerivativeCheck check_cost_gradient(const CostSum& costs, CostSumData& data, const State& state,
                                    const ConstVecRef& x, const ConstVecRef& u,
                                    const SharedUpdate& update = {}, double step = 1e-6);

// The stacked Jacobians (Gx, Gu) of `constraints` at (x, u) against central differences of its
// rows g (the margin included, which does not change them).
DerivativeCheck check_constraint_jacobian(const ConstraintSet& constraints, ConstraintSetData& data,
                                          const State& state, const ConstVecRef& x,
                                          const ConstVecRef& u, const SharedUpdate& update = {},
                                          double step = 1e-6);

}  // namespace mato::ocp
