#pragma once
// Recursive Newton-Euler inverse dynamics: tau = M(q) a + h(q, v) - sum_k J_k^T f_k.
//
// Generalised forces are dual to v: the first six entries are the force (world) and the moment
// about the base origin (world axes) acting on the base; then joint torques. Armature is
// included (armature_i * a_i), consistently with crba.
#include <span>

#include "mato/model/fwd.hpp"

namespace mato::model {

// A force (world frame) applied to the robot at a frame's origin, e.g. a contact force.
template <typename S> struct PointForceT {
  FrameIndex frame = 0;
  Vec3T<S> force = Vec3T<S>::Zero();
};
using PointForce = PointForceT<double>;

// data.tau. Also leaves data.oMi, data.v, data.a_gf and data.f (subtree forces).
template <typename S>
const VecXT<S>& rnea(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q,
                     const ConstVecRef<S>& v, const ConstVecRef<S>& a);
template <typename S>
const VecXT<S>& rnea(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q,
                     const ConstVecRef<S>& v, const ConstVecRef<S>& a,
                     std::span<const PointForceT<Scalar<S>>> external_forces);

// h(q, v) = rnea(q, v, 0): Coriolis, centrifugal and gravity terms. Writes data.nle.
template <typename S>
const VecXT<S>& nonlinear_effects(const ModelTpl<S>& model, DataTpl<S>& data,
                                  const ConstVecRef<S>& q, const ConstVecRef<S>& v);

// g(q) = rnea(q, 0, 0). Writes data.g.
template <typename S>
const VecXT<S>& gravity_terms(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q);

}  // namespace mato::model
