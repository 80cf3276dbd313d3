#pragma once
// Tree-sparse factorisation of the mass matrix, M = L^T D L (Featherstone's LTDL): L is unit
// lower triangular with the sparsity of the kinematic tree (no fill-in), so factorising and
// solving cost O(nv * depth) instead of O(nv^3).
#include "mato/model/fwd.hpp"

namespace mato::model {

// Factorises data.M (run crba first) into data.L, data.D, data.Dinv. Throws mato::Error if M
// is not positive definite.
template <typename S> void cholesky_decompose(const ModelTpl<S>& model, DataTpl<S>& data);

// x <- M^-1 x, using the factorisation.
template <typename S>
void cholesky_solve(const ModelTpl<S>& model, const DataTpl<S>& data, VecRef<S> x);

// x <- L^-T x and x <- L^-1 x (the two halves of the solve).
template <typename S>
void cholesky_solve_lt(const ModelTpl<S>& model, const DataTpl<S>& data, VecRef<S> x);
template <typename S>
void cholesky_solve_l(const ModelTpl<S>& model, const DataTpl<S>& data, VecRef<S> x);

}  // namespace mato::model
