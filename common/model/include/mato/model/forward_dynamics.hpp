#pragma once
// Forward dynamics without contacts: dv/dt = M^-1 (tau - h), by CRBA, RNEA and the
// tree-sparse factorisation (cholesky.hpp). tau is a full generalised force (nv; first six =
// world force and moment about the base origin on the base, zero for a free robot).
// Writes data.ddq (and data.M, data.L, data.D, data.nle).
#include "mato/model/fwd.hpp"

namespace mato::model {

template <typename S>
const VecXT<S>& forward_dynamics(const ModelTpl<S>& model, DataTpl<S>& data,
                                 const ConstVecRef<S>& q, const ConstVecRef<S>& v,
                                 const ConstVecRef<S>& tau);

}  // namespace mato::model
