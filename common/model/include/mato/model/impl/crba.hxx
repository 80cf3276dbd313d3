#pragma once
#include "mato/model/crba.hpp"
#include "mato/model/impl/composite.hxx"

namespace mato::model {

template <typename S>
const MatXT<S>& crba(const ModelTpl<S>& model, DataTpl<S>& data, const ConstVecRef<S>& q) {
  forward_kinematics(model, data, q);
  detail::composite_inertias(model, data);
  MatXT<S>& M = data.M;
  const Mat3T<S>& r0 = data.oMi[0].rotation;

  // Joint columns: the momentum F = Ycrb_i S_i of the subtree moved by joint i, carried up
  // the ancestors; row j is S_j^T F, the base rows F in world axes.
  for (int i = model.nbodies - 1; i > 0; --i) {
    const int iv = model.idx_v[i];
    const ForceT<S> own = data.Ycrb[i] * detail::joint_motion(model, i, S(1));
    M(iv, iv) = detail::joint_project(model, i, own) + model.armature[iv];
    ForceT<S> F = data.liMi[i].act(own);
    BodyIndex j = model.parents[i];
    for (; j > 0; j = model.parents[j]) {
      const int jv = model.idx_v[j];
      M(jv, iv) = M(iv, jv) = detail::joint_project(model, j, F);
      F = data.liMi[j].act(F);
    }
    const Vec3T<S> lin = r0 * F.linear;
    const Vec3T<S> ang = r0 * F.angular;
    M.template block<3, 1>(0, iv) = lin;
    M.template block<3, 1>(3, iv) = ang;
    M.template block<1, 3>(iv, 0) = lin.transpose();
    M.template block<1, 3>(iv, 3) = ang.transpose();
  }

  // Base block: the whole robot's inertia at the base origin, in world axes.
  InertiaT<S> world = data.Ycrb[0];
  world.lever = r0 * world.lever;
  world.rotational = r0 * world.rotational * r0.transpose();
  M.template topLeftCorner<6, 6>() = world.matrix();
  return M;
}

}  // namespace mato::model
