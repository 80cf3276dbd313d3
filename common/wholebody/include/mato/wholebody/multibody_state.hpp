#pragma once
// The state of a floating-base robot, x = [q; v] (nx = nq + nv, ndx = 2 nv), on the manifold of
// mato::model's integrate / difference: x (+) [dq; dv] = [integrate(q, dq, 1); v + dv]. The base
// rotation moves by exp(dq_ang) R (a world-frame rotation vector), as for the velocities.
#include <memory>

#include "mato/model/model.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

class MultibodyState final : public ocp::State {
 public:
  // The model must outlive the state (it is shared by every action model of a problem).
  explicit MultibodyState(std::shared_ptr<const model::Model> model);

  const model::Model& model() const { return *model_; }
  const std::shared_ptr<const model::Model>& model_ptr() const { return model_; }
  int nq() const { return model_->nq; }
  int nv() const { return model_->nv; }

  using ocp::State::difference;
  using ocp::State::integrate;
  // [neutral configuration; zero velocity].
  VecX neutral() const override;
  void integrate(const ConstVecRef& x, const ConstVecRef& dx, VecRef out) const override;
  void difference(const ConstVecRef& x0, const ConstVecRef& x1, VecRef out) const override;
  void integrate_jacobians(const ConstVecRef& x, const ConstVecRef& dx, MatRef d_dx_state,
                           MatRef d_d_dx) const override;
  void difference_jacobians(const ConstVecRef& x0, const ConstVecRef& x1, MatRef d_dx0,
                            MatRef d_dx1) const override;

  // The configuration-only Jacobians of integrate(q, w, 1) (nv x nv): only the base-rotation
  // block differs from the identity, so they are returned as that 3x3 block:
  //   d_dq = exp(w_ang) (the rotation matrix), d_dw = J_left(w_ang) (left Jacobian of SO(3)).
  static void integrate_rotation_blocks(const Eigen::Vector3d& w_ang, Eigen::Matrix3d& d_dq,
                                        Eigen::Matrix3d& d_dw);

 private:
  std::shared_ptr<const model::Model> model_;
};

}  // namespace mato::wholebody
