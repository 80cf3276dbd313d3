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
  frame_jacobian_ = MatX::Zero(6, model_.nv);
  update(JointVector::Zero());
}

void LegKinematics::update(const JointVector& q) {
  q_.tail<kNumJoints>() = q;
  model::forward_kinematics(model_, data_, q_);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<std::size_t>(leg);
    feet_[l] = model::frame_placement(model_, data_, foot_frames_[l]).translation;
    frame_jacobian_.setZero();
    model::frame_jacobian(model_, data_, foot_frames_[l], frame_jacobian_);
    jacobians_[l] = frame_jacobian_.block<3, 3>(0, 6 + kJointsPerLeg * leg);
    angular_jacobians_[l] = frame_jacobian_.block<3, 3>(3, 6 + kJointsPerLeg * leg);
  }
}

Vec3 standing_foot_base_velocity(const LegKinematics& kinematics, int leg, const Mat3& R,
                                 const Vec3& omega_world, const Vec3& qd_leg, double foot_radius) {
  const Vec3 r_world = R * kinematics.foot(leg);
  const Vec3 omega_foot = omega_world + R * (kinematics.angular_jacobian(leg) * qd_leg);
  const Vec3 centre_velocity = omega_foot.cross(Vec3(0.0, 0.0, foot_radius));
  return centre_velocity - (omega_world.cross(r_world) + R * (kinematics.jacobian(leg) * qd_leg));
}

}  // namespace mato::estimation
