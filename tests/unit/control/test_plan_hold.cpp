// Plan::sample beyond the plan's end holds the last pose at rest; inside it, the knots as they
// are (checked against the knots themselves).
#include <gtest/gtest.h>

#include "mato/control/plan.hpp"
#include "test_support.hpp"

namespace mato::control {
namespace {

// A standing plan whose last knot still moves: joint rates, a base twist and the momentum the
// model gives for them (as a whole-body plan may end).
motion::Trajectory plan_ending_in_motion() {
  const model::Robot& robot = testing::mini_cheetah();
  const ConfigVector q = testing::standing_configuration(robot);
  motion::Trajectory trajectory = testing::standing_trajectory(robot, q, 0.2, 0.01);
  motion::TrajectoryKnot& last = trajectory.knots.back();
  VelocityVector v = VelocityVector::Zero();
  v.segment<3>(3) = Vec3(0.0, 0.0, 0.4);  // turning about z
  for (int j = 0; j < kNumJoints; ++j) v[6 + j] = 0.1 * (j + 1);
  last = testing::make_knot(robot, last.time, q, v, last.forces, last.contacts);
  return trajectory;
}

TEST(PlanHold, InsideThePlanTheKnotsMoveAsPlanned) {
  const motion::Trajectory trajectory = plan_ending_in_motion();
  const Plan plan = testing::make_plan(trajectory);
  const motion::TrajectoryKnot& last = trajectory.knots.back();
  ASSERT_GT(std::abs(last.h[5]), 1e-2);  // the model gives the turning knot momentum
  ReferencePoint ref;
  plan.sample(plan.end_time(), ref);
  EXPECT_TRUE(ref.knot.v.isApprox(last.v, 1e-12));
  EXPECT_TRUE(ref.knot.h.isApprox(last.h, 1e-12));
}

TEST(PlanHold, BeyondTheEndTheLastPoseIsHeldAtRest) {
  const motion::Trajectory trajectory = plan_ending_in_motion();
  const Plan plan = testing::make_plan(trajectory);
  const motion::TrajectoryKnot& last = trajectory.knots.back();
  ReferencePoint ref;
  plan.sample(plan.end_time() + 0.5, ref);
  EXPECT_TRUE(ref.knot.q.isApprox(last.q, 1e-12));
  EXPECT_TRUE(ref.knot.feet.isApprox(last.feet, 1e-12));
  EXPECT_EQ(ref.knot.v.norm(), 0.0);
  EXPECT_EQ(ref.knot.h.norm(), 0.0);
  EXPECT_EQ(ref.joint_acceleration.norm(), 0.0);
  EXPECT_DOUBLE_EQ(ref.plan_time, plan.end_time());
}

TEST(PlanHold, BeforeTheStartTheFirstKnotIsUnchanged) {
  motion::Trajectory trajectory = plan_ending_in_motion();
  // Let the first knot move too: before the start a plan is not held (it has not begun).
  trajectory.knots.front().v = trajectory.knots.back().v;
  trajectory.knots.front().h = trajectory.knots.back().h;
  const Plan plan = testing::make_plan(trajectory);
  ReferencePoint ref;
  plan.sample(plan.start_time() - 0.5, ref);
  EXPECT_TRUE(ref.knot.v.isApprox(trajectory.knots.front().v, 1e-12));
  EXPECT_TRUE(ref.knot.h.isApprox(trajectory.knots.front().h, 1e-12));
}

}  // namespace
}  // namespace mato::control
