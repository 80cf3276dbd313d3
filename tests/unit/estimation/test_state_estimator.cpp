// The whole estimator on synthetic data from mato::model: a base swaying in six directions
// over four fixed feet (joints by inverse kinematics, joint rates from the no-slip condition,
// IMU from the analytic motion), and a free fall; the estimate is compared with the truth.
#include <cstdio>

#include <gtest/gtest.h>

#include "estimation_test_support.hpp"

namespace mato::estimation {
namespace {

constexpr double kDt = 0.002;

// The joint torques that hold `force` (world, ground on foot) on each foot: tau = -J^T R^T f.
JointVector holding_torques(const LegKinematics& k, const Mat3& R,
                            const std::array<Vec3, 4>& force) {
  JointVector tau;
  for (int leg = 0; leg < kNumLegs; ++leg)
    tau.segment<3>(3 * leg) =
        -k.jacobian(leg).transpose() * (R.transpose() * force[static_cast<std::size_t>(leg)]);
  return tau;
}

TEST(ContactEstimator, RecoversTheFootForceAndSwitchesWithHysteresis) {
  const model::Robot& robot = test::mini_cheetah();
  LegKinematics k(robot);
  k.update(test::standing_joints());
  const Mat3 R = Eigen::AngleAxisd(0.2, Vec3(1, 1, 0).normalized()).toRotationMatrix();
  ContactEstimator contacts(ContactConfig{.force_on = 12.0, .force_off = 5.0});
  const std::array<Vec3, 4> forces = {Vec3(1, 2, 30), Vec3(0, 0, 8), Vec3(-3, 1, 13),
                                      Vec3(0, 0, 2)};
  contacts.update(k, R, holding_torques(k, R, forces));
  for (int leg = 0; leg < kNumLegs; ++leg)
    EXPECT_TRUE(contacts.force(leg).isApprox(forces[static_cast<std::size_t>(leg)], 1e-9))
        << "leg " << leg;
  EXPECT_TRUE(contacts.contact(0));
  EXPECT_FALSE(contacts.contact(1));  // 8 N: between the thresholds, never switched on
  EXPECT_TRUE(contacts.contact(2));
  EXPECT_FALSE(contacts.contact(3));
  EXPECT_DOUBLE_EQ(contacts.trust(0), 1.0);
  EXPECT_NEAR(contacts.trust(1), 3.0 / 7.0,
              1e-9);  // the force is recovered to round-off, not exactly
  EXPECT_DOUBLE_EQ(contacts.trust(3), 0.0);
  // Leg 2 unloads to 8 N: still in contact (above force_off); to 4 N: released.
  std::array<Vec3, 4> lighter = forces;
  lighter[2] = Vec3(0, 0, 8);
  contacts.update(k, R, holding_torques(k, R, lighter));
  EXPECT_TRUE(contacts.contact(2));
  lighter[2] = Vec3(0, 0, 4);
  contacts.update(k, R, holding_torques(k, R, lighter));
  EXPECT_FALSE(contacts.contact(2));
}

TEST(StateEstimator, TracksASwayingBaseOverFixedFeet) {
  const model::Robot& robot = test::mini_cheetah();
  const test::SwayingBase motion;
  LegKinematics kinematics(robot);
  // The feet stay where the standing pose puts them at t = 0, on the ground (foot radius).
  kinematics.update(test::standing_joints());
  std::array<Vec3, 4> feet_world;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Vec3 f = motion.position(0) + motion.orientation(0) * kinematics.foot(leg);
    f.z() = robot.config.foot_radius;
    feet_world[static_cast<std::size_t>(leg)] = f;
  }
  const double weight = model::total_mass(robot.model) * 9.81;
  const std::array<Vec3, 4> load = {Vec3(0, 0, weight / 4), Vec3(0, 0, weight / 4),
                                    Vec3(0, 0, weight / 4), Vec3(0, 0, weight / 4)};
  // The IMU's world yaw is arbitrary: the estimator must take it out.
  const Quat imu_yaw(Eigen::AngleAxisd(0.9, Vec3::UnitZ()));

