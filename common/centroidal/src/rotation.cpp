#include "mato/centroidal/rotation.hpp"

#include <numbers>

#include "mato/core/error.hpp"

namespace mato::centroidal {
namespace {

double unwrap_towards(double angle, double near) {
  constexpr double kTurn = 2.0 * std::numbers::pi;
  return angle + kTurn * std::round((near - angle) / kTurn);
}

Vec3 unwrapped(const Vec3& a, const Vec3& near) {
  return Vec3(unwrap_towards(a[0], near[0]), unwrap_towards(a[1], near[1]),
              unwrap_towards(a[2], near[2]));
}

}  // namespace

Vec3 rpy_from_rotation(const Mat3& R, const Vec3& near) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  // Both branches describe R: (roll, pitch, yaw) and (roll + pi, pi - pitch, yaw + pi).
  const Vec3 a = unwrapped(Vec3(roll, pitch, yaw), near);
  const Vec3 b = unwrapped(
      Vec3(roll + std::numbers::pi, std::numbers::pi - pitch, yaw + std::numbers::pi), near);
  return (a - near).squaredNorm() <= (b - near).squaredNorm() ? a : b;
}

Vec3 rpy_rates_from_angular_velocity(const Vec3& a, const Vec3& omega) {
  ensure(std::abs(std::cos(a[1])) > 1e-6,
         "roll-pitch-yaw rates are undefined at pitch {} rad (gimbal lock)", a[1]);
  return angular_velocity_map(a).lu().solve(omega);
}

}  // namespace mato::centroidal
