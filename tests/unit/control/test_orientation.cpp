// Euler-angle parameterization: round trips, W(theta) against finite differences of the
// rotation, unwrapping.
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "mato/control/orientation.hpp"
#include "mato/model/spatial.hpp"

namespace mato::control {
namespace {

TEST(Orientation, RpyRoundTripAndConvention) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), pitch(-1.4, 1.4);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 rpy(angle(rng), pitch(rng), angle(rng));
    const Quat q = quaternion_from_rpy(rpy);
    // Convention R = Rz(yaw) Ry(pitch) Rx(roll), built independently.
    const Mat3 R =
        (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
         Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
            .toRotationMatrix();
    EXPECT_LT((q.toRotationMatrix() - R).norm(), 1e-12);
    EXPECT_LT((rpy_from_quaternion(q) - rpy).norm(), 1e-9) << rpy.transpose();
  }
}

TEST(Orientation, AngularVelocityMapMatchesFiniteDifferences) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), pitch(-1.3, 1.3), rate(-2.0, 2.0);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec3 rpy(angle(rng), pitch(rng), angle(rng));
    const Vec3 rpy_rate(rate(rng), rate(rng), rate(rng));
    const double eps = 1e-6;
    const Mat3 Rp = quaternion_from_rpy(rpy + eps * rpy_rate).toRotationMatrix();
    const Mat3 Rm = quaternion_from_rpy(rpy - eps * rpy_rate).toRotationMatrix();
    const Mat3 R = quaternion_from_rpy(rpy).toRotationMatrix();
    const Mat3 omega_hat = (Rp - Rm) / (2 * eps) * R.transpose();  // dR/dt R' = [omega]x (world)
    const Vec3 omega(omega_hat(2, 1), omega_hat(0, 2), omega_hat(1, 0));
    EXPECT_LT((angular_velocity_from_rpy_rate(rpy) * rpy_rate - omega).norm(), 1e-7);
    EXPECT_LT((rpy_rate_from_angular_velocity(rpy) * omega - rpy_rate).norm(), 1e-6);
    EXPECT_LT((rpy_rate_from_angular_velocity(rpy) * angular_velocity_from_rpy_rate(rpy) -
               Mat3::Identity())
                  .norm(),
              1e-12);
  }
}

TEST(Orientation, UnwrapKeepsTheRotationAndComesClosest) {
  constexpr double pi = std::numbers::pi;
  EXPECT_NEAR(unwrap_near(-pi + 0.1, pi), pi + 0.1, 1e-12);
  EXPECT_NEAR(unwrap_near(0.3, 4 * pi), 4 * pi + 0.3, 1e-12);
  EXPECT_NEAR(unwrap_near(0.3, 0.0), 0.3, 0.0);
  const Vec3 rpy(0.1, 0.2, -pi + 0.05);
  const Vec3 un = unwrap_rpy_near(rpy, Vec3(0, 0, pi));
  EXPECT_NEAR(un.z(), pi + 0.05, 1e-12);
  EXPECT_NEAR(rotation_angle_between(quaternion_from_rpy(un), quaternion_from_rpy(rpy)), 0.0, 1e-9);
  EXPECT_NEAR(rotation_angle_between(quaternion_from_rpy(Vec3(0, 0, 0.4)), Quat::Identity()), 0.4,
              1e-12);
}

}  // namespace
}  // namespace mato::control
