#pragma once
// Internal: single-dof joint motion, the floating-base boundary conversions. Not a public API.
#include <cmath>

#include "mato/model/configuration.hpp"
#include "mato/model/fwd.hpp"

namespace mato::model::detail {

// Rotation about a unit axis by angle (Rodrigues).
template <typename S> Mat3T<S> axis_rotation(const Vec3T<S>& axis, const S& angle) {
  using std::cos;
  using std::sin;
  const S c = cos(angle);
  const S s = sin(angle);
  Mat3T<S> r = (S(1) - c) * (axis * axis.transpose());
  r.diagonal().array() += c;
  r += s * skew(axis);
  return r;
}

// parent R * R_axis(angle) without forming R_axis when the axis is a coordinate axis.
template <typename S>
void rotate_about_axis(const ModelTpl<S>& model, int i, const Mat3T<S>& r_parent, const S& angle,
                       Mat3T<S>& out) {
  using std::cos;
  using std::sin;
  const AxisKind kind = model.axis_kinds[i];
  if (kind == AxisKind::General) {
    out.noalias() = r_parent * axis_rotation(model.joint_axes[i], angle);
    return;
  }
  const S c = cos(angle);
  const S s = model.axis_signs[i] * sin(angle);
  const int k = static_cast<int>(kind);  // rotation about coordinate axis k
  const int a = (k + 1) % 3;
  const int b = (k + 2) % 3;
  out.col(k) = r_parent.col(k);
  out.col(a) = c * r_parent.col(a) + s * r_parent.col(b);
  out.col(b) = c * r_parent.col(b) - s * r_parent.col(a);
}

// liMi for joint i at position qi.
template <typename S>
void joint_transform(const ModelTpl<S>& model, int i, const S& qi, SE3T<S>& out) {
  const SE3T<S>& placement = model.joint_placements[i];
  if (model.joint_types[i] == JointType::Prismatic) {
    out.rotation = placement.rotation;
    out.translation = placement.translation + placement.rotation * (model.joint_axes[i] * qi);
  } else {
    rotate_about_axis(model, i, placement.rotation, qi, out.rotation);
    out.translation = placement.translation;
  }
}

// S_i * x (the joint's twist in its own frame at rate x).
template <typename S> MotionT<S> joint_motion(const ModelTpl<S>& model, int i, const S& x) {
  if (model.joint_types[i] == JointType::Prismatic) {
    return {model.joint_axes[i] * x, Vec3T<S>::Zero()};
  }
  return {Vec3T<S>::Zero(), model.joint_axes[i] * x};
}

// S_i^T f.
template <typename S> S joint_project(const ModelTpl<S>& model, int i, const ForceT<S>& f) {
  if (model.joint_types[i] == JointType::Prismatic) return model.joint_axes[i].dot(f.linear);
  const AxisKind kind = model.axis_kinds[i];
  if (kind == AxisKind::General) return model.joint_axes[i].dot(f.angular);
  return model.axis_signs[i] * f.angular[static_cast<int>(kind)];
}

// v x (S_i x), the velocity-product acceleration of joint i, from the body twist v.
template <typename S>
MotionT<S> joint_bias(const ModelTpl<S>& model, int i, const MotionT<S>& v, const S& x) {
  const Vec3T<S> ax = model.joint_axes[i] * x;
  if (model.joint_types[i] == JointType::Prismatic) return {v.angular.cross(ax), Vec3T<S>::Zero()};
  return {v.linear.cross(ax), v.angular.cross(ax)};
}

// Base placement from q (quaternion policy of configuration.hpp).
template <typename S> SE3T<S> base_placement(const ModelTpl<S>& model, const ConstVecRef<S>& q) {
  check_sizes(model, "q", q.size(), model.nq);
  return {base_quaternion(model, q).toRotationMatrix(), q.template head<3>()};
}

// World-convention base velocity [dp/dt; omega] -> base twist in the base frame.
template <typename S> MotionT<S> base_twist_local(const SE3T<S>& oM0, const ConstVecRef<S>& v) {
  return {oM0.rotation.transpose() * v.template segment<3>(0),
          oM0.rotation.transpose() * v.template segment<3>(3)};
}

// World-convention base acceleration [d2p/dt2; domega/dt] -> base spatial acceleration in the
// base frame (the derivative of the local twist): linear R^T p'' - w x v, angular R^T w'.
template <typename S>
MotionT<S> base_acceleration_local(const SE3T<S>& oM0, const MotionT<S>& v0,
                                   const ConstVecRef<S>& a) {
  return {oM0.rotation.transpose() * a.template segment<3>(0) - v0.angular.cross(v0.linear),
          oM0.rotation.transpose() * a.template segment<3>(3)};
}

// Base acceleration with zero world-convention dv/dt.
template <typename S> MotionT<S> base_bias_acceleration_local(const MotionT<S>& v0) {
  return {-v0.angular.cross(v0.linear), Vec3T<S>::Zero()};
}

// True if `ancestor` is `body` or one of its ancestors.
template <typename S> bool supports(const ModelTpl<S>& model, BodyIndex ancestor, BodyIndex body) {
  return ancestor <= body && body <= model.subtree_last[ancestor];
}

}  // namespace mato::model::detail
