#pragma once
#include "mato/model/forward_dynamics.hpp"
#include "mato/model/impl/cholesky.hxx"
#include "mato/model/impl/crba.hxx"
#include "mato/model/impl/rnea.hxx"

namespace mato::model {

template <typename S>
const VecXT<S>& forward_dynamics(const ModelTpl<S>& model, DataTpl<S>& data,
                                 const ConstVecRef<S>& q, const ConstVecRef<S>& v,
                                 const ConstVecRef<S>& tau) {
  check_sizes(model, "tau", tau.size(), model.nv);
  crba(model, data, q);
  nonlinear_effects(model, data, q, v);
  cholesky_decompose(model, data);
  data.ddq = tau - data.nle;
  cholesky_solve(model, data, data.ddq);
  return data.ddq;
}

}  // namespace mato::model
