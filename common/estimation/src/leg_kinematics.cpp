#include "mato/estimation/leg_kinematics.hpp"

#include "mato/model/configuration.hpp"
#include "mato/model/jacobian.hpp"
#include "mato/model/kinematics.hpp"

namespace mato::estimation {

LegKinematics::LegKinematics(const model::Robot& robot)
    : model_(robot.model), data_(model_), foot_frames_(robot.foot_frames) {
  ensure(model_.nv == 6 + kNumJoints, "LegKinematics: model '{}' has {} joints, expected {}",
         model_.name, model_.nv - 6, kNumJoints);
  q_ = model::neutral(model_);  // base at the origin, identity orientation: world = base frame
  point_jacobian_ = MatX::Zero(3, model_.nv);
  update(JointVector::Zero());
}

void LegKinematics::update(const JointVector& q) {
  q_.tail<kNumJoints>() = q;
  model::forward_kinematics(model_, data_, q_);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<std::size_t>(leg);
    feet_[l] = model::frame_placement(model_, data_, foot_frames_[l]).translation;
    point_jacobian_.setZero();
    model::frame_point_jacobian(model_, data_, foot_frames_[l], point_jacobian_);
    jacobians_[l] = point_jacobian_.block<3, 3>(0, 6 + kJointsPerLeg * leg);
  }
}

}  // namespace mato::estimation
