#pragma once
// A dense convex quadratic program
//
//   minimize    1/2 x' P x + q' x
//   subject to  l <= C x <= u          (m general rows)
//               x_min <= x <= x_max    (n variable bounds)
//
// P is symmetric positive semidefinite (only its lower triangle is factorized; the symmetry of
// the rest is checked). Infinite bounds are allowed (-inf for l / x_min, +inf for u / x_max); a
// row or a variable whose two bounds are equal is an equality. The problem owns its storage so
// that a controller can size it once and overwrite it in place every tick.
#include "mato/core/types.hpp"

namespace mato::qp {

struct Problem {
  MatX P;      // n x n, symmetric positive semidefinite
  VecX q;      // n
  MatX C;      // m x n
  VecX l;      // m, may hold -inf
  VecX u;      // m, may hold +inf
  VecX x_min;  // n, may hold -inf
  VecX x_max;  // n, may hold +inf

  Problem() = default;
  // Zero P, q and C; every row and variable unbounded.
  Problem(int num_variables, int num_constraints);

  int num_variables() const { return static_cast<int>(q.size()); }
  int num_constraints() const { return static_cast<int>(C.rows()); }
  double objective(const VecX& x) const { return 0.5 * x.dot(P * x) + q.dot(x); }
};

}  // namespace mato::qp
