#pragma once
// Per-leg kinematics the baselines need: foot positions, and the 3 x 3 block of each foot's
// point Jacobian over the leg's own joints (world frame), at one configuration.
#include <array>

#include "mato/control/types.hpp"
#include "mato/model/data.hpp"
#include "mato/model/model.hpp"

namespace mato::control {

using Mat3x18 = Eigen::Matrix<double, 3, 6 + kNumJoints>;

class LegKinematics {
 public:
  LegKinematics(const model::Model& model, std::array<model::FrameIndex, kNumLegs> foot_frames);

  // Forward kinematics and foot Jacobians at q.
  void update(const ConfigVector& q);

  const Vec3& foot(int leg) const { return feet_[static_cast<std::size_t>(leg)]; }
  // d foot / d (leg's joints), world frame.
  const Mat3& leg_jacobian(int leg) const { return leg_jacobians_[static_cast<std::size_t>(leg)]; }
  const Mat3& base_rotation() const { return base_rotation_; }
  const Vec3& base_position() const { return base_position_; }

 private:
  const model::Model& model_;
  model::Data data_;
  std::array<model::FrameIndex, kNumLegs> foot_frames_;
  MatX J_;
  std::array<Vec3, kNumLegs> feet_{};
  std::array<Mat3, kNumLegs> leg_jacobians_{};
  Mat3 base_rotation_ = Mat3::Identity();
  Vec3 base_position_ = Vec3::Zero();
};

// Cartesian PD for a swing foot, in the base frame (the foot relative to the base, so a
// drifting base does not drag the foot target): F = Kp (p_des - p) + Kd (v_des - v), applied
// as tau_leg = J_leg' R F. p_des, v_des come from the plan's joint angles and rates through
// the same kinematics, so they are the plan's foot relative to the plan's base.
struct CartesianGains {
  Vec3 kp = Vec3::Constant(500.0);  // N/m
  Vec3 kd = Vec3::Constant(10.0);   // N s/m
};

// Foot position and velocity relative to the base, in the base frame, from the leg's joint
// angles and rates (v_rel = R' J_leg qd_leg).
void foot_in_base(const LegKinematics& kin, int leg, const JointVector& qd, Vec3& position,
                  Vec3& velocity);

Vec3 swing_torque(const LegKinematics& kin, int leg, const Vec3& p_des, const Vec3& v_des,
                  const Vec3& p, const Vec3& v, const CartesianGains& gains);

}  // namespace mato::control
