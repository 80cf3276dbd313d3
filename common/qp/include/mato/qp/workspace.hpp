#pragma once
// Everything a solve needs besides the problem, allocated once for n variables and m rows.
// solve() only reads and writes these buffers, so it never touches the heap. The members are
// the solver's scratch (Pinocchio-style Data): read them for diagnostics, never write them.
#include <cstdint>
#include <vector>

#include "mato/core/types.hpp"
#include "mato/qp/result.hpp"

namespace mato::qp {

struct Workspace {
  Workspace() = default;
  Workspace(int num_variables, int num_constraints);
  int num_variables() const { return n; }
  int num_constraints() const { return m; }

  int n = 0, m = 0;

  // Variables fixed by x_min == x_max are eliminated; the rest ("free", nf of them) form the
  // reduced problem 1/2 x_f' H x_f + c' x_f that the dual active-set method works on.
  int num_free = 0;
  std::vector<int> free_vars;   // reduced index -> variable
  std::vector<int> reduced_of;  // variable -> reduced index, or -1 if fixed
  MatX L;                       // Cholesky factor of H (+ delta I), lower, top-left nf x nf
  VecX c;                       // reduced linear term of the current (proximal) subproblem
  VecX c_base;                  // reduced linear term of the problem itself
  double delta = 0.0;           // regularization added to diag(H)

  // Active set: L^-1 N = Q R with N the (oriented, reduced) normals of the active constraints.
  int num_active = 0;
  MatX Q;                                // nf x num_active orthonormal columns
  MatX R;                                // num_active x num_active upper triangular
  std::vector<int> active_id;            // constraint id: row i -> i, variable j -> m + j
  std::vector<std::int8_t> active_sign;  // +1 lower side (n = +a), -1 upper side (n = -a)
  std::vector<std::uint8_t> active_equality;
  VecX active_rhs;   // oriented right-hand side b of n' x_f >= b
  VecX active_mult;  // multipliers (>= 0 unless equality)

  // Per constraint id (m rows then n variables): 0 inactive, +1 / -1 active side,
  // kEqualityState for equalities in the factorization, kIgnoredState for rows without free
  // coefficients and fixed variables.
  std::vector<std::int8_t> state;

  VecX x;           // full primal iterate (n)
  VecX x_reduced;   // nf
  VecX x_previous;  // proximal center (nf)
  VecX row_value;   // C x (m)
  VecX row_offset;  // C x with free variables zeroed (m): contribution of fixed variables
  VecX row_norm;    // norm of each row restricted to free variables (m)
  // Columns [row_first, row_last] hold every nonzero of a row (row_first > row_last for a zero
  // row). When the rows are narrow (the MPC's friction rows touch one foot), C x is computed
  // row by row over these spans instead of as a dense product.
  std::vector<int> row_first, row_last;
  bool narrow_rows = false;

  // Vectors of length n used inside one iteration.
  VecX normal, transformed, projected, coefficients, dual_step, primal_step, scratch;
  VecX gradient;    // full-length P x + q at the end
  ActiveSet guess;  // private copy of the warm start (the caller may pass result.active)
};

}  // namespace mato::qp
