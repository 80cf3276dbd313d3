#pragma once
// Optimality and infeasibility conditions of a QP, computed from the problem data alone
// (nothing from the solver's internals), for checking any solver's answer.
#include "mato/qp/problem.hpp"

namespace mato::qp::testing {

struct KktResiduals {
  double stationarity = 0.0;     // max |P x + q + C'y + z|
  double primal = 0.0;           // max violation of l <= Cx <= u, x_min <= x <= x_max
  double dual_sign = 0.0;        // max |multiplier| on a side that is infinite or of wrong sign
  double complementarity = 0.0;  // max |multiplier * distance to its bound|
  double max() const;
};

// y > 0 means row at its upper bound, y < 0 at its lower bound (same for z), as in result.hpp.
KktResiduals kkt_residuals(const Problem& p, const VecX& x, const VecX& y, const VecX& z);

// A Farkas certificate (y, z) of primal infeasibility satisfies C'y + z = 0 and
// sum_i (u_i y_i+ + l_i y_i-) + sum_j (x_max_j z_j+ + x_min_j z_j-) < 0.
struct FarkasCheck {
  double stationarity = 0.0;  // max |C'y + z| / max(|y|, |z|)
  double support =
      0.0;  // the sum above divided by max(|y|, |z|); +inf if it uses an infinite bound
};
FarkasCheck farkas_check(const Problem& p, const VecX& y, const VecX& z);

// The equality-constrained QP min 1/2 x'Px + q'x s.t. C x = l (u ignored) by one LU solve of
// the KKT system [P C'; C 0] [x; y] = [-q; l].
void solve_kkt_system(const Problem& p, VecX& x, VecX& y);

}  // namespace mato::qp::testing
