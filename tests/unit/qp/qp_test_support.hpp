#pragma once
// Small helpers shared by the qp test files.
#include <gtest/gtest.h>

#include "kkt.hpp"
#include "mato/qp/qp.hpp"

namespace mato::qp::testing {

// One cold solve with a fresh workspace.
inline Result solve_fresh(const Problem& problem, const Settings& settings = {}) {
  Workspace ws(problem.num_variables(), problem.num_constraints());
  Result result(problem.num_variables(), problem.num_constraints());
  solve(problem, settings, ws, result);
  return result;
}

// Relative distance max|a - b| / max(1, max|b|).
inline double relative_difference(const VecX& a, const VecX& b) {
  if (a.size() == 0) return 0.0;
  return (a - b).lpNorm<Eigen::Infinity>() / std::max(1.0, b.lpNorm<Eigen::Infinity>());
}

// KKT residuals scaled by the size of the data the terms are made of.
inline double scaled_kkt_error(const Problem& p, const Result& r) {
  const KktResiduals k = kkt_residuals(p, r.x, r.y, r.z);
  const double scale =
      std::max({1.0, p.q.lpNorm<Eigen::Infinity>(), (p.P * r.x).lpNorm<Eigen::Infinity>()});
  const double multipliers = std::max(
      {1.0, r.y.size() > 0 ? r.y.lpNorm<Eigen::Infinity>() : 0.0, r.z.lpNorm<Eigen::Infinity>()});
  const double size = std::max(1.0, r.x.lpNorm<Eigen::Infinity>());
  return std::max({k.stationarity / scale, k.primal / size, k.dual_sign / multipliers,
                   k.complementarity / (multipliers * size)});
}

}  // namespace mato::qp::testing
