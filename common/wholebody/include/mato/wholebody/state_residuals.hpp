#pragma once
// Residuals on the floating-base state x = [q; v] itself: the state regularisation of L_wbd
// (posture and velocity toward their targets) and the joint angles (whose bounds a barrier
// activation turns into the soft joint-limit term). They read nothing from the knot's kinematics;
// velocity and joint angles are coordinates of x (ocp::CoordinateResidual).
#include <memory>

#include "mato/model/model.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

// r = q (-) posture (nv), over the configuration columns. d r / d q is the identity but for the
// base rotation, J_left(r_rot)^-1.
class PostureResidual final : public ocp::Residual {
 public:
  PostureResidual(std::shared_ptr<const model::Model> model, int nu, VecX posture);
  std::unique_ptr<ocp::ResidualData> create_data(ocp::SharedData* shared) const override;
  void calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                 const ConstVecRef& u) const override;

 private:
  std::shared_ptr<const model::Model> model_;
  VecX posture_;  // nq
};

// r = v - target (nv), over the velocity columns.
std::shared_ptr<const ocp::Residual> velocity_residual(const model::Model& model, int nu,
                                                       VecX target);

// r = the joint angles q_j (nv - 6), over the joint columns of the configuration.
std::shared_ptr<const ocp::Residual> joint_position_residual(const model::Model& model, int nu);

}  // namespace mato::wholebody
