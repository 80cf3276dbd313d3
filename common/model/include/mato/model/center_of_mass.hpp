#pragma once
// Centre of mass of the whole robot (world frame) and its Jacobian.
#include "mato/model/fwd.hpp"

namespace mato::model {

template <typename S> S total_mass(const ModelTpl<S>& model);

// data.com, data.mass, data.subtree_mass, data.subtree_moment; runs forward_kinematics(q).
template <typename S>
const Vec3T<S>& center_of_mass(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q);
// Also data.vcom (CoM velocity, world); runs forward_kinematics(q, v).
template <typename S>
const Vec3T<S>& center_of_mass(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q,
                               const ConstVecRef<S>& v);

// data.Jcom (3 x nv): d com / dt = Jcom v. Also computes data.com.
template <typename S>
const MatXT<S>& com_jacobian(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q);

}  // namespace mato::model
