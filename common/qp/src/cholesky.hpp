#pragma once
// Allocation-free dense Cholesky factorization A = L L' (lower triangle, in place).
//
// Left-looking, one matrix-vector product per column: for the MPC's sizes (n <= a few hundred)
// this is as fast as Eigen's blocked LLT and, unlike it, never asks for a heap buffer.
#include "mato/core/types.hpp"

namespace mato::qp::detail {

// Factorizes the lower triangle of `a` into L (the strict upper triangle is not touched).
// Returns -1 on success, or the first column whose pivot (before the square root) is not
// above `min_pivot`; the factorization stops there.
int cholesky_in_place(Eigen::Ref<MatX> a, double min_pivot);

}  // namespace mato::qp::detail
