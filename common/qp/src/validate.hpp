#pragma once
// Input checks run before every solve: sizes, finiteness, bound order, symmetry, settings.
// O(n^2 + m n), a small fraction of the Cholesky factorization it protects.
#include "mato/qp/problem.hpp"
#include "mato/qp/result.hpp"
#include "mato/qp/settings.hpp"

namespace mato::qp::detail {

// The first problem found, or an issue of kind None.
InputIssue validate(const Problem& problem, const Settings& settings, int n, int m);

}  // namespace mato::qp::detail
