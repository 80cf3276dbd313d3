#pragma once
// Composite rigid-body algorithm: the joint-space mass matrix M(q), nv x nv, symmetric (both
// triangles filled), in the world-frame base convention (kinetic energy = v^T M v / 2), with
// the armature on the joint diagonal. Writes data.M, data.Ycrb, data.oMi.
#include "mato/model/fwd.hpp"

namespace mato::model {

template <typename S>
const MatXT<S>& crba(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q);

}  // namespace mato::model
