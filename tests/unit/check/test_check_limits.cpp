// Joint checks against limits set by hand, the schedule check, and the report's table.
#include "mato/check/joint_checks.hpp"
#include "test_check_support.hpp"

namespace mato::check::test {
namespace {

TEST(CheckJoints, TorqueAboveEffort) {
  const auto& robot = mini_cheetah();
  motion::Trajectory plan = standing_plan(robot, 11);
  plan.knots[7].tau[2] = -30.0;  // FR_knee, effort 26 N m
  const JointResults r = check_joints(make_check_model(robot, stand_spec(robot, 11)), plan);
  EXPECT_FALSE(r.effort.passed());
  EXPECT_EQ(r.effort.worst, 30.0);
  EXPECT_EQ(r.effort.bound, 26.0);
  EXPECT_EQ(r.effort.where, "FR_knee");
  EXPECT_EQ(r.effort.knot, 7);
  EXPECT_EQ(r.effort.violations, 1);
  // The last knot's torque is a copy, not a control: not judged.
  plan.knots[7].tau[2] = plan.knots[0].tau[2];
  plan.knots[10].tau[2] = -30.0;
  EXPECT_TRUE(check_joints(make_check_model(robot, stand_spec(robot, 11)), plan).effort.passed());
}

TEST(CheckJoints, JointAboveItsSpeed) {
  const auto& robot = mini_cheetah();
  motion::Trajectory plan = standing_plan(robot, 11);
  plan.knots[4].v[6 + 10] = 50.0;  // HL_hip, limit 45 rad/s
  const JointResults r = check_joints(make_check_model(robot, stand_spec(robot, 11)), plan);
  EXPECT_FALSE(r.velocity.passed());
  EXPECT_EQ(r.velocity.worst, 50.0);
  EXPECT_EQ(r.velocity.bound, 45.0);
  EXPECT_EQ(r.velocity.where, "HL_hip");
  // Its torque (a few N m) is under the line at 50 rad/s: 41.6 (1 - 50 / 80) = 15.6 N m.
  EXPECT_TRUE(r.torque_speed.passed());
}

TEST(CheckJoints, TorqueAboveTheTorqueSpeedLineButUnderEffort) {
  const auto& robot = mini_cheetah();
  motion::Trajectory plan = standing_plan(robot, 11);
  plan.knots[2].v[6 + 5] = 40.0;  // FL_knee at 40 rad/s: the line gives 64.7 (1 - 40/51.4)
  plan.knots[2].tau[5] = 20.0;    // under effort 26 N m
  const JointResults r = check_joints(make_check_model(robot, stand_spec(robot, 11)), plan);
  EXPECT_TRUE(r.effort.passed());
  EXPECT_FALSE(r.torque_speed.passed());
  EXPECT_EQ(r.torque_speed.worst, 20.0);
  EXPECT_NEAR(r.torque_speed.bound, 64.7 * (1.0 - 40.0 / 51.4), 1e-12);
  EXPECT_EQ(r.torque_speed.where, "FL_knee");
}

TEST(CheckJoints, A1HasNoTorqueSpeedLine) {
  const auto& robot = a1();
  const JointResults r =
      check_joints(make_check_model(robot, stand_spec(robot, 11)), standing_plan(robot, 11));
  EXPECT_FALSE(r.torque_speed.applies());
  EXPECT_FALSE(r.torque_speed.note.empty());
  EXPECT_TRUE(r.effort.passed());
}

TEST(CheckJoints, PositionOutsideItsLimits) {
  const auto& robot = mini_cheetah();
  motion::Trajectory plan = standing_plan(robot, 11);
  plan.knots[9].q[7 + 3] = -1.5;  // FL_abad, lower -1.4 rad
  const JointResults r = check_joints(make_check_model(robot, stand_spec(robot, 11)), plan);
  EXPECT_FALSE(r.position.passed());
  EXPECT_NEAR(r.position.worst, 0.1, 1e-12);
  EXPECT_EQ(r.position.where, "FL_abad");
  EXPECT_EQ(r.position.knot, 9);
}

TEST(CheckSchedule, FlagsThatDifferFromTheSpec) {
  const auto& robot = mini_cheetah();
  motion::Trajectory plan = standing_plan(robot, 11);
  EXPECT_TRUE(check_schedule(make_check_model(robot, stand_spec(robot, 11)), plan).passed());
  plan.knots[6].contacts[1] = false;
  plan.knots[6].forces.col(1).setZero();
  const CheckResult r = check_schedule(make_check_model(robot, stand_spec(robot, 11)), plan);
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.worst, 1.0);
  EXPECT_EQ(r.knot, 6);
  // And a plan of another length.
  EXPECT_EQ(check_schedule(make_check_model(robot, stand_spec(robot, 13)), standing_plan(robot, 11))
                .worst,
            2.0);
}

TEST(CheckReport, TableAndVerdict) {
  const auto& robot = mini_cheetah();
  motion::Trajectory plan = standing_plan(robot, 11);
  plan.knots[7].tau[2] = -30.0;
  const CheckReport report = check_plan(robot, stand_spec(robot, 11), plan);
  EXPECT_EQ(report.results.size(), static_cast<std::size_t>(kNumCheckKinds));
  const std::string table = format_table(report);
  EXPECT_NE(table.find("joint_effort"), std::string::npos) << table;
  EXPECT_NE(table.find("FR_knee"), std::string::npos) << table;
  EXPECT_NE(table.find("verdict: FAIL"), std::string::npos) << table;
  EXPECT_FALSE(report.passed());
}

TEST(CheckReport, PlanOfAnotherRobotIsRefused) {
  motion::Trajectory plan = standing_plan(mini_cheetah(), 3);
  plan.robot = "a1";
  EXPECT_THROW(check_plan(mini_cheetah(), stand_spec(mini_cheetah(), 3), plan), Error);
  EXPECT_THROW(
      check_plan(mini_cheetah(), stand_spec(mini_cheetah(), 2), standing_plan(mini_cheetah(), 1)),
      Error);
}

}  // namespace
}  // namespace mato::check::test
