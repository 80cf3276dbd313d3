#pragma once
// Spatial algebra (Featherstone, in Pinocchio's [linear; angular] ordering): motion and force
// vectors, rigid transforms and rigid-body inertias. Everything is fixed-size, inline and
// templated on the scalar so that ceres::Jet flows through.
//
// SE3 aMb maps coordinates in frame b to frame a: x_a = R x_b + p. `act` moves a quantity
// expressed in b into a, `act_inv` moves it from a into b.
#include <type_traits>

#include "mato/core/types.hpp"

namespace mato::model {

// The value part of a scalar (the double itself, or a ceres::Jet's real part), for messages.
template <typename S> double value_of(const S& x) {
  if constexpr (std::is_arithmetic_v<S>) {
    return static_cast<double>(x);
  } else {
    return value_of(x.a);
  }
}

// [w]x such that skew(w) * x = w.cross(x).
template <typename S> inline Mat3T<S> skew(const Vec3T<S>& w) {
  Mat3T<S> m;
  m << S(0), -w.z(), w.y(), w.z(), S(0), -w.x(), -w.y(), w.x(), S(0);
  return m;
}

template <typename S> struct ForceT;

// Spatial motion (twist): linear velocity of the point at the frame origin, angular velocity.
template <typename S> struct MotionT {
  Vec3T<S> linear;
  Vec3T<S> angular;

  static MotionT Zero() { return {Vec3T<S>::Zero(), Vec3T<S>::Zero()}; }
  // From [linear; angular] (the inverse of vector()).
  static MotionT from(const Vec6T<S>& x) { return {x.template head<3>(), x.template tail<3>()}; }
  MotionT operator+(const MotionT& m) const { return {linear + m.linear, angular + m.angular}; }
  MotionT operator-(const MotionT& m) const { return {linear - m.linear, angular - m.angular}; }
  MotionT operator-() const { return {-linear, -angular}; }
  MotionT operator*(const S& s) const { return {linear * s, angular * s}; }
  MotionT& operator+=(const MotionT& m) {
    linear += m.linear;
    angular += m.angular;
    return *this;
  }
  // Motion cross product  this x m.
  MotionT cross(const MotionT& m) const {
    return {angular.cross(m.linear) + linear.cross(m.angular), angular.cross(m.angular)};
  }
  // Force cross product  this x* f  (the dual of cross).
  ForceT<S> cross(const ForceT<S>& f) const;
  Vec6T<S> vector() const {
    Vec6T<S> out;
    out << linear, angular;
    return out;
  }
  template <typename NewS> MotionT<NewS> cast() const {
    return {linear.template cast<NewS>(), angular.template cast<NewS>()};
  }
};

// Spatial force (wrench): force, and moment about the frame origin.
template <typename S> struct ForceT {
  Vec3T<S> linear;
  Vec3T<S> angular;

  static ForceT Zero() { return {Vec3T<S>::Zero(), Vec3T<S>::Zero()}; }
  // From [linear; angular] (the inverse of vector()).
  static ForceT from(const Vec6T<S>& x) { return {x.template head<3>(), x.template tail<3>()}; }
  ForceT operator+(const ForceT& f) const { return {linear + f.linear, angular + f.angular}; }
  ForceT operator-(const ForceT& f) const { return {linear - f.linear, angular - f.angular}; }
  ForceT operator*(const S& s) const { return {linear * s, angular * s}; }
  ForceT& operator+=(const ForceT& f) {
    linear += f.linear;
    angular += f.angular;
    return *this;
  }
  ForceT& operator-=(const ForceT& f) {
    linear -= f.linear;
    angular -= f.angular;
    return *this;
  }
  // Power with a motion.
  S dot(const MotionT<S>& m) const { return linear.dot(m.linear) + angular.dot(m.angular); }
  Vec6T<S> vector() const {
    Vec6T<S> out;
    out << linear, angular;
    return out;
  }
};

template <typename S> ForceT<S> MotionT<S>::cross(const ForceT<S>& f) const {
  return {angular.cross(f.linear), angular.cross(f.angular) + linear.cross(f.linear)};
}

template <typename S> struct InertiaT;

// Rigid transform aMb.
template <typename S> struct SE3T {
  Mat3T<S> rotation;
  Vec3T<S> translation;

  static SE3T Identity() { return {Mat3T<S>::Identity(), Vec3T<S>::Zero()}; }
  SE3T operator*(const SE3T& b) const {
    return {rotation * b.rotation, rotation * b.translation + translation};
  }
  SE3T inverse() const {
    const Mat3T<S> rt = rotation.transpose();
    return {rt, -(rt * translation)};
  }
  // Points.
  Vec3T<S> act(const Vec3T<S>& x) const { return rotation * x + translation; }
  Vec3T<S> act_inv(const Vec3T<S>& x) const { return rotation.transpose() * (x - translation); }
  // Motions.
  MotionT<S> act(const MotionT<S>& m) const {
    const Vec3T<S> w = rotation * m.angular;
    return {rotation * m.linear + translation.cross(w), w};
  }
  MotionT<S> act_inv(const MotionT<S>& m) const {
    return {rotation.transpose() * (m.linear - translation.cross(m.angular)),
            rotation.transpose() * m.angular};
  }
  // Forces.
  ForceT<S> act(const ForceT<S>& f) const {
    const Vec3T<S> lin = rotation * f.linear;
    return {lin, rotation * f.angular + translation.cross(lin)};
  }
  ForceT<S> act_inv(const ForceT<S>& f) const {
    return {rotation.transpose() * f.linear,
            rotation.transpose() * (f.angular - translation.cross(f.linear))};
  }
  // Inertias.
  InertiaT<S> act(const InertiaT<S>& y) const;

  template <typename NewS> SE3T<NewS> cast() const {
    return {rotation.template cast<NewS>(), translation.template cast<NewS>()};
  }
};

// Rigid-body inertia: mass, centre of mass (`lever`) and rotational inertia about the centre
// of mass, all in the frame it is expressed in.
template <typename S> struct InertiaT {
  S mass;
  Vec3T<S> lever;
  Mat3T<S> rotational;

  static InertiaT Zero() { return {S(0), Vec3T<S>::Zero(), Mat3T<S>::Zero()}; }

  // Momentum of the body moving with twist m.
  ForceT<S> operator*(const MotionT<S>& m) const {
    const Vec3T<S> lin = mass * (m.linear - lever.cross(m.angular));
    return {lin, rotational * m.angular + lever.cross(lin)};
  }
  // Two bodies welded together (parallel-axis theorem). Requires a positive total mass.
  InertiaT& operator+=(const InertiaT& y) {
    const S total = mass + y.mass;
    const Vec3T<S> d = y.lever - lever;  // from this centre of mass to y's
    const S mu = mass * y.mass / total;
    const Mat3T<S> dd = d * d.transpose();
    rotational += y.rotational + mu * (Mat3T<S>::Identity() * d.squaredNorm() - dd);
    lever = (mass * lever + y.mass * y.lever) / total;
    mass = total;
    return *this;
  }
  InertiaT operator+(const InertiaT& y) const {
    InertiaT out = *this;
    out += y;
    return out;
  }
  // Rotational inertia about the frame origin.
  Mat3T<S> rotational_at_origin() const {
    return rotational +
           mass * (Mat3T<S>::Identity() * lever.squaredNorm() - lever * lever.transpose());
  }
  // The 6x6 matrix mapping a twist to a momentum in the same frame.
  Mat6T<S> matrix() const {
    Mat6T<S> out;
    const Mat3T<S> c = skew(lever);
    out.template topLeftCorner<3, 3>() = mass * Mat3T<S>::Identity();
    out.template topRightCorner<3, 3>() = -mass * c;
    out.template bottomLeftCorner<3, 3>() = mass * c;
    out.template bottomRightCorner<3, 3>() = rotational - mass * c * c;
    return out;
  }
  template <typename NewS> InertiaT<NewS> cast() const {
    return {NewS(mass), lever.template cast<NewS>(), rotational.template cast<NewS>()};
  }
};

template <typename S> InertiaT<S> SE3T<S>::act(const InertiaT<S>& y) const {
  return {y.mass, rotation * y.lever + translation, rotation * y.rotational * rotation.transpose()};
}

using Motion = MotionT<double>;
using Force = ForceT<double>;
using SE3 = SE3T<double>;
using Inertia = InertiaT<double>;

}  // namespace mato::model
