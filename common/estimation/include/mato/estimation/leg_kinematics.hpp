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

 private:
  model::Model model_;
  model::Data data_;
  std::array<model::FrameIndex, kNumLegs> foot_frames_{};
  VecX q_;
  MatX point_jacobian_;
  std::array<Vec3, kNumLegs> feet_{};
  std::array<Mat3, kNumLegs> jacobians_{};
};

}  // namespace mato::estimation
