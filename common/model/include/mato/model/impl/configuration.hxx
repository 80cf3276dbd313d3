#pragma once
#include <cmath>

#include "mato/model/configuration.hpp"

namespace mato::model {

template <typename S> QuatT<S> base_quaternion(const ModelTpl<S>& model, const ConstVecRef<S>& q) {
  using std::abs;
  using std::sqrt;
  check_sizes(model, "q", q.size(), model.nq);
  const Eigen::Matrix<S, 4, 1> xyzw = q.template segment<4>(3);
  const S norm = sqrt(xyzw.squaredNorm());
  if (!(abs(norm - S(1)) <= S(kQuaternionTolerance))) {
    fail(
        "model '{}': base quaternion (x y z w) = ({:.6g}, {:.6g}, {:.6g}, {:.6g}) has norm {:.9g}, "
        "not 1 within {}",
        model.name, value_of(xyzw[0]), value_of(xyzw[1]), value_of(xyzw[2]), value_of(xyzw[3]),
        value_of(norm), kQuaternionTolerance);
  }
  return QuatT<S>(xyzw[3] / norm, xyzw[0] / norm, xyzw[1] / norm, xyzw[2] / norm);
}

template <typename S> VecXT<S> neutral(const ModelTpl<S>& model) {
  VecXT<S> q = VecXT<S>::Zero(model.nq);
  q[6] = S(1);
  return q;
}

namespace detail {

// exp of a rotation vector as a unit quaternion; Taylor expansion near zero keeps it smooth
// (and differentiable for Jets).
template <typename S> QuatT<S> quaternion_exp(const Vec3T<S>& w) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S theta2 = w.squaredNorm();
  S real, k;  // q = (cos(theta/2), k w)
  if (theta2 < S(1e-12)) {
    real = S(1) - theta2 / S(8);
    k = S(0.5) - theta2 / S(48);
  } else {
    const S theta = sqrt(theta2);
    real = cos(theta / S(2));
    k = sin(theta / S(2)) / theta;
  }
  return QuatT<S>(real, k * w.x(), k * w.y(), k * w.z());
}

// log of a unit quaternion as a rotation vector in [0, pi] (short way round).
template <typename S> Vec3T<S> quaternion_log(const QuatT<S>& quat) {
  using std::atan2;
  using std::sqrt;
  Vec3T<S> im = quat.vec();
  S re = quat.w();
  if (re < S(0)) {
    im = -im;
    re = -re;
  }
  const S s2 = im.squaredNorm();
  if (s2 < S(1e-12)) {
    // theta = 2 asin(s) ~ 2 s (1 + s^2/6); scale = theta / s.
    return (S(2) / re) * (S(1) - s2 / (S(3) * re * re)) * im;
  }
  const S s = sqrt(s2);
  return (S(2) * atan2(s, re) / s) * im;
}

}  // namespace detail

template <typename S>
void integrate(const ModelTpl<S>& model, const ConstVecRef<S>& q, const ConstVecRef<S>& v,
               const Scalar<S>& dt, VecRef<S> q_out) {
  check_sizes(model, "v", v.size(), model.nv);
  check_sizes(model, "q_out", q_out.size(), model.nq);
  const QuatT<S> rotation = base_quaternion(model, q);
  const Vec3T<S> w = v.template segment<3>(3) * dt;
  const QuatT<S> next = detail::quaternion_exp(w) * rotation;  // world-frame angular velocity
  q_out.template head<3>() = q.template head<3>() + dt * v.template head<3>();
  q_out[3] = next.x();
  q_out[4] = next.y();
  q_out[5] = next.z();
  q_out[6] = next.w();
  q_out.tail(model.nq - 7) = q.tail(model.nq - 7) + dt * v.tail(model.nv - 6);
}

template <typename S>
VecXT<S> integrate(const ModelTpl<S>& model, const ConstVecRef<S>& q, const ConstVecRef<S>& v,
                   const Scalar<S>& dt) {
  VecXT<S> out(model.nq);
  integrate(model, q, v, dt, out);
  return out;
}

template <typename S>
void difference(const ModelTpl<S>& model, const ConstVecRef<S>& q0, const ConstVecRef<S>& q1,
                VecRef<S> v_out) {
  check_sizes(model, "v_out", v_out.size(), model.nv);
  const QuatT<S> r0 = base_quaternion(model, q0);
  const QuatT<S> r1 = base_quaternion(model, q1);
  v_out.template head<3>() = q1.template head<3>() - q0.template head<3>();
  v_out.template segment<3>(3) = detail::quaternion_log(QuatT<S>(r1 * r0.conjugate()));
  v_out.tail(model.nv - 6) = q1.tail(model.nq - 7) - q0.tail(model.nq - 7);
}

template <typename S>
VecXT<S> difference(const ModelTpl<S>& model, const ConstVecRef<S>& q0, const ConstVecRef<S>& q1) {
  VecXT<S> out(model.nv);
  difference(model, q0, q1, out);
  return out;
}

template <typename S> void normalize(const ModelTpl<S>& model, VecRef<S> q) {
  check_sizes(model, "q", q.size(), model.nq);
  const S norm = q.template segment<4>(3).norm();
  ensure(norm > S(0), "model '{}': cannot normalise a zero base quaternion", model.name);
  q.template segment<4>(3) /= norm;
}

}  // namespace mato::model
