#include "mato/wholebody/multibody_state.hpp"

#include "mato/core/error.hpp"
#include "mato/model/configuration.hpp"
#include "so3.hpp"

namespace mato::wholebody {

MultibodyState::MultibodyState(std::shared_ptr<const model::Model> model)
    : State(model ? model->nq + model->nv : 0, model ? 2 * model->nv : 0),
      model_(std::move(model)) {
  ensure(model_ != nullptr, "MultibodyState: model must not be null");
}

VecX MultibodyState::neutral() const {
  VecX x = VecX::Zero(nx());
  x.head(nq()) = model::neutral(*model_);
  return x;
}

void MultibodyState::integrate(const ConstVecRef& x, const ConstVecRef& dx, VecRef out) const {
  const int nq_ = nq();
  const int nv_ = nv();
  model::integrate(*model_, x.head(nq_), dx.head(nv_), 1.0, out.head(nq_));
  out.tail(nv_) = x.tail(nv_) + dx.tail(nv_);
}

void MultibodyState::difference(const ConstVecRef& x0, const ConstVecRef& x1, VecRef out) const {
  const int nq_ = nq();
  const int nv_ = nv();
  model::difference(*model_, x0.head(nq_), x1.head(nq_), out.head(nv_));
  out.tail(nv_) = x1.tail(nv_) - x0.tail(nv_);
}

void MultibodyState::integrate_rotation_blocks(const Eigen::Vector3d& w_ang, Eigen::Matrix3d& d_dq,
                                               Eigen::Matrix3d& d_dw) {
  // exp(w) exp(d) R = exp(exp(w) d) exp(w) R, and exp(w + d) = exp(J_left(w) d) exp(w).
  d_dq = so3::exp(w_ang);
  d_dw = so3::left_jacobian(w_ang);
}

void MultibodyState::integrate_jacobians(const ConstVecRef&, const ConstVecRef& dx,
                                         MatRef d_dx_state, MatRef d_d_dx) const {
  Eigen::Matrix3d rq, rw;
  integrate_rotation_blocks(dx.segment<3>(3), rq, rw);
  d_dx_state.setIdentity();
  d_d_dx.setIdentity();
  d_dx_state.block<3, 3>(3, 3) = rq;
  d_d_dx.block<3, 3>(3, 3) = rw;
}

void MultibodyState::difference_jacobians(const ConstVecRef& x0, const ConstVecRef& x1,
                                          MatRef d_dx0, MatRef d_dx1) const {
  // d = log(R1 R0^T): perturbing R1 by exp(e) gives d + J_left(d)^-1 e, perturbing R0 gives
  // d - J_right(d)^-1 e with J_right = J_left^T.
  const int nv_ = nv();
  VecX d(nv_);
  model::difference(*model_, x0.head(nq()), x1.head(nq()), d);
  const Eigen::Matrix3d jinv = so3::left_jacobian_inverse(d.segment<3>(3));
  d_dx0 = -MatX::Identity(ndx(), ndx());
  d_dx1.setIdentity();
  d_dx0.block<3, 3>(3, 3) = -jinv.transpose();
  d_dx1.block<3, 3>(3, 3) = jinv;
}

}  // namespace mato::wholebody
