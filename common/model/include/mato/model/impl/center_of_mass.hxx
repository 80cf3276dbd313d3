#pragma once
#include "mato/model/center_of_mass.hpp"
#include "mato/model/impl/kinematics.hxx"

namespace mato::model {

template <typename S> S total_mass(const ModelTpl<S>& model) {
  S m = S(0);
  for (const auto& y : model.inertias) m += y.mass;
  return m;
}

namespace detail {

// Subtree masses and first moments (world), data.mass and data.com; needs data.oMi.
template <typename S> void subtree_mass_moments(const ModelTpl<S>& model, DataTpl<S>& data) {
  for (int i = 0; i < model.nbodies; ++i) {
    const InertiaT<S>& y = model.inertias[i];
    data.subtree_mass[i] = y.mass;
    data.subtree_moment[i] = y.mass * data.oMi[i].act(y.lever);
  }
  for (int i = model.nbodies - 1; i > 0; --i) {
    data.subtree_mass[model.parents[i]] += data.subtree_mass[i];
    data.subtree_moment[model.parents[i]] += data.subtree_moment[i];
  }
  data.mass = data.subtree_mass[0];
  data.com = data.subtree_moment[0] / data.mass;
}

}  // namespace detail

template <typename S>
const Vec3T<S>& center_of_mass(const ModelTpl<S>& model, DataTpl<S>& data,
                               const ConstVecRef<S>& q) {
  forward_kinematics(model, data, q);
  detail::subtree_mass_moments(model, data);
  return data.com;
}

template <typename S>
const Vec3T<S>& center_of_mass(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q,
                               const ConstVecRef<S>& v) {
  forward_kinematics(model, data, q, v);
  detail::subtree_mass_moments(model, data);
  // m dc/dt = sum of body linear momenta, world.
  Vec3T<S> momentum = Vec3T<S>::Zero();
  for (int i = 0; i < model.nbodies; ++i) {
    const InertiaT<S>& y = model.inertias[i];
    const MotionT<S>& vi = data.v[i];
    momentum += data.oMi[i].rotation * (y.mass * (vi.linear + vi.angular.cross(y.lever)));
  }
  data.vcom = momentum / data.mass;
  return data.com;
}

template <typename S>
const MatXT<S>& com_jacobian(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q) {
  forward_kinematics(model, data, q);
  detail::subtree_mass_moments(model, data);
  MatXT<S>& J = data.Jcom;
  const S inv_mass = S(1) / data.mass;
  J.template leftCols<3>().setIdentity();
  J.template middleCols<3>(3) = -skew(Vec3T<S>(data.com - data.oMi[0].translation));
  for (int i = 1; i < model.nbodies; ++i) {
    const int iv = model.idx_v[i];
    const Vec3T<S> axis = data.oMi[i].rotation * model.joint_axes[i];
    const S share = data.subtree_mass[i] * inv_mass;
    if (model.joint_types[i] == JointType::Prismatic) {
      J.col(iv) = share * axis;
    } else {
      // The subtree rotates about the joint axis: its CoM moves by axis x (c_sub - o_i).
      J.col(iv) = inv_mass * axis.cross(data.subtree_moment[i] -
                                        data.subtree_mass[i] * data.oMi[i].translation);
    }
  }
  return J;
}

}  // namespace mato::model
