#pragma once
// Feed-forward joint torques from the MPC's contact forces f and joint accelerations a
// (Fig. 2, "ID"). The base acceleration they imply comes from the centroidal balance
//   A(q) dv/dt + dA/dt v = [sum f + m g; sum (p_j - r) x f_j]   =>
//   A_b dnu_b/dt = hdot - A_j a - dA/dt v,
// then RNEA with the contact forces as external point forces at the foot frames gives
//   tau = M dv/dt + h(q, v) - sum J_j' f_j,
// whose base rows vanish (up to round-off) by construction: base_residual() shows it.
// Everything is at the measured state; no allocation after construction.
#include <array>

#include "mato/control/types.hpp"
#include "mato/model/data.hpp"
#include "mato/model/model.hpp"
#include "mato/model/rnea.hpp"

namespace mato::control {

class InverseDynamics {
 public:
  InverseDynamics(const model::Model& model, std::array<model::FrameIndex, kNumLegs> foot_frames);

  // forces: column j = force on foot j (world); zero for feet off the ground.
  const JointVector& compute(const ConfigVector& q, const VelocityVector& v,
                             const LegVectors& forces, const JointVector& joint_acceleration);

  const JointVector& torque() const { return torque_; }
  const VelocityVector& acceleration() const { return acceleration_; }  // [dnu_b/dt; a]
  const Vec6& base_residual() const { return base_residual_; }
  const LegVectors& foot_positions() const { return feet_; }

 private:
  const model::Model& model_;
  model::Data data_;
  std::array<model::FrameIndex, kNumLegs> foot_frames_;
  std::array<model::PointForce, kNumLegs> point_forces_;
  Eigen::Matrix<double, 6, 6 + kNumJoints> A_ = Eigen::Matrix<double, 6, 6 + kNumJoints>::Zero();
  LegVectors feet_ = LegVectors::Zero();
  VelocityVector acceleration_ = VelocityVector::Zero();
  JointVector torque_ = JointVector::Zero();
  Vec6 base_residual_ = Vec6::Zero();
};

}  // namespace mato::control
