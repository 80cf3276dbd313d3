#include "mato/control/leg_kinematics.hpp"

#include "mato/core/error.hpp"
#include "mato/model/jacobian.hpp"
#include "mato/model/kinematics.hpp"

namespace mato::control {

LegKinematics::LegKinematics(const model::Model& model,
                             std::array<model::FrameIndex, kNumLegs> foot_frames)
    : model_(model), data_(model), foot_frames_(foot_frames), J_(MatX::Zero(3, model.nv)) {
  ensure(model.nv == 6 + kNumJoints, "leg kinematics: model '{}' has {} velocity dofs, expected {}",
         model.name, model.nv, 6 + kNumJoints);
}

void LegKinematics::update(const ConfigVector& q) {
  model::forward_kinematics(model_, data_, q);
  base_rotation_ = data_.oMi[0].rotation;
  base_position_ = data_.oMi[0].translation;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<std::size_t>(leg);
    feet_[l] = model::frame_placement(model_, data_, foot_frames_[l]).translation;
    model::frame_point_jacobian(model_, data_, foot_frames_[l], J_);
    leg_jacobians_[l] = J_.block<3, 3>(0, 6 + kJointsPerLeg * leg);
  }
}

void foot_in_base(const LegKinematics& kin, int leg, const JointVector& qd, Vec3& position,
                  Vec3& velocity) {
  const Mat3& R = kin.base_rotation();
  position = R.transpose() * (kin.foot(leg) - kin.base_position());
  velocity =
      R.transpose() * (kin.leg_jacobian(leg) * qd.segment<kJointsPerLeg>(kJointsPerLeg * leg));
}

Vec3 swing_torque(const LegKinematics& kin, int leg, const Vec3& p_des, const Vec3& v_des,
                  const Vec3& p, const Vec3& v, const CartesianGains& gains) {
  const Vec3 force_base = gains.kp.cwiseProduct(p_des - p) + gains.kd.cwiseProduct(v_des - v);
  return kin.leg_jacobian(leg).transpose() * (kin.base_rotation() * force_base);
}

}  // namespace mato::control
