#pragma once
// Eigen aliases used across mato. Fixed sizes where the size is a fact of the problem.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mato {

template <typename S> using Vec3T = Eigen::Matrix<S, 3, 1>;
template <typename S> using Vec6T = Eigen::Matrix<S, 6, 1>;
template <typename S> using Mat3T = Eigen::Matrix<S, 3, 3>;
template <typename S> using Mat6T = Eigen::Matrix<S, 6, 6>;
template <typename S> using VecXT = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <typename S> using MatXT = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
template <typename S> using QuatT = Eigen::Quaternion<S>;

using Vec3 = Vec3T<double>;
using Vec4 = Eigen::Vector4d;
using Vec6 = Vec6T<double>;
using Mat3 = Mat3T<double>;
using Mat6 = Mat6T<double>;
using VecX = VecXT<double>;
using MatX = MatXT<double>;
using Quat = QuatT<double>;

// Quadruped facts fixed by the design: four legs (FR, FL, HR, HL), three joints each.
inline constexpr int kNumLegs = 4;
inline constexpr int kJointsPerLeg = 3;
inline constexpr int kNumJoints = kNumLegs * kJointsPerLeg;

}  // namespace mato
