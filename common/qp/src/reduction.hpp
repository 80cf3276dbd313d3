#pragma once
// The reduced problem the dual active-set method works on: variables fixed by x_min == x_max
// are substituted out (zero-width bounds are the MPC's swing feet, whose forces are forced to
// zero), and the reduced Hessian is factorized, regularized if it is only semidefinite.
#include "mato/qp/problem.hpp"
#include "mato/qp/settings.hpp"
#include "mato/qp/workspace.hpp"

namespace mato::qp::detail {

// Fills ws.free_vars / reduced_of / num_free, sets ws.x to the fixed values (0 for free
// variables), ws.row_offset = C x (the fixed variables' share of each row), ws.row_norm = norm of
// each row over the free columns, the rows' nonzero spans, and ws.c_base = q_f + P_fx x_x.
void eliminate_fixed_variables(const Problem& problem, Workspace& ws);

// Row i of C times x, over the row's nonzero span.
inline double row_times(const Problem& problem, const Workspace& ws, int i, const VecX& x) {
  double sum = 0.0;
  for (int j = ws.row_first[i]; j <= ws.row_last[i]; ++j) sum += problem.C(i, j) * x[j];
  return sum;
}

// ws.row_value = C ws.x, densely or over the row spans.
void compute_row_values(const Problem& problem, Workspace& ws);

enum class HessianOutcome { Definite, Regularized, NotConvex };

struct HessianFactorization {
  HessianOutcome outcome = HessianOutcome::Definite;
  int variable = -1;  // where the Cholesky broke down (NotConvex)
};

// ws.L = chol(P_ff) when the pivots stay above settings.pivot_tolerance * max diag, else
// chol(P_ff + delta I) with ws.delta = settings.regularization * max(max diag, 1); NotConvex
// when even that fails (P has an eigenvalue below about -delta).
HessianFactorization factorize_reduced_hessian(const Problem& problem, const Settings& settings,
                                               Workspace& ws);

}  // namespace mato::qp::detail
