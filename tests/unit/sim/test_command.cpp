// Bad commands are rejected and the last valid one holds; silence and e-stops mean damping
// (the e-stop latched until an explicit clear, as in the gateway).
#include <gtest/gtest.h>

#include <limits>

#include "mato/sim/command_gate.hpp"
#include "test_support.hpp"

namespace mato::sim {
namespace {

CommandLimits limits() { return CommandLimits::from_config(MotorConfig{}, kNumJoints); }

JointCommand valid_command(double q = 0.1) {
  JointCommand c = JointCommand::zero(kNumJoints);
  c.q_des.setConstant(q);
  c.kp.setConstant(20.0);
  c.kd.setConstant(0.5);
  return c;
}

TEST(CheckCommand, NamesTheFirstProblem) {
  EXPECT_FALSE(check_command(valid_command(), limits()).has_value());
  JointCommand c = valid_command();
  c.qd_des[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(check_command(c, limits()).value(), "qd_des[3] is NaN");
  c = valid_command();
  c.tau_ff[11] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(check_command(c, limits()).value(), "tau_ff[11] is infinite");
  c = valid_command();
  c.kp.resize(11);
  EXPECT_EQ(check_command(c, limits()).value(), "kp has 11 entries, expected 12 (one per joint)");
  c = valid_command();
  c.kp[4] = 900.0;
  EXPECT_EQ(check_command(c, limits()).value(), "kp[4] = 900 is above the limit 500");
  c = valid_command();
  c.kd[0] = -0.1;
  EXPECT_EQ(check_command(c, limits()).value(), "kd[0] = -0.1 is negative");
  c = valid_command();
  c.kd[7] = 10.5;
  EXPECT_EQ(check_command(c, limits()).value(), "kd[7] = 10.5 is above the limit 10");
  c = valid_command();
  c.leg_mode[1] = static_cast<LegMode>(7);
  EXPECT_EQ(check_command(c, limits()).value(), "leg_mode[1] = 7 is not a leg mode");
}

TEST(CommandGate, RejectedCommandsLeaveTheLastValidOne) {
  CommandGate gate(limits(), 0.1, JointCommand::zero(kNumJoints));
  ASSERT_TRUE(gate.arm());
  EXPECT_FALSE(gate.offer(valid_command(0.3), 0.0).has_value());
  JointCommand bad = valid_command(0.9);
  bad.q_des[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(gate.offer(bad, 0.01).has_value());
  bad = valid_command(0.9);
  bad.kp[0] = 1e6;
  EXPECT_TRUE(gate.offer(bad, 0.02).has_value());
  EXPECT_EQ(gate.accepted(), 1u);
  EXPECT_EQ(gate.rejected(), 2u);
  EXPECT_DOUBLE_EQ(gate.command().q_des[2], 0.3);
  EXPECT_EQ(gate.update(0.05), MotorMode::Command);
}

TEST(CommandGate, SilenceLongerThanTheTimeoutMeansDamping) {
  CommandGate gate(limits(), 0.1, JointCommand::zero(kNumJoints));
  ASSERT_TRUE(gate.arm());
  EXPECT_EQ(gate.update(10.0), MotorMode::Command) << "no timeout before the first command";
  ASSERT_FALSE(gate.offer(valid_command(), 10.0).has_value());
  EXPECT_EQ(gate.update(10.1), MotorMode::Command);
  EXPECT_EQ(gate.update(10.1001), MotorMode::Damping);
  EXPECT_EQ(gate.update(10.5), MotorMode::Damping);
  EXPECT_EQ(gate.timeouts(), 1u) << "one entry into the timeout";
  ASSERT_FALSE(gate.offer(valid_command(), 10.6).has_value());
  EXPECT_EQ(gate.update(10.6), MotorMode::Command);
  // Bad commands do not keep the stream alive.
  JointCommand bad = valid_command();
  bad.kd[1] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(gate.offer(bad, 10.65).has_value());
  EXPECT_EQ(gate.update(10.75), MotorMode::Damping);
  EXPECT_EQ(gate.timeouts(), 2u);
}

TEST(CommandGate, EstopLatchesUntilAnExplicitClearAndAFreshCommand) {
  CommandGate gate(limits(), 0.1, JointCommand::zero(kNumJoints));
  ASSERT_TRUE(gate.arm());
  ASSERT_FALSE(gate.offer(valid_command(), 0.0).has_value());
  EXPECT_FALSE(gate.clear_estop()) << "nothing latched, nothing to clear";
  gate.set_estop(true);
  EXPECT_EQ(gate.update(0.01), MotorMode::Damping);
  EXPECT_FALSE(gate.clear_estop()) << "a clear while a source is engaged does nothing";
  gate.set_estop(false);  // the source released, but nobody cleared
  ASSERT_FALSE(gate.offer(valid_command(), 0.02).has_value());
  EXPECT_EQ(gate.update(0.02), MotorMode::Damping) << "released is not cleared: still latched";
  EXPECT_TRUE(gate.estopped());
  EXPECT_FALSE(gate.arm()) << "refused while latched";
  EXPECT_EQ(gate.arm_refusals(), 1u);
  EXPECT_TRUE(gate.clear_estop());
  EXPECT_FALSE(gate.estopped());
  EXPECT_TRUE(gate.awaiting_command());
  EXPECT_FALSE(gate.armed()) << "the e-stop disarmed";
  ASSERT_TRUE(gate.arm());
  EXPECT_EQ(gate.update(0.03), MotorMode::Damping)
      << "a command from before the clear does not count";
  ASSERT_FALSE(gate.offer(valid_command(), 0.04).has_value());
  EXPECT_EQ(gate.update(0.04), MotorMode::Command);
  EXPECT_EQ(gate.estops(), 1u);
  // A second engagement counts once however often it is repeated, and survives a reset.
  gate.set_estop(true);
  gate.set_estop(true);
  gate.reset(JointCommand::zero(kNumJoints));
  EXPECT_EQ(gate.update(0.05), MotorMode::Damping);
  EXPECT_EQ(gate.estops(), 2u);
}

TEST(CommandGate, DisarmedItAppliesNoControllerCommand) {
  CommandGate gate(limits(), 0.1, valid_command(0.1));
  EXPECT_FALSE(gate.armed()) << "starts disarmed";
  ASSERT_FALSE(gate.offer(valid_command(0.7), 0.0).has_value());
  EXPECT_EQ(gate.update(0.0), MotorMode::Command);
  EXPECT_DOUBLE_EQ(gate.command().q_des[0], 0.1)
      << "disarmed: the initial command holds, not the controller's";
  EXPECT_EQ(gate.accepted(), 1u) << "checked and counted all the same";
  ASSERT_TRUE(gate.arm());
  EXPECT_EQ(gate.update(0.01), MotorMode::Command);
  EXPECT_DOUBLE_EQ(gate.command().q_des[0], 0.7) << "armed: the last valid command";
  gate.disarm();
  EXPECT_EQ(gate.update(0.02), MotorMode::Damping)
      << "disarmed after driving: damping, not a jump back to initial";
  EXPECT_TRUE(gate.disarmed_after_driving());
  gate.reset(valid_command(0.2));
  EXPECT_EQ(gate.update(0.0), MotorMode::Command) << "a reset holds its spawn pose again";
  EXPECT_DOUBLE_EQ(gate.command().q_des[0], 0.2);
  ASSERT_TRUE(gate.arm());
  gate.set_estop(true);
  EXPECT_FALSE(gate.armed()) << "an e-stop disarms";
}

TEST(CommandGate, RejectedCommandAfterAClearDoesNotReleaseTheDamping) {
  CommandGate gate(limits(), 0.1, JointCommand::zero(kNumJoints));
  ASSERT_TRUE(gate.arm());
  gate.set_estop(true);
  gate.set_estop(false);
  ASSERT_TRUE(gate.clear_estop());
  JointCommand bad = valid_command();
  bad.kp[3] = -1.0;
  ASSERT_TRUE(gate.offer(bad, 0.0).has_value());
  EXPECT_EQ(gate.update(0.0), MotorMode::Damping);
}

TEST(CommandGate, ResetReturnsToTheInitialCommand) {
  CommandGate gate(limits(), 0.1, JointCommand::zero(kNumJoints));
  ASSERT_TRUE(gate.arm());
  ASSERT_FALSE(gate.offer(valid_command(0.4), 0.0).has_value());
  gate.reset(valid_command(0.2));
  EXPECT_FALSE(gate.received_any());
  EXPECT_DOUBLE_EQ(gate.command().q_des[0], 0.2);
  EXPECT_EQ(gate.update(100.0), MotorMode::Command);
  JointCommand bad = valid_command();
  bad.kp[0] = -1.0;
  EXPECT_THROW(gate.reset(bad), Error);
  EXPECT_THROW(CommandGate(limits(), 0.0, JointCommand::zero(kNumJoints)), Error);
}

TEST(CommandGate, WorldAppliesOnlyWhatPassed) {
  // End to end with the drives: after a NaN command the torques are still those of the last
  // valid command; after the timeout they are the damping torques.
  const model::Robot& r = test::robot("mini_cheetah");
  World world(r, motion::Terrain::none(), test::ideal_config(Vec3::Zero()));
  const VecX q0 = test::standing_q(r, 1.0);
  world.set_state(q0, VecX::Zero(r.model.nv));
  CommandGate gate(CommandLimits::from_config(world.config().motors, kNumJoints), 0.05,
                   JointCommand::zero(kNumJoints));
  ASSERT_TRUE(gate.arm());
  JointCommand good = valid_command(0.0);
  good.q_des = q0.tail(kNumJoints);
  good.q_des[1] += 0.1;  // 20 N m/rad * 0.1 rad = 2 N m on FR hip
  ASSERT_FALSE(gate.offer(good, world.time()).has_value());
  // Steps once through the gate; returns the joint positions and rates the drives saw.
  const auto step = [&] {
    world.set_motor_mode(gate.update(world.time()));
    world.set_command(gate.command());
    const std::pair<VecX, VecX> before{world.state().q.tail(kNumJoints),
                                       world.state().v.tail(kNumJoints)};
    world.step();
    return before;
  };
  const auto pd = [&](const std::pair<VecX, VecX>& before, int j) {
    return good.kp[j] * (good.q_des[j] - before.first[j]) - good.kd[j] * before.second[j];
  };
  step();
  EXPECT_NEAR(world.state().tau[1], 2.0, 1e-9);
  JointCommand bad = good;
  bad.q_des[1] = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(gate.offer(bad, world.time()).has_value());
  const auto before = step();
  for (int j = 0; j < kNumJoints; ++j)
    EXPECT_NEAR(world.state().tau[j], pd(before, j), 1e-12) << "the last valid command holds";
  for (int n = 0; n < 60; ++n) step();
  EXPECT_EQ(world.state().motor_mode, MotorMode::Damping);
  const auto damped = step();
  for (int j = 0; j < kNumJoints; ++j)
    EXPECT_NEAR(world.state().tau[j], -world.drive_limits().damping_kd[j] * damped.second[j],
                1e-12);
}

}  // namespace
}  // namespace mato::sim
