// control::check_state_bounds against limits written out here by hand: each field is named at
// the first value past its bound and not before, in RobotState's field names.
#include <gtest/gtest.h>

#include <limits>

#include "mato/control/plan.hpp"
#include "mato/control/state_bounds.hpp"
#include "mato/core/error.hpp"
#include "test_support.hpp"

namespace mato::control {
namespace {

model::RobotConfig robot_with_limits() {
  model::RobotConfig robot;
  robot.joint_limits[0] = {
      .lower = -1.0, .upper = 1.0, .velocity = 30.0, .effort = 18.0, .torque_speed = {}};
  robot.joint_limits[1] = {
      .lower = -1.5, .upper = 2.0, .velocity = 30.0, .effort = 18.0, .torque_speed = {}};
  robot.joint_limits[2] = {
      .lower = -2.7, .upper = -0.5, .velocity = 20.0, .effort = 26.0, .torque_speed = {}};
  return robot;
}

RobotState inside() {
  RobotState s;  // the neutral configuration: joints at 0, base at the origin, at rest
  for (int leg = 0; leg < kNumLegs; ++leg)
    s.q[7 + 3 * leg + 2] = -1.0;  // knees inside [-2.7, -0.5]
  return s;
}

TEST(StateBounds, AStateInsideEveryBoundPasses) {
  EXPECT_EQ(check_state_bounds(inside(), robot_with_limits(), StateBounds{}), std::nullopt);
}

TEST(StateBounds, JointPositionsAreNamedBeyondTheLimitPlusTheMargin) {
  const StateBounds b;  // margin 0.5 rad
  RobotState s = inside();
  s.q[7 + 8] = -3.1;  // joint 8, the HR knee: lower limit -2.7, bound -3.2
  EXPECT_EQ(check_state_bounds(s, robot_with_limits(), b), std::nullopt) << "inside the margin";
  s.q[7 + 8] = -3.25;
  EXPECT_EQ(
      check_state_bounds(s, robot_with_limits(), b).value(),
      "RobotState.joints.position[8] = -3.25 is beyond the limits [-2.7, -0.5] by more than 0.5 rad");
  s = inside();
  s.q[7 + 4] = 2.6;  // a hip: upper 2.0 + 0.5
  EXPECT_EQ(
      check_state_bounds(s, robot_with_limits(), b).value(),
      "RobotState.joints.position[4] = 2.6 is beyond the limits [-1.5, 2] by more than 0.5 rad");
}

TEST(StateBounds, VelocitiesAreNamedBeyondTheirBounds) {
  const StateBounds b;  // joints 3 x the limit; base 20 m/s, 100 rad/s
  RobotState s = inside();
  s.v[6 + 2] = -60.0;  // a knee: 3 x 20 = 60 is still inside
  EXPECT_EQ(check_state_bounds(s, robot_with_limits(), b), std::nullopt);
  s.v[6 + 2] = -60.5;
  EXPECT_EQ(check_state_bounds(s, robot_with_limits(), b).value(),
            "RobotState.joints.velocity[2] = -60.5 rad/s is beyond 60 rad/s (3 x the limit 20)");
  s = inside();
  s.v.head<3>() << 12.0, 16.0, 0.0;  // |v| = 20
  EXPECT_EQ(check_state_bounds(s, robot_with_limits(), b), std::nullopt);
  s.v[2] = 1.0;
  EXPECT_EQ(check_state_bounds(s, robot_with_limits(), b).value(),
            "RobotState.base.linear_velocity = 20.025 m/s is beyond 20 m/s");
  s = inside();
  s.v[5] = 150.0;
  EXPECT_EQ(check_state_bounds(s, robot_with_limits(), b).value(),
            "RobotState.base.angular_velocity = 150 rad/s is beyond 100 rad/s");
  s = inside();
  s.q[0] = 2e4;
  EXPECT_EQ(check_state_bounds(s, robot_with_limits(), b).value(),
            "RobotState.base.position is 20000 m from the origin, beyond 10000 m");
}

// A plan's knots are states the robot must be able to be in: mato-mpc refuses a Trajectory
// whose knot is outside the same bounds, naming the knot, and one longer than an hour.
TEST(StateBounds, APlanKnotOutsideTheBoundsIsRefusedByName) {
  const model::Robot& robot = testing::mini_cheetah();
  const motion::Trajectory stand =
      testing::standing_trajectory(robot, testing::standing_configuration(robot), 1.0, 0.1);
  EXPECT_NO_THROW(Plan(stand, robot.config));
  motion::Trajectory bad = stand;
  bad.knots[3].v[6 + 5] = 200.0;  // FL knee: 3 x 29 rad/s = 87
  try {
    Plan plan(bad, robot.config);
    ADD_FAILURE() << "a knot at 200 rad/s was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "Trajectory.knots[3].joints.velocity[5] = 200 rad/s is beyond 87 rad/s"),
              std::string::npos)
        << e.what();
  }
  motion::Trajectory long_plan = stand;
  const double stretch = 2.0 * kMaxPlanDuration / long_plan.knots.back().time;
  for (auto& knot : long_plan.knots) {
    knot.time *= stretch;
    knot.v.setZero();  // a stretched stand is still at rest
  }
  EXPECT_THROW(Plan(long_plan, robot.config), Error);
}

TEST(StateBounds, BoundsMustBeFiniteAndPositive) {
  StateBounds b;
  EXPECT_NO_THROW(validate(b));
  b.max_base_speed = 0.0;
  EXPECT_THROW(validate(b), Error);
  b = StateBounds{};
  b.joint_position_margin = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(validate(b), Error);
}

}  // namespace
}  // namespace mato::control
