#pragma once
// The nonlinear per-knot functions of Formulation 1, written once for double and ceres::Jet
// (see autodiff_block.hpp for the input convention: nonlinear inputs first). Matrix products go
// through scalar.hpp so that Jets of Jets flow through.
#include <numbers>

#include "mato/centroidal/ellipsoid.hpp"
#include "mato/centroidal/rotation.hpp"
#include "mato/centroidal/scalar.hpp"

namespace mato::centroidal::detail {

template <typename T> Vec3T<T> vec3(const T* p) { return Vec3T<T>(p[0], p[1], p[2]); }
template <typename T> void store(const Vec3T<T>& v, T* out) {
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}

// (3a) row 3 with the constant inertia: l - R(theta) I_stand R(theta)^T W(theta) dtheta/dt.
// Inputs: theta, dtheta/dt, l.
struct RigidMomentum {
  static constexpr int kInputs = 9, kOutputs = 3, kNonlinear = 6;
  static constexpr bool hessian_pair(int a, int b) {
    return !(a >= 3 && b >= 3);
  }  // linear in dtheta/dt
  Mat3 body_inertia;
  template <typename T> void operator()(const T* in, T* out) const {
    const Vec3T<T> theta = vec3(in), rate = vec3(in + 3), l = vec3(in + 6);
    const Mat3T<T> R = rotation_from_rpy(theta);
    const Vec3T<T> omega = multiply(angular_velocity_map(theta), rate);
    const Vec3T<T> body_momentum = multiply(lift<T>(body_inertia), multiply_transposed(R, omega));
    store<T>(l - multiply(R, body_momentum), out);
  }
};

// (3a) row 3 with the reference CRB inertia of the knot: l - I_crb W(theta) dtheta/dt.
struct ReferenceMomentum {
  static constexpr int kInputs = 9, kOutputs = 3, kNonlinear = 6;
  // Linear in dtheta/dt; W does not depend on roll.
  static constexpr bool hessian_pair(int a, int b) {
    return !(a >= 3 && b >= 3) && a != 0 && b != 0;
  }
  Mat3 inertia;
  template <typename T> void operator()(const T* in, T* out) const {
    const Vec3T<T> theta = vec3(in), rate = vec3(in + 3), l = vec3(in + 6);
    store<T>(l - multiply(lift<T>(inertia), multiply(angular_velocity_map(theta), rate)), out);
  }
};

// (3a) row 3 with the ellipsoid: l - I_ellip(e, gamma) W(theta) dtheta/dt.
// Inputs: e, gamma, theta, dtheta/dt, l.
struct EllipsoidMomentum {
  static constexpr int kInputs = 15, kOutputs = 3, kNonlinear = 12;
  // Linear in dtheta/dt; roll does not enter W.
  static constexpr bool hessian_pair(int a, int b) {
    return !(a >= 9 && b >= 9) && a != 6 && b != 6;
  }
  double mass = 0.0;
  template <typename T> void operator()(const T* in, T* out) const {
    const Vec3T<T> e = vec3(in), gamma = vec3(in + 3), theta = vec3(in + 6), rate = vec3(in + 9),
                   l = vec3(in + 12);
    const Mat3T<T> R = rotation_from_rpy(gamma);
    const Vec3T<T> d = ellipsoid_principal_moments(e, mass);
    const Vec3T<T> local = multiply_transposed(R, multiply(angular_velocity_map(theta), rate));
    store<T>(l - multiply(R, Vec3T<T>(d[0] * local[0], d[1] * local[1], d[2] * local[2])), out);
  }
};

// (3b) scaled by 1/m: 4/3 pi rho ex ey ez / m - 1. Inputs: e.
struct EllipsoidMass {
  static constexpr int kInputs = 3, kOutputs = 1, kNonlinear = 3;
  double density_over_mass = 0.0;
  template <typename T> void operator()(const T* in, T* out) const {
    out[0] = constant<T>(4.0 / 3.0 * std::numbers::pi * density_over_mass) * in[0] * in[1] * in[2] -
             constant<T>(1.0);
  }
};

// (3l): the foot in the base frame, R_base^T (p - r) with R_base = R(a) offset^T, a the body
// orientation angles (theta, or gamma with the ellipsoid). Inputs: a, r, p.
struct FootInBase {
  static constexpr int kInputs = 9, kOutputs = 3, kNonlinear = 9;
  Mat3 offset = Mat3::Identity();
  bool with_offset = false;  // false: offset is the identity
  // Linear in p - r: only pairs with an angle have a second derivative.
  static constexpr bool hessian_pair(int a, int b) { return a < 3 || b < 3; }
  template <typename T> void operator()(const T* in, T* out) const {
    const Vec3T<T> a = vec3(in), r = vec3(in + 3), p = vec3(in + 6);
    const Vec3T<T> local = multiply_transposed(rotation_from_rpy(a), Vec3T<T>(p - r));
    store<T>(with_offset ? multiply(lift<T>(offset), local) : local, out);
  }
};

// Base position of a target from the CoM: r - R(a) offset^T com_offset. Inputs: a, r.
struct BasePosition {
  static constexpr int kInputs = 6, kOutputs = 3, kNonlinear = 3;  // r enters linearly
  Mat3 offset = Mat3::Identity();
  Vec3 com_offset = Vec3::Zero();
  template <typename T> void operator()(const T* in, T* out) const {
    const Vec3T<T> a = vec3(in), r = vec3(in + 3);
    store<T>(r - multiply(rotation_from_rpy(a), lift<T>(Vec3(offset.transpose() * com_offset))),
             out);
  }
};

// Angular velocity W(theta) dtheta/dt. Inputs: theta, dtheta/dt.
struct AngularVelocity {
  static constexpr int kInputs = 6, kOutputs = 3, kNonlinear = 6;
  static constexpr bool hessian_pair(int a, int b) {
    return !(a >= 3 && b >= 3) && a != 0 && b != 0;
  }
  template <typename T> void operator()(const T* in, T* out) const {
    store<T>(multiply(angular_velocity_map(vec3(in)), vec3(in + 3)), out);
  }
};

// Psi_cen inertia term: weight |I_ellip(e, gamma) - I_crb|_F^2. Inputs: e, gamma.
struct InertiaTracking {
  static constexpr int kInputs = 6;
  double mass = 0.0;
  double weight = 0.0;
  Mat3 target = Mat3::Identity();
  template <typename T> void operator()(const T* in, T* out) const {
    const Mat3T<T> diff = ellipsoid_inertia(vec3(in), vec3(in + 3), mass) - lift<T>(target);
    out[0] = constant<T>(weight) * squared_frobenius(diff);
  }
};

}  // namespace mato::centroidal::detail
