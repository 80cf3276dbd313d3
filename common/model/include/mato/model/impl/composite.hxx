#pragma once
// Internal: composite rigid-body inertias, shared by CRBA and the centroidal algorithms.
#include "mato/model/impl/kinematics.hxx"

namespace mato::model::detail {

// data.Ycrb[i] = inertia of the subtree of i in frame i (needs data.liMi).
template <typename S> void composite_inertias(const ModelTpl<S>& model, DataTpl<S>& data) {
  for (int i = 0; i < model.nbodies; ++i) data.Ycrb[i] = model.inertias[i];
  for (int i = model.nbodies - 1; i > 0; --i) {
    data.Ycrb[model.parents[i]] += data.liMi[i].act(data.Ycrb[i]);
  }
}

// Mass, CoM and I_crb (about the CoM, world axes) from data.Ycrb[0] and data.oMi[0].
template <typename S> void centroidal_from_root(DataTpl<S>& data) {
  const SE3T<S>& oM0 = data.oMi[0];
  const InertiaT<S>& y0 = data.Ycrb[0];
  data.mass = y0.mass;
  data.com = oM0.act(y0.lever);
  data.Icrb.noalias() = oM0.rotation * y0.rotational * oM0.rotation.transpose();
}

}  // namespace mato::model::detail
