#pragma once
// Centroidal quantities, ordered [linear; angular] as the paper's eq. (2): h = [k; l] with
// k = m dc/dt (world) and l the angular momentum about the CoM (world axes).
#include "mato/model/fwd.hpp"

namespace mato::model {

// A(q), 6 x nv, with h = A(q) v. Writes data.Ag, data.Icrb, data.com, data.mass, data.Ycrb.
template <typename S>
const MatXT<S>& centroidal_momentum_matrix(const ModelTpl<S>& model, DataTpl<S>& data,
                                           const ConstVecRef<S>& q);

// h = A(q) v. Writes data.hg (and everything centroidal_momentum_matrix writes).
template <typename S>
const Vec6T<S>& centroidal_momentum(const ModelTpl<S>& model, DataTpl<S>& data,
                                    const ConstVecRef<S>& q, const ConstVecRef<S>& v);

// dA/dt v: the rate of change of h when dv/dt = 0. Writes data.dAg_v, data.com, data.mass.
template <typename S>
const Vec6T<S>& centroidal_momentum_bias(const ModelTpl<S>& model, DataTpl<S>& data,
                                         const ConstVecRef<S>& q, const ConstVecRef<S>& v);

// I_crb: rotational inertia of the robot locked in configuration q, about its CoM, world axes
// (the angular block of A's base-rotation columns). Writes data.Icrb, data.com, data.mass.
template <typename S>
const Mat3T<S>& composite_inertia_at_com(const ModelTpl<S>& model, DataTpl<S>& data,
                                         const ConstVecRef<S>& q);

}  // namespace mato::model
