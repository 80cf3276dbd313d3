// The drives' law and limits, against hand-computed values.
#include <gtest/gtest.h>

#include "mato/sim/motor.hpp"
#include "mato/sim/soft_constraint.hpp"

namespace mato::sim {
namespace {

DriveLimits limits_for_test() {
  MotorConfig config;
  config.low_torque_limit = 6.0;
  config.damping_kd = {1.0, 2.0, 3.0};
  VecX effort(kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) effort[j] = j % 3 == 2 ? 26.0 : 17.0;
  return DriveLimits::from_config(config, effort);
}

TEST(Motor, PdLawWithFeedForward) {
  const DriveLimits limits = limits_for_test();
  JointCommand c = JointCommand::zero(kNumJoints);
  c.q_des.setConstant(0.5);
  c.qd_des.setConstant(-1.0);
  c.kp.setConstant(10.0);
  c.kd.setConstant(0.5);
  c.tau_ff.setConstant(0.25);
  const VecX q = VecX::Constant(kNumJoints, 0.2);
  const VecX qd = VecX::Constant(kNumJoints, 1.0);
  VecX tau(kNumJoints);
  drive_torques(limits, MotorMode::Command, c, q, qd, tau);
  // 10 (0.5 - 0.2) + 0.5 (-1 - 1) + 0.25 = 3 - 1 + 0.25
  for (int j = 0; j < kNumJoints; ++j) EXPECT_DOUBLE_EQ(tau[j], 2.25);
}

TEST(Motor, ClampsToEffortAndLowTorqueAndDisablesLegs) {
  const DriveLimits limits = limits_for_test();
  JointCommand c = JointCommand::zero(kNumJoints);
  c.tau_ff.setConstant(100.0);
  c.tau_ff[4] = -100.0;
  c.leg_mode[2] = LegMode::LowTorque;
  c.leg_mode[3] = LegMode::Disabled;
  VecX tau(kNumJoints);
  drive_torques(limits, MotorMode::Command, c, VecX::Zero(kNumJoints), VecX::Zero(kNumJoints), tau);
  EXPECT_DOUBLE_EQ(tau[0], 17.0);
  EXPECT_DOUBLE_EQ(tau[2], 26.0);
  EXPECT_DOUBLE_EQ(tau[4], -17.0);
  for (int j = 6; j < 9; ++j) EXPECT_DOUBLE_EQ(tau[j], 6.0) << "low-torque leg";
  for (int j = 9; j < 12; ++j) EXPECT_DOUBLE_EQ(tau[j], 0.0) << "disabled leg";
}

TEST(Motor, DampingAndOffModes) {
  const DriveLimits limits = limits_for_test();
  JointCommand c = JointCommand::zero(kNumJoints);
  c.tau_ff.setConstant(5.0);  // ignored in both modes
  VecX qd(kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) qd[j] = 0.1 * (j + 1);
  VecX tau(kNumJoints);
  drive_torques(limits, MotorMode::Damping, c, VecX::Zero(kNumJoints), qd, tau);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_DOUBLE_EQ(tau[j], -limits.damping_kd[j] * qd[j]);
  EXPECT_DOUBLE_EQ(limits.damping_kd[1], 2.0);
  drive_torques(limits, MotorMode::Off, c, VecX::Zero(kNumJoints), qd, tau);
  EXPECT_EQ(tau.cwiseAbs().maxCoeff(), 0.0);
}

TEST(Motor, TorqueSpeedLineLimitsOnlyMotoring) {
  MotorConfig config;
  config.torque_speed = TorqueSpeedConfig{{40.0, 40.0, 60.0}, {80.0, 80.0, 50.0}};
  const DriveLimits limits = DriveLimits::from_config(config, VecX::Constant(kNumJoints, 17.0));
  // Below the corner speed the effort limit binds; above it the line 40 (1 - qd / 80).
  EXPECT_DOUBLE_EQ(available_torque(limits, 0, 10.0, 1.0), 17.0);
  EXPECT_DOUBLE_EQ(available_torque(limits, 0, 60.0, 1.0), 10.0);
  EXPECT_DOUBLE_EQ(available_torque(limits, 0, -60.0, -1.0), 10.0);
  EXPECT_DOUBLE_EQ(available_torque(limits, 0, 100.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(available_torque(limits, 0, 60.0, -1.0), 17.0)
      << "braking keeps the effort limit";
  EXPECT_DOUBLE_EQ(available_torque(limits, 2, 40.0, 1.0), 12.0);  // 60 (1 - 40 / 50)
  JointCommand c = JointCommand::zero(kNumJoints);
  c.tau_ff.setConstant(30.0);
  VecX tau(kNumJoints);
  drive_torques(limits, MotorMode::Command, c, VecX::Zero(kNumJoints),
                VecX::Constant(kNumJoints, 60.0), tau);
  EXPECT_DOUBLE_EQ(tau[0], 10.0);
}

TEST(SoftConstraint, MapsSpringDamperToErpCfmAndBack) {
  // erp = h kp / (h kp + kd), cfm = 1 / (h kp + kd): kp 5e4, kd 300, h 1e-3 -> 50 / 350, 1 / 350.
  const SoftConstraint soft = soft_constraint(5e4, 300.0, 1e-3);
  EXPECT_DOUBLE_EQ(soft.erp, 50.0 / 350.0);
  EXPECT_DOUBLE_EQ(soft.cfm, 1.0 / 350.0);
  EXPECT_NEAR(soft_stiffness(soft, 1e-3), 5e4, 1e-9);
  EXPECT_NEAR(soft_damping(soft), 300.0, 1e-12);
  EXPECT_DOUBLE_EQ(soft_constraint(100.0, 0.0, 1e-3).erp, 1.0);  // pure spring: full correction
  EXPECT_THROW(soft_constraint(0.0, 0.0, 1e-3), Error);
  EXPECT_THROW(soft_constraint(-1.0, 1.0, 1e-3), Error);
  EXPECT_THROW(soft_constraint(1.0, 1.0, 0.0), Error);
}

}  // namespace
}  // namespace mato::sim
