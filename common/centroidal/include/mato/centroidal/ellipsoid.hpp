#pragma once
// The equimomental ellipsoid (paper Sec. III-A, after [8]): a solid ellipsoid of the robot's
// mass m with semi-axes e = (ex, ey, ez) along its own frame R(gamma) and the same rotational
// inertia about the CoM as the robot,
//   I_ellip = R(gamma) diag(m/5 (ey^2 + ez^2), m/5 (ex^2 + ez^2), m/5 (ex^2 + ey^2)) R(gamma)^T,
// and the same mass, m = 4/3 pi ex ey ez rho (eq. 3b) for the average density rho.
#include "mato/centroidal/rotation.hpp"
#include "mato/centroidal/scalar.hpp"
#include "mato/core/types.hpp"

namespace mato::centroidal {

// Principal moments (Ixx, Iyy, Izz) of the ellipsoid in its own frame.
template <typename T> Vec3T<T> ellipsoid_principal_moments(const Vec3T<T>& e, double mass) {
  const T x2 = e[0] * e[0], y2 = e[1] * e[1], z2 = e[2] * e[2];
  const T k = constant<T>(mass / 5.0);
  return Vec3T<T>(k * (y2 + z2), k * (x2 + z2), k * (x2 + y2));
}

// I_ellip(e, gamma) in the world frame.
template <typename T>
Mat3T<T> ellipsoid_inertia(const Vec3T<T>& e, const Vec3T<T>& gamma, double mass) {
  return congruence(rotation_from_rpy(gamma), ellipsoid_principal_moments(e, mass));
}

// 4/3 pi ex ey ez rho.
double ellipsoid_mass(const Vec3& e, double density);

// An ellipsoid matching a rotational inertia.
struct EllipsoidFit {
  Vec3 semi_axes = Vec3::Zero();  // m
  Vec3 rpy = Vec3::Zero();        // gamma, rad
  double density = 0.0;           // kg/m^3, so that the ellipsoid has the given mass
};

// The equimomental ellipsoid of a rotational inertia (world frame, about the CoM) and mass:
// semi-axes from the principal moments, ex^2 = 5/(2m) (Iyy + Izz - Ixx) and so on. Of the 24
// right-handed assignments of principal axes to the ellipsoid's x, y, z the one closest to the
// rotation `near_frame` is taken, and gamma is the roll-pitch-yaw branch closest to `near_rpy`.
// Throws mato::Error if the inertia is not symmetric positive definite or breaks the triangle
// inequality of its principal moments (no solid ellipsoid has it).
EllipsoidFit fit_ellipsoid(const Mat3& inertia, double mass,
                           const Mat3& near_frame = Mat3::Identity(),
                           const Vec3& near_rpy = Vec3::Zero());

// rho of eq. (3b) from a CRB inertia: the density of its equimomental ellipsoid.
double density_from_inertia(const Mat3& inertia, double mass);

}  // namespace mato::centroidal
