#pragma once
// The MPC's orientation parameterization: Z-Y-X Euler angles theta = (roll, pitch, yaw) with
// R = Rz(yaw) Ry(pitch) Rx(roll), the convention of the motion specs. Three numbers make q_b
// six-dimensional as in the paper's q_b = [p_b; theta_b], and the twisting jump's yaw of pi
// stays a plain number (angles are unwrapped along a plan, never folded into (-pi, pi]).
// The velocity map W(theta) of eq. (5) is singular at pitch = +-pi/2; the motions of this
// project stay far from it (docs/control.md).
#include "mato/core/types.hpp"

namespace mato::control {

// (roll, pitch, yaw) of a unit quaternion, each in (-pi, pi] (pitch in [-pi/2, pi/2]).
Vec3 rpy_from_quaternion(const Quat& q);
Quat quaternion_from_rpy(const Vec3& rpy);

// omega_world = E(theta) d(theta)/dt.
Mat3 angular_velocity_from_rpy_rate(const Vec3& rpy);
// W(theta) = E(theta)^-1: d(theta)/dt = W(theta) omega_world (eq. 5). Needs cos(pitch) != 0.
Mat3 rpy_rate_from_angular_velocity(const Vec3& rpy);

// angle + 2 pi k for the integer k that brings it closest to `reference`.
double unwrap_near(double angle, double reference);
// The same rotation as rpy, with each angle shifted by whole turns to lie closest to `reference`.
// (Roll and yaw are unwrapped; pitch is already continuous away from +-pi/2.)
Vec3 unwrap_rpy_near(const Vec3& rpy, const Vec3& reference);

// Angle (rad, in [0, pi]) of the rotation taking b to a.
double rotation_angle_between(const Quat& a, const Quat& b);

}  // namespace mato::control
