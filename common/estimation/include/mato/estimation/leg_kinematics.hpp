#pragma once
// Each foot relative to the base, in the base frame, and its Jacobian with respect to its own
// leg's three joints: what leg odometry needs, from the same Model as everything else.
#include <array>

#include "mato/core/types.hpp"
#include "mato/model/data.hpp"
#include "mato/model/urdf_loader.hpp"

namespace mato::estimation {

using JointVector = Eigen::Matrix<double, kNumJoints, 1>;

class LegKinematics {
 public:
  explicit LegKinematics(const model::Robot& robot);

  // Foot positions and Jacobians at joint angles q (the model's joint order: FR, FL, HR, HL).
  void update(const JointVector& q);

  // Foot frame origin relative to the base origin, base frame.
  const Vec3& foot(int leg) const { return feet_.at(static_cast<std::size_t>(leg)); }
  // d foot / d (abad, hip, knee) of that leg, base frame.
  const Mat3& jacobian(int leg) const { return jacobians_.at(static_cast<std::size_t>(leg)); }
  // d (foot frame's angular velocity relative to the base) / d (abad, hip, knee), base frame.
  const Mat3& angular_jacobian(int leg) const {
    return angular_jacobians_.at(static_cast<std::size_t>(leg));
  }

 private:
  model::Model model_;
  model::Data data_;
  std::array<model::FrameIndex, kNumLegs> foot_frames_{};
  VecX q_;
  MatX frame_jacobian_;
  std::array<Vec3, kNumLegs> feet_{};
  std::array<Mat3, kNumLegs> jacobians_{};
  std::array<Mat3, kNumLegs> angular_jacobians_{};
};

// The base velocity (world) that a standing foot implies. The foot is a sphere of radius
// foot_radius on flat ground that rolls without slipping: its contact point is at rest, so its
// centre (the foot frame) moves at omega_foot x (foot_radius z), where omega_foot is the
// shank's angular velocity; then v_base = v_centre - (omega x R r + R J qd_leg). With radius 0
// this is the point-foot rule "a standing foot does not move". R: base to world; omega: base
// angular velocity, world; qd_leg: the leg's (abad, hip, knee) rates.
Vec3 standing_foot_base_velocity(const LegKinematics& kinematics, int leg, const Mat3& R,
                                 const Vec3& omega_world, const Vec3& qd_leg, double foot_radius);

}  // namespace mato::estimation
