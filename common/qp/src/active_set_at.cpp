#include <algorithm>
#include <cmath>

#include "mato/core/error.hpp"
#include "mato/qp/solve.hpp"

namespace mato::qp {

void active_set_at(const Problem& problem, const VecX& x, double tolerance, ActiveSet& out) {
  const int n = problem.num_variables(), m = problem.num_constraints();
  ensure(x.size() == n, "qp::active_set_at: x has {} entries, the problem {} variables", x.size(),
         n);
  ensure(static_cast<int>(out.rows.size()) == m && static_cast<int>(out.vars.size()) == n,
         "qp::active_set_at: the active set is sized for {} rows and {} variables, the problem has "
         "{} and {}",
         out.rows.size(), out.vars.size(), m, n);
  const auto side = [tolerance](double value, double lower, double upper, double scale) {
    if (lower == upper) return Side::Equality;
    if (std::isfinite(lower) && value - lower <= tolerance * scale) return Side::Lower;
    if (std::isfinite(upper) && upper - value <= tolerance * scale) return Side::Upper;
    return Side::Inactive;
  };
  for (int i = 0; i < m; ++i) {
    const double norm = problem.C.row(i).norm();
    out.rows[i] = side(problem.C.row(i).dot(x), problem.l[i], problem.u[i], std::max(norm, 1e-300));
  }
  for (int j = 0; j < n; ++j) out.vars[j] = side(x[j], problem.x_min[j], problem.x_max[j], 1.0);
}

}  // namespace mato::qp
