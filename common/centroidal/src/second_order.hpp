#pragma once
// Second-order forward-mode automatic differentiation: a number carrying its value, gradient
// and (lower-triangular, packed) Hessian with respect to N seeded inputs. The Lagrangian
// Hessians of the nonlinear blocks are computed with it; it is the Jet-of-Jets of ceres
// (forward over forward) with the symmetric Hessian stored once and no Eigen expressions
// inside, about an order of magnitude faster for the small N used here.
#include <array>
#include <cmath>

#include <Eigen/Core>

namespace mato::centroidal::detail {

template <int N> struct SecondOrder {
  static constexpr int kPacked = N * (N + 1) / 2;
  using Scalar = double;  // for mato::centroidal::constant<T>

  double v = 0.0;
  std::array<double, N> g{};
  std::array<double, kPacked> h{};  // h[i (i + 1) / 2 + j] = d2/dx_i dx_j, j <= i

  SecondOrder() = default;
  explicit SecondOrder(double value) : v(value) {}
  static SecondOrder variable(double value, int index) {
    SecondOrder x(value);
    x.g[static_cast<std::size_t>(index)] = 1.0;
    return x;
  }
  static constexpr int packed(int i, int j) { return i * (i + 1) / 2 + j; }

  SecondOrder& operator+=(const SecondOrder& b) {
    v += b.v;
    for (int i = 0; i < N; ++i) g[i] += b.g[i];
    for (int k = 0; k < kPacked; ++k) h[k] += b.h[k];
    return *this;
  }
  SecondOrder& operator-=(const SecondOrder& b) {
    v -= b.v;
    for (int i = 0; i < N; ++i) g[i] -= b.g[i];
    for (int k = 0; k < kPacked; ++k) h[k] -= b.h[k];
    return *this;
  }
  SecondOrder& operator*=(const SecondOrder& b) { return *this = *this * b; }

  friend SecondOrder operator+(SecondOrder a, const SecondOrder& b) { return a += b; }
  friend SecondOrder operator-(SecondOrder a, const SecondOrder& b) { return a -= b; }
  friend SecondOrder operator-(const SecondOrder& a) {
    SecondOrder out;
    out.v = -a.v;
    for (int i = 0; i < N; ++i) out.g[i] = -a.g[i];
    for (int k = 0; k < kPacked; ++k) out.h[k] = -a.h[k];
    return out;
  }
  friend SecondOrder operator*(const SecondOrder& a, const SecondOrder& b) {
    SecondOrder out;
    out.v = a.v * b.v;
    for (int i = 0; i < N; ++i) out.g[i] = a.v * b.g[i] + b.v * a.g[i];
    int k = 0;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j <= i; ++j, ++k)
        out.h[k] = a.v * b.h[k] + b.v * a.h[k] + a.g[i] * b.g[j] + a.g[j] * b.g[i];
    return out;
  }

  // f(a) from f, f' and f'' at a.v.
  static SecondOrder chain(const SecondOrder& a, double f, double df, double d2f) {
    SecondOrder out;
    out.v = f;
    for (int i = 0; i < N; ++i) out.g[i] = df * a.g[i];
    int k = 0;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j <= i; ++j, ++k) out.h[k] = df * a.h[k] + d2f * a.g[i] * a.g[j];
    return out;
  }
  friend SecondOrder sin(const SecondOrder& a) {
    const double s = std::sin(a.v), c = std::cos(a.v);
    return chain(a, s, c, -s);
  }
  friend SecondOrder cos(const SecondOrder& a) {
    const double s = std::sin(a.v), c = std::cos(a.v);
    return chain(a, c, -s, -c);
  }
};

}  // namespace mato::centroidal::detail

namespace Eigen {
template <int N> struct NumTraits<mato::centroidal::detail::SecondOrder<N>> : NumTraits<double> {
  using Real = mato::centroidal::detail::SecondOrder<N>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 4,
    MulCost = 16
  };
};
}  // namespace Eigen