  // This synthetic world holds the foot frames still (point feet, the default); sphere feet
  // that roll are checked against ODE in test_estimator_sim.
  StateEstimator estimator(robot, EstimatorConfig{});
  JointVector q = test::standing_joints();
  double worst_p = 0.0, worst_v = 0.0, worst_angle = 0.0;
  for (int k = 0; k <= 1500; ++k) {
    const double t = k * kDt;
    const Vec3 p = motion.position(t), v = motion.velocity(t), omega = motion.angular_velocity(t);
    const Quat orientation = motion.orientation(t);
    const Mat3 R = orientation.toRotationMatrix();
    std::array<Vec3, 4> feet_base;
    for (std::size_t l = 0; l < 4; ++l) feet_base[l] = R.transpose() * (feet_world[l] - p);
    q = test::solve_legs(kinematics, feet_base, q);
    JointVector qd;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 r = kinematics.foot(leg);
      qd.segment<3>(3 * leg) = -kinematics.jacobian(leg).lu().solve(
          R.transpose() * v + (R.transpose() * omega).cross(r));
    }
    ImuReading imu;
    imu.orientation = imu_yaw * orientation;
    imu.angular_velocity = R.transpose() * omega;
    imu.linear_acceleration = R.transpose() * (motion.acceleration(t) - Vec3(0, 0, -9.81));
    const BaseEstimate& e = estimator.update(q, qd, holding_torques(kinematics, R, load), imu, kDt);
    worst_angle = std::max(worst_angle, e.orientation.angularDistance(orientation));
    EXPECT_TRUE(e.linear_velocity.allFinite());
    for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_TRUE(e.contact[static_cast<std::size_t>(leg)]);
    worst_p = std::max(worst_p, (e.position - p).norm());
    worst_v = std::max(worst_v, (e.linear_velocity - v).norm());
    EXPECT_TRUE(e.angular_velocity.isApprox(omega, 1e-8));
  }
  std::printf(
      "[ swaying base ] worst position error %.2e m, velocity error %.2e m/s, orientation %.1e rad\n",
      worst_p, worst_v, worst_angle);
  EXPECT_LT(worst_angle, 1e-9);
  // Exact measurements: the errors left are the filter's prediction lag within a 2 ms step.
  EXPECT_LT(worst_p, 1e-4);
  EXPECT_LT(worst_v, 1e-3);
}

TEST(StateEstimator, FreeFallFollowsTheImuWhenNoFootIsLoaded) {
  const model::Robot& robot = test::mini_cheetah();
  StateEstimator estimator(robot, EstimatorConfig{});
  const JointVector q = test::standing_joints();
  const JointVector zero = JointVector::Zero();
  ImuReading standing;
  standing.linear_acceleration = Vec3(0, 0, 9.81);
  // Half a second standing still on the ground (loaded feet), then released: zero specific force.
  LegKinematics k(robot);
  k.update(q);
  const double weight = model::total_mass(robot.model) * 9.81;
  const std::array<Vec3, 4> load = {Vec3(0, 0, weight / 4), Vec3(0, 0, weight / 4),
                                    Vec3(0, 0, weight / 4), Vec3(0, 0, weight / 4)};
  for (int i = 0; i < 250; ++i)
    estimator.update(q, zero, holding_torques(k, Mat3::Identity(), load), standing, kDt);
  const double z0 = estimator.estimate().position.z();
  EXPECT_NEAR(z0, robot.config.standing_base_height, 1e-5);
  ImuReading falling;  // free fall: the accelerometer reads nothing
  for (int i = 1; i <= 150; ++i) estimator.update(q, zero, zero, falling, kDt);
  const double t = 150 * kDt;
  const BaseEstimate& e = estimator.estimate();
  for (bool c : e.contact) EXPECT_FALSE(c);
  std::printf("[ free fall ] after %.1f s: v_z %.4f (truth %.4f), z %.4f (truth %.4f)\n", t,
              e.linear_velocity.z(), -9.81 * t, e.position.z(), z0 - 0.5 * 9.81 * t * t);
  // Unloaded legs say nothing about the base velocity: the fall is the IMU's, integrated by the
  // process model. Only in the first cycles after release, while the feet are still believed on
  // the ground (their variance grows at swing_foot_noise^2 per second), the kinematic offsets
  // hold the base back a little: about 1 % of the 2.9 m/s fall speed.
  EXPECT_NEAR(e.linear_velocity.z(), -9.81 * t, 0.01 * 9.81 * t);
  EXPECT_NEAR(e.position.z(), z0 - 0.5 * 9.81 * t * t, 0.005);
}

TEST(StateEstimator, ResetStartsOverFromTheFeet) {
  const model::Robot& robot = test::mini_cheetah();
  StateEstimator estimator(robot, EstimatorConfig{});
  ImuReading level;
  level.linear_acceleration = Vec3(0, 0, 9.81);
  const JointVector q = test::standing_joints();
  estimator.update(q, JointVector::Zero(), JointVector::Zero(), level, kDt);
  EXPECT_TRUE(estimator.estimate().initialized);
  EXPECT_NEAR(estimator.estimate().position.z(), robot.config.standing_base_height, 1e-5);
  estimator.reset();
  EXPECT_FALSE(estimator.estimate().initialized);
}

}  // namespace
}  // namespace mato::estimation
