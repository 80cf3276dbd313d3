#pragma once
#include <cstddef>
#include <type_traits>

#include "mato/model/impl/kinematics.hxx"
#include "mato/model/rnea.hpp"

namespace mato::model {

namespace detail {

// The forward pass of RNEA: placements, twists, accelerations with the fictitious upward
// gravity acceleration (-gravity, data.a_gf), and body forces I a + v x* I v. A v of nullptr
// is a zero velocity, whose products are skipped (gravity terms); an `a` of nullptr is a zero
// dv/dt. Both are decided at compile time: V and A are ConstVecRef<S> or std::nullptr_t.
template <typename S, typename V, typename A>
void rnea_forward(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q, const V& v,
                  const A& a, const Vec3T<S>& gravity) {
  constexpr bool kHasVelocity = !std::is_null_pointer_v<V>;
  constexpr bool kHasAcceleration = !std::is_null_pointer_v<A>;
  const SE3T<S> oM0 = base_placement(model, q);
  data.oMi[0] = oM0;
  data.liMi[0] = oM0;
  MotionT<S> a0;
  if constexpr (kHasVelocity) {
    data.v[0] = base_twist_local(oM0, v);
  } else {
    data.v[0] = MotionT<S>::Zero();
  }
  if constexpr (kHasAcceleration) {
    a0 = base_acceleration_local(oM0, data.v[0], a);
  } else {
    a0 = base_bias_acceleration_local(data.v[0]);
  }
  a0.linear -= oM0.rotation.transpose() * gravity;
  data.a_gf[0] = a0;
  for (int i = 0; i < model.nbodies; ++i) {
    if (i > 0) {
      const BodyIndex parent = model.parents[i];
      joint_transform(model, i, q[model.idx_q[i]], data.liMi[i]);
      data.oMi[i] = data.oMi[parent] * data.liMi[i];
      const SE3T<S>& X = data.liMi[i];
      const int iv = model.idx_v[i];
      data.a_gf[i] = X.act_inv(data.a_gf[parent]);
      if constexpr (kHasAcceleration) data.a_gf[i] += joint_motion(model, i, a[iv]);
      if constexpr (kHasVelocity) {
        data.v[i] = X.act_inv(data.v[parent]) + joint_motion(model, i, v[iv]);
        data.a_gf[i] += joint_bias(model, i, data.v[i], v[iv]);
      } else {
        data.v[i] = MotionT<S>::Zero();
      }
    }
    const InertiaT<S>& inertia = model.inertias[i];
    data.f[i] = inertia * data.a_gf[i];
    if constexpr (kHasVelocity) data.f[i] += data.v[i].cross(inertia * data.v[i]);
  }
}

// The backward pass: joint torques and subtree forces; base generalised force in world axes.
// The armature torques need the acceleration: none when `a` is nullptr (a zero dv/dt).
template <typename S, typename A>
void rnea_backward(const ModelTpl<S>& model, DataTpl<S>& data, const A& a, VecXT<S>& tau) {
  constexpr bool kHasAcceleration = !std::is_null_pointer_v<A>;
  for (int i = model.nbodies - 1; i > 0; --i) {
    const int iv = model.idx_v[i];
    tau[iv] = joint_project(model, i, data.f[i]);
    if constexpr (kHasAcceleration) tau[iv] += model.armature[iv] * a[iv];
    data.f[model.parents[i]] += data.liMi[i].act(data.f[i]);
  }
  const Mat3T<S>& r0 = data.oMi[0].rotation;
  tau.template segment<3>(0).noalias() = r0 * data.f[0].linear;
  tau.template segment<3>(3).noalias() = r0 * data.f[0].angular;
}

// Subtracts world forces applied at frame origins from the body forces.
template <typename S>
void apply_point_forces(const ModelTpl<S>& model, DataTpl<S>& data,
                        std::span<const PointForceT<S>> forces) {
  for (const PointForceT<S>& pf : forces) {
    ensure(pf.frame >= 0 && pf.frame < static_cast<FrameIndex>(model.frames.size()),
           "rnea: external force at frame index {} (model has {} frames)", pf.frame,
           model.frames.size());
    const FrameTpl<S>& frame = model.frames[pf.frame];
    const Vec3T<S> local = data.oMi[frame.body].rotation.transpose() * pf.force;
    data.f[frame.body].linear -= local;
    data.f[frame.body].angular -= frame.placement.translation.cross(local);
  }
}

}  // namespace detail

template <typename S>
const VecXT<S>& rnea(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q,
                     const ConstVecRef<S>& v, const ConstVecRef<S>& a,
                     std::span<const PointForceT<Scalar<S>>> external_forces) {
  check_sizes(model, "v", v.size(), model.nv);
  check_sizes(model, "a", a.size(), model.nv);
  detail::rnea_forward(model, data, q, v, a, model.gravity);
  detail::apply_point_forces(model, data, external_forces);
  detail::rnea_backward(model, data, a, data.tau);
  return data.tau;
}

template <typename S>
const VecXT<S>& rnea(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q,
                     const ConstVecRef<S>& v, const ConstVecRef<S>& a) {
  return rnea(model, data, q, v, a, std::span<const PointForceT<S>>{});
}

template <typename S>
const VecXT<S>& nonlinear_effects(const ModelTpl<S>& model, DataTpl<S>& data,
                                  const ConstVecRef<S>& q, const ConstVecRef<S>& v) {
  check_sizes(model, "v", v.size(), model.nv);
  detail::rnea_forward(model, data, q, v, nullptr, model.gravity);
  detail::rnea_backward(model, data, nullptr, data.nle);
  return data.nle;
}

template <typename S>
const VecXT<S>& gravity_terms(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q) {
  detail::rnea_forward(model, data, q, nullptr, nullptr, model.gravity);
  detail::rnea_backward(model, data, nullptr, data.g);
  return data.g;
}

}  // namespace mato::model
