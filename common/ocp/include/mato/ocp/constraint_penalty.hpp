#pragma once
// The augmented-Lagrangian arithmetic of one node's constraint rows (node_constraints.hpp),
// the same for every NodeConstraints whatever computes its rows: the Powell-Hestenes-Rockafellar
// term and its Gauss-Newton derivatives, the multiplier update and each group's violation.
// Rows are given as g (one value per row), the kind of each row and, for derivatives, their
// Jacobians over the state tangent (Gx) and the controls (Gu, no columns for nu = 0).
#include <span>
#include <vector>

#include "mato/ocp/action_model.hpp"
#include "mato/ocp/node_constraints.hpp"

namespace mato::ocp {

// Sum over rows of lambda g + rho g^2 / 2 (equality), (max(0, lambda + rho g)^2 - lambda^2) /
// (2 rho) (inequality), proximal_penalty g^2 / 2 (proximal).
double penalty_value(const ConstVecRef& g, std::span<const ConstraintKind> kinds,
                     const ConstraintMultipliers& multipliers);

// Adds the term's gradient and Gauss-Newton Hessian (rho G^T G over the active rows) to out's
// Lx, Lxx and, when Gu has columns, Lu, Luu, Lxu.
void add_penalty_derivatives(const ConstVecRef& g, const Eigen::Ref<const MatX>& Gx,
                             const Eigen::Ref<const MatX>& Gu,
                             std::span<const ConstraintKind> kinds,
                             const ConstraintMultipliers& multipliers, ActionData& out);

// The largest violation of each group: |g| for equalities and proximal rows, max(0, g) for
// inequalities.
std::vector<double> group_violations(const ConstVecRef& g,
                                     const std::vector<ConstraintGroup>& groups);

// lambda <- lambda + rho g (equalities), max(0, lambda + rho g) (inequalities); proximal rows
// keep lambda = 0.
void update_multipliers(const ConstVecRef& g, std::span<const ConstraintKind> kinds,
                        ConstraintMultipliers& multipliers);

}  // namespace mato::ocp
