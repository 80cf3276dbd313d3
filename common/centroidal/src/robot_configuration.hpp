#pragma once
// q of a quadruped from a base pose and its joints (DESIGN.md layout).
#include "mato/core/types.hpp"
#include "mato/motion/motion_spec.hpp"

namespace mato::centroidal::detail {

inline VecX configuration(const Vec3& position, const Vec3& rpy,
                          const motion::JointVector& joints) {
  VecX q(motion::kConfigSize);
  const Quat orientation = motion::quaternion_from_rpy(rpy);
  q.head<3>() = position;
  q.segment<4>(3) = orientation.coeffs();  // x y z w
  q.tail<kNumJoints>() = joints;
  return q;
}

}  // namespace mato::centroidal::detail
