// Leg kinematics against the full model (feet in the world at a random base pose) and the
// Jacobians against central differences.
#include <gtest/gtest.h>

#include "estimation_test_support.hpp"
#include "mato/model/configuration.hpp"
#include "mato/model/jacobian.hpp"
#include "mato/model/kinematics.hpp"

namespace mato::estimation {
namespace {

TEST(LegKinematics, FeetMatchTheFullModelAtAnyBasePose) {
  const model::Robot& robot = test::mini_cheetah();
  LegKinematics kinematics(robot);
  JointVector q = test::standing_joints();
  q[0] += 0.2;
  q[4] -= 0.3;
  q[11] += 0.25;
  kinematics.update(q);

  VecX q_full = model::neutral(robot.model);
  const Quat base(Eigen::AngleAxisd(0.7, Vec3(0.3, -1.0, 0.4).normalized()));
  q_full.head<3>() = Vec3(0.4, -0.2, 0.5);
  q_full.segment<4>(3) = base.coeffs();
  q_full.tail<kNumJoints>() = q;
  model::Data data(robot.model);
  model::forward_kinematics(robot.model, data, q_full);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 world =
        model::frame_placement(robot.model, data, robot.foot_frames[static_cast<std::size_t>(leg)])
            .translation;
    EXPECT_TRUE(world.isApprox(q_full.head<3>() + base * kinematics.foot(leg), 1e-12))
        << "leg " << leg;
  }
}

TEST(LegKinematics, StandingFeetAreUnderTheHips) {
  // deploy/robots/mini_cheetah.yaml: feet at (+-0.19, +-0.115, 0.0195) with the base at 0.29.
  LegKinematics kinematics(test::mini_cheetah());
  kinematics.update(test::standing_joints());
  const std::array<Vec3, 4> expected = {
      Vec3(0.19, -0.115, 0.0195 - 0.29), Vec3(0.19, 0.115, 0.0195 - 0.29),
      Vec3(-0.19, -0.115, 0.0195 - 0.29), Vec3(-0.19, 0.115, 0.0195 - 0.29)};
  for (int leg = 0; leg < kNumLegs; ++leg)
    EXPECT_LT((kinematics.foot(leg) - expected[static_cast<std::size_t>(leg)]).norm(), 1e-5)
        << "leg " << leg;
}

TEST(LegKinematics, JacobianMatchesCentralDifferences) {
  LegKinematics kinematics(test::mini_cheetah());
  JointVector q = test::standing_joints();
  for (int j = 0; j < kNumJoints; ++j) q[j] += 0.05 * (j % 5) - 0.1;
  kinematics.update(q);
  std::array<Mat3, kNumLegs> J;
  for (int leg = 0; leg < kNumLegs; ++leg)
    J[static_cast<std::size_t>(leg)] = kinematics.jacobian(leg);
  const double h = 1e-6;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int k = 0; k < 3; ++k) {
      JointVector plus = q, minus = q;
      plus[3 * leg + k] += h;
      minus[3 * leg + k] -= h;
      kinematics.update(plus);
      const Vec3 fp = kinematics.foot(leg);
      kinematics.update(minus);
      const Vec3 fm = kinematics.foot(leg);
      EXPECT_LT(((fp - fm) / (2 * h) - J[static_cast<std::size_t>(leg)].col(k)).norm(), 1e-8)
          << "leg " << leg << " joint " << k;
    }
  }
}

// The base velocity a standing foot implies, checked on the full model (world-aligned frame
// Jacobian at a tilted, turning base): with it, the foot sphere's contact point is at rest
// (v_centre + omega_foot x (-radius z) = 0), and with radius 0 the foot frame itself is.
TEST(LegKinematics, AStandingFootImpliesTheBaseVelocityThatKeepsItsContactPointAtRest) {
  const model::Robot& robot = test::mini_cheetah();
  LegKinematics kinematics(robot);
  JointVector q = test::standing_joints();
  JointVector qd;
  for (int j = 0; j < kNumJoints; ++j) {
    q[j] += 0.04 * (j % 4) - 0.06;
    qd[j] = 1.5 * std::sin(1.7 * j + 0.3);
  }
  kinematics.update(q);
  const Quat base(Eigen::AngleAxisd(0.4, Vec3(0.2, 1.0, -0.3).normalized()));
  const Mat3 R = base.toRotationMatrix();
  const Vec3 omega(0.7, -1.1, 2.3);
  VecX q_full = model::neutral(robot.model);
  q_full.head<3>() = Vec3(0.1, 0.2, 0.3);
  q_full.segment<4>(3) = base.coeffs();
  q_full.tail<kNumJoints>() = q;
  model::Data data(robot.model);
  model::forward_kinematics(robot.model, data, q_full);
  MatX J = MatX::Zero(6, robot.model.nv);
  for (const double radius : {robot.config.foot_radius, 0.0}) {
    ASSERT_GT(robot.config.foot_radius, 0.01);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 v_base =
          standing_foot_base_velocity(kinematics, leg, R, omega, qd.segment<3>(3 * leg), radius);
      VecX v = VecX::Zero(robot.model.nv);
      v.head<3>() = v_base;
      v.segment<3>(3) = omega;
      v.tail<kNumJoints>() = qd;
      J.setZero();
      model::frame_jacobian(robot.model, data, robot.foot_frames[static_cast<std::size_t>(leg)], J);
      const Vec6 twist = J * v;
      const Vec3 contact_point_velocity =
          twist.head<3>() + twist.tail<3>().cross(Vec3(0.0, 0.0, -radius));
      EXPECT_LT(contact_point_velocity.norm(), 1e-12) << "leg " << leg << " radius " << radius;
      if (radius > 0.0) {
        // The rolling matters: the point-foot rule would be off by omega_foot x radius z.
        EXPECT_GT(twist.tail<3>().cross(Vec3(0.0, 0.0, radius)).norm(), 0.01) << "leg " << leg;
      }
    }
  }
}

}  // namespace
}  // namespace mato::estimation
