#pragma once
// The orientation parameterisation of the centroidal optimisation: roll-pitch-yaw angles
// a = (roll, pitch, yaw) with R(a) = Rz(yaw) Ry(pitch) Rx(roll), the MotionSpec convention, used
// for the angular excursion theta and for the ellipsoid orientation gamma alike.
//
// Angular velocity in the world frame from the angle rates: omega = W(a) da/dt with
//   W(a) = [cos(yaw) cos(pitch)  -sin(yaw)  0]
//          [sin(yaw) cos(pitch)   cos(yaw)  0]
//          [-sin(pitch)           0         1]
// (columns: the world-frame roll, pitch and yaw axes), singular at pitch = +-pi/2.
//
// Templated on the scalar so that ceres::Jet (and Jet of Jet) flows through.
#include <cmath>

#include "mato/centroidal/scalar.hpp"
#include "mato/core/types.hpp"

namespace mato::centroidal {

template <typename T> Mat3T<T> rotation_from_rpy(const Vec3T<T>& a) {
  using std::cos;
  using std::sin;
  const T cr = cos(a[0]), sr = sin(a[0]);
  const T cp = cos(a[1]), sp = sin(a[1]);
  const T cy = cos(a[2]), sy = sin(a[2]);
  Mat3T<T> R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return R;
}

template <typename T> Mat3T<T> angular_velocity_map(const Vec3T<T>& a) {
  using std::cos;
  using std::sin;
  const T cp = cos(a[1]), sp = sin(a[1]);
  const T cy = cos(a[2]), sy = sin(a[2]);
  Mat3T<T> W;
  W << cy * cp, -sy, constant<T>(0.0),  //
      sy * cp, cy, constant<T>(0.0),    //
      -sp, constant<T>(0.0), constant<T>(1.0);
  return W;
}

// Roll-pitch-yaw angles of R on the branch closest to `near` (each angle unwrapped by whole
// turns towards it), so that a 180 deg yaw stays pi rather than jumping to -pi.
Vec3 rpy_from_rotation(const Mat3& R, const Vec3& near = Vec3::Zero());

// Angle rates that produce the world angular velocity omega at angles a: W(a)^-1 omega.
// Throws mato::Error at the pitch singularity.
Vec3 rpy_rates_from_angular_velocity(const Vec3& a, const Vec3& omega);

}  // namespace mato::centroidal
