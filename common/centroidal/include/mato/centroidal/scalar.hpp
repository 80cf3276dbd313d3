#pragma once
// Constants of a generic scalar type: double, ceres::Jet<double, N> or a Jet of Jets. Jets have
// explicit constructors and no mixed-type arithmetic with plain doubles once nested, so the
// templated code of this library builds every constant through these helpers.
#include <type_traits>

#include "mato/core/types.hpp"

namespace mato::centroidal {

template <typename T> T constant(double x) {
  if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(x);
  } else {
    return T(constant<typename T::Scalar>(x));
  }
}

template <typename T> Mat3T<T> lift(const Mat3& m) {
  Mat3T<T> out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = constant<T>(m(i, j));
  return out;
}

template <typename T> Vec3T<T> lift(const Vec3& v) {
  return Vec3T<T>(constant<T>(v[0]), constant<T>(v[1]), constant<T>(v[2]));
}

// Products written out: Eigen's product and reduction kernels start from Scalar(0), which a Jet
// of Jets cannot be built from.
template <typename T> Vec3T<T> multiply(const Mat3T<T>& A, const Vec3T<T>& x) {
  Vec3T<T> y;
  for (int i = 0; i < 3; ++i) y[i] = A(i, 0) * x[0] + A(i, 1) * x[1] + A(i, 2) * x[2];
  return y;
}

// A^T x.
template <typename T> Vec3T<T> multiply_transposed(const Mat3T<T>& A, const Vec3T<T>& x) {
  Vec3T<T> y;
  for (int i = 0; i < 3; ++i) y[i] = A(0, i) * x[0] + A(1, i) * x[1] + A(2, i) * x[2];
  return y;
}

// R diag(d) R^T.
template <typename T> Mat3T<T> congruence(const Mat3T<T>& R, const Vec3T<T>& d) {
  Mat3T<T> out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out(i, j) = R(i, 0) * d[0] * R(j, 0) + R(i, 1) * d[1] * R(j, 1) + R(i, 2) * d[2] * R(j, 2);
  return out;
}

template <typename T> T squared_frobenius(const Mat3T<T>& A) {
  T sum = A(0, 0) * A(0, 0);
  for (int k = 1; k < 9; ++k) sum += A(k % 3, k / 3) * A(k % 3, k / 3);
  return sum;
}

}  // namespace mato::centroidal
