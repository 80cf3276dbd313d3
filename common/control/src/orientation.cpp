#include "mato/control/orientation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mato::control {

Vec3 rpy_from_quaternion(const Quat& quat) {
  const Mat3 r = quat.normalized().toRotationMatrix();
  // R = Rz(y) Ry(p) Rx(r): R(2,0) = -sin p, R(2,1) = cos p sin r, R(2,2) = cos p cos r,
  // R(1,0) = sin y cos p, R(0,0) = cos y cos p.
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return {roll, pitch, yaw};
}

Quat quaternion_from_rpy(const Vec3& rpy) {
  return Quat(Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) *
              Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
              Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()));
}

Mat3 angular_velocity_from_rpy_rate(const Vec3& rpy) {
  // omega = z yaw' + Rz(yaw) y pitch' + Rz(yaw) Ry(pitch) x roll'.
  const double cp = std::cos(rpy.y()), sp = std::sin(rpy.y());
  const double cy = std::cos(rpy.z()), sy = std::sin(rpy.z());
  Mat3 e;
  e << cy * cp, -sy, 0.0, sy * cp, cy, 0.0, -sp, 0.0, 1.0;
  return e;
}

Mat3 rpy_rate_from_angular_velocity(const Vec3& rpy) {
  const double cp = std::cos(rpy.y()), tp = std::tan(rpy.y());
  const double cy = std::cos(rpy.z()), sy = std::sin(rpy.z());
  Mat3 w;
  w << cy / cp, sy / cp, 0.0, -sy, cy, 0.0, cy * tp, sy * tp, 1.0;
  return w;
}

double unwrap_near(double angle, double reference) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  return angle + kTwoPi * std::round((reference - angle) / kTwoPi);
}

Vec3 unwrap_rpy_near(const Vec3& rpy, const Vec3& reference) {
  return {unwrap_near(rpy.x(), reference.x()), rpy.y(), unwrap_near(rpy.z(), reference.z())};
}

double rotation_angle_between(const Quat& a, const Quat& b) {
  return a.normalized().angularDistance(b.normalized());
}

}  // namespace mato::control
