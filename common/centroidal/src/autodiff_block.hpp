#pragma once
// Constraint and cost blocks differentiated automatically: first derivatives with
// ceres::Jet<double, N> over all N inputs, second derivatives forward-over-forward with
// SecondOrder<K> over the first K inputs (the ones that appear in a second derivative; the
// remaining inputs must enter linearly and additively).
//
// A functor F provides kInputs, kOutputs, kNonlinear and
//   template <typename T> void operator()(const T* in, T* out) const;
// and optionally  static constexpr bool hessian_pair(int a, int b)  (b <= a < kNonlinear) to
// leave pairs whose second derivative vanishes identically out of the sparsity.
#include <array>
#include <vector>

#include <ceres/jet.h>

#include "blocks.hpp"
#include "second_order.hpp"

namespace mato::centroidal::detail {

template <class F> constexpr bool declared_pair(int a, int b) {
  if constexpr (requires { F::hessian_pair(a, b); }) {
    return F::hessian_pair(a, b);
  } else {
    return true;
  }
}

template <class F> class AutoDiffConstraint final : public ConstraintBlock {
 public:
  static constexpr int N = F::kInputs;
  static constexpr int M = F::kOutputs;
  static constexpr int K = F::kNonlinear;
  static_assert(K >= 0 && K <= N);

  AutoDiffConstraint(F functor, const std::array<int, N>& vars)
      : f_(std::move(functor)), vars_(vars) {}

  int rows() const override { return M; }
  std::vector<int> variables() const override { return {vars_.begin(), vars_.end()}; }

  void declare(int first_row, SparsityBuilder& s) override {
    first_row_ = first_row;
    for (int r = 0; r < M; ++r)
      for (int c = 0; c < N; ++c) jac_[r][c] = s.jacobian_entry(first_row + r, vars_[c]);
    for (int a = 0; a < K; ++a)
      for (int b = 0; b <= a; ++b)
        hess_[a][b] = declared_pair<F>(a, b) ? s.hessian_entry(vars_[a], vars_[b]) : -1;
  }

  bool evaluate(const double* x, double* g) const override {
    std::array<double, N> in;
    for (int i = 0; i < N; ++i) in[i] = x[vars_[i]];
    std::array<double, M> out;
    f_(in.data(), out.data());
    for (int r = 0; r < M; ++r) g[first_row_ + r] = out[r];
    return true;
  }

  void jacobian(const double* x, double* values) const override {
    using J = ceres::Jet<double, N>;
    std::array<J, N> in;
    for (int i = 0; i < N; ++i) in[i] = J(x[vars_[i]], i);
    std::array<J, M> out;
    f_(in.data(), out.data());
    for (int r = 0; r < M; ++r)
      for (int c = 0; c < N; ++c) values[jac_[r][c]] = out[r].v[c];
  }

  void hessian(const double* x, const double* lambda, double* values) const override {
    if constexpr (K > 0) {
      using D = SecondOrder<K>;
      std::array<D, N> in;
      for (int i = 0; i < N; ++i) in[i] = i < K ? D::variable(x[vars_[i]], i) : D(x[vars_[i]]);
      std::array<D, M> out;
      f_(in.data(), out.data());
      for (int r = 0; r < M; ++r) {
        const double w = lambda[first_row_ + r];
        if (w == 0.0) continue;
        for (int a = 0; a < K; ++a)
          for (int b = 0; b <= a; ++b)
            if (hess_[a][b] >= 0) values[hess_[a][b]] += w * out[r].h[D::packed(a, b)];
      }
    }
  }

 private:
  F f_;
  std::array<int, N> vars_;
  int first_row_ = 0;
  std::array<std::array<int, N>, M> jac_{};
  std::array<std::array<int, K == 0 ? 1 : K>, K == 0 ? 1 : K> hess_{};
};

// A scalar cost term; all inputs may appear nonlinearly.
template <class F> class AutoDiffCost final : public CostBlock {
 public:
  static constexpr int N = F::kInputs;

  AutoDiffCost(F functor, const std::array<int, N>& vars) : f_(std::move(functor)), vars_(vars) {}

  void declare(SparsityBuilder& s) override {
    for (int a = 0; a < N; ++a)
      for (int b = 0; b <= a; ++b) hess_[a][b] = s.hessian_entry(vars_[a], vars_[b]);
  }

  double value(const double* x) const override {
    std::array<double, N> in;
    for (int i = 0; i < N; ++i) in[i] = x[vars_[i]];
    double out = 0.0;
    f_(in.data(), &out);
    return out;
  }

  void add_gradient(const double* x, double* gradient) const override {
    using J = ceres::Jet<double, N>;
    std::array<J, N> in;
    for (int i = 0; i < N; ++i) in[i] = J(x[vars_[i]], i);
    J out;
    f_(in.data(), &out);
    for (int i = 0; i < N; ++i) gradient[vars_[i]] += out.v[i];
  }

  void add_hessian(const double* x, double factor, double* values) const override {
    using D = SecondOrder<N>;
    std::array<D, N> in;
    for (int i = 0; i < N; ++i) in[i] = D::variable(x[vars_[i]], i);
    D out;
    f_(in.data(), &out);
    for (int a = 0; a < N; ++a)
      for (int b = 0; b <= a; ++b) values[hess_[a][b]] += factor * out.h[D::packed(a, b)];
  }

 private:
  F f_;
  std::array<int, N> vars_;
  std::array<std::array<int, N>, N> hess_{};
};

}  // namespace mato::centroidal::detail
