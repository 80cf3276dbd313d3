#pragma once
// The configuration manifold R^3 x SO(3) x R^n of a floating-base model.
//
// q = [p, quaternion x y z w, joints], v = [dp/dt (world), omega (world), joint rates].
// integrate() follows the flow of a constant world-frame v for dt: p + dt v_lin,
// exp(dt omega) * R (left, world-frame rotation), joints + dt qd. difference() is its inverse:
// integrate(q0, difference(q0, q1), 1) = q1, with the base rotation taken the short way round.
//
// Quaternion policy (every algorithm that reads q): the base quaternion is normalised at the
// algorithm boundary; if its norm differs from 1 by more than kQuaternionTolerance the
// algorithm throws mato::Error instead (a wrong-sized or unnormalised state is a caller bug,
// never silently absorbed). Inside the tolerance the result is exactly that of the normalised
// quaternion, so derivatives through q are those of q / |q|.
#include <random>

#include "mato/model/fwd.hpp"

namespace mato::model {

inline constexpr double kQuaternionTolerance = 1e-5;

// Base orientation of q, normalised after the tolerance check above.
template <typename S> QuatT<S> base_quaternion(const ModelTpl<S>& model, const ConstVecRef<S>& q);

// p = 0, identity orientation, joints 0.
template <typename S> VecXT<S> neutral(const ModelTpl<S>& model);

template <typename S>
void integrate(const ModelTpl<S>& model, const ConstVecRef<S>& q, const ConstVecRef<S>& v,
               const Scalar<S>& dt, VecRef<S> q_out);
template <typename S>
VecXT<S> integrate(const ModelTpl<S>& model, const ConstVecRef<S>& q, const ConstVecRef<S>& v,
                   const Scalar<S>& dt);

// v such that integrate(q0, v, 1) = q1.
template <typename S>
void difference(const ModelTpl<S>& model, const ConstVecRef<S>& q0, const ConstVecRef<S>& q1,
                VecRef<S> v_out);
template <typename S>
VecXT<S> difference(const ModelTpl<S>& model, const ConstVecRef<S>& q0, const ConstVecRef<S>& q1);

// Normalises the base quaternion in place (no tolerance: for states built by hand).
template <typename S> void normalize(const ModelTpl<S>& model, VecRef<S> q);

// Uniform in the joint limits (continuous joints in [-pi, pi]), base position uniform in
// [-base_box, base_box]^3, orientation uniform on SO(3).
VecX random_configuration(const Model& model, std::mt19937& rng, double base_box = 1.0);

}  // namespace mato::model
