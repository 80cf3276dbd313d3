#include "mato/ocp/state.hpp"

#include "mato/core/error.hpp"

namespace mato::ocp {

State::State(int nx, int ndx) : nx_(nx), ndx_(ndx) {
  ensure(nx >= 0 && ndx >= 0 && ndx <= nx, "State: invalid dimensions nx = {}, ndx = {}", nx, ndx);
}

VecX State::integrate(const ConstVecRef& x, const ConstVecRef& dx) const {
  VecX out(nx_);
  integrate(x, dx, out);
  return out;
}

VecX State::difference(const ConstVecRef& x0, const ConstVecRef& x1) const {
  VecX out(ndx_);
  difference(x0, x1, out);
  return out;
}

VectorState::VectorState(int n) : State(n, n) {}

VecX VectorState::neutral() const { return VecX::Zero(nx()); }

void VectorState::integrate(const ConstVecRef& x, const ConstVecRef& dx, VecRef out) const {
  out = x + dx;
}

void VectorState::difference(const ConstVecRef& x0, const ConstVecRef& x1, VecRef out) const {
  out = x1 - x0;
}

void VectorState::integrate_jacobians(const ConstVecRef&, const ConstVecRef&, MatRef d_dx_state,
                                      MatRef d_d_dx) const {
  d_dx_state.setIdentity();
  d_d_dx.setIdentity();
}

void VectorState::difference_jacobians(const ConstVecRef&, const ConstVecRef&, MatRef d_dx0,
                                       MatRef d_dx1) const {
  d_dx0 = -MatX::Identity(nx(), nx());
  d_dx1.setIdentity();
}

}  // namespace mato::ocp
