#pragma once
#include "mato/model/cholesky.hpp"

namespace mato::model {

template <typename S> void cholesky_decompose(const ModelTpl<S>& model, DataTpl<S>& data) {
  const std::vector<int>& parent = model.dof_parents;
  MatXT<S>& H = data.L;
  // Only entries (k, i) with i an ancestor of k are read or written: copy M's lower part.
  H.template triangularView<Eigen::Lower>() = data.M.template triangularView<Eigen::Lower>();
  for (int k = model.nv - 1; k >= 0; --k) {
    if (!(H(k, k) > S(0))) {
      fail("model '{}': mass matrix is not positive definite (pivot {} at velocity index {})",
           model.name, value_of(H(k, k)), k);
    }
    for (int i = parent[k]; i >= 0; i = parent[i]) {
      const S ratio = H(k, i) / H(k, k);
      for (int j = i; j >= 0; j = parent[j]) H(i, j) -= ratio * H(k, j);
      H(k, i) = ratio;
    }
    data.D[k] = H(k, k);
    data.Dinv[k] = S(1) / H(k, k);
  }
}

template <typename S>
void cholesky_solve_lt(const ModelTpl<S>& model, const DataTpl<S>& data, VecRef<S> x) {
  const std::vector<int>& parent = model.dof_parents;
  for (int k = model.nv - 1; k >= 0; --k) {
    for (int i = parent[k]; i >= 0; i = parent[i]) x[i] -= data.L(k, i) * x[k];
  }
}

template <typename S>
void cholesky_solve_l(const ModelTpl<S>& model, const DataTpl<S>& data, VecRef<S> x) {
  const std::vector<int>& parent = model.dof_parents;
  for (int k = 0; k < model.nv; ++k) {
    for (int i = parent[k]; i >= 0; i = parent[i]) x[k] -= data.L(k, i) * x[i];
  }
}

template <typename S>
void cholesky_solve(const ModelTpl<S>& model, const DataTpl<S>& data, VecRef<S> x) {
  check_sizes(model, "x", x.size(), model.nv);
  cholesky_solve_lt(model, data, x);
  x.array() *= data.Dinv.array();
  cholesky_solve_l(model, data, x);
}

}  // namespace mato::model
