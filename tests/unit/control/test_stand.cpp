// The stand after a plan (stand.hpp): the reference made from the plan's end and the measured
// state, and the supervisor balancing the robot on the MPC after a plan with no timer (closed
// loop on the contact simulation: it stands, at rest, long after the plan).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "contact_simulation.hpp"
#include "mato/control/config.hpp"
#include "mato/control/controllers.hpp"
#include "mato/control/leg_kinematics.hpp"
#include "mato/control/stand.hpp"
#include "mato/control/supervisor.hpp"
#include "mato/model/center_of_mass.hpp"
#include "test_support.hpp"

namespace mato::control {
namespace {

using ::testing::HasSubstr;

TEST(Stand, FeetWhereTheyAreCoMOverTheirMiddleWeightSharedWithoutMoment) {
  const model::Robot& robot = testing::mini_cheetah();
  const ConfigVector planned = testing::standing_configuration(robot, Vec3(0.0, 0.0, 3.0));
  const Plan plan = testing::make_plan(testing::standing_trajectory(robot, planned, 0.2, 0.01));
  // The robot landed 4 cm off in x, 2 cm in y, turned 0.05 rad short and lower, with the
  // right front leg's hip bent more (its foot elsewhere).
  ConfigVector q = testing::standing_configuration(robot, Vec3(0.02, -0.01, 2.95), 0.26);
  q[0] += 0.04, q[1] += 0.02;
  q[7 + 1] += 0.15;
  LegKinematics kin(robot.model, robot.foot_frames);
  kin.update(q);
  const motion::TrajectoryKnot& last = plan.trajectory().knots.back();

  StandReferenceMaker maker(robot.model, robot.foot_frames);
  ReferencePoint stand;
  const double residual = maker.make(plan, q, stand);
  EXPECT_LT(residual, 1e-6);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_TRUE(stand.knot.contacts[static_cast<std::size_t>(leg)]) << leg;
    EXPECT_NEAR(stand.knot.feet(0, leg), kin.foot(leg).x(), 1e-6) << leg;
    EXPECT_NEAR(stand.knot.feet(1, leg), kin.foot(leg).y(), 1e-6) << leg;
    EXPECT_NEAR(stand.knot.feet(2, leg), last.feet(2, leg), 1e-6) << leg;  // on the ground
  }
  // The base: the orientation it landed with, the plan's height; in xy where the CoM is over
  // the middle of the support polygon.
  EXPECT_TRUE(stand.knot.orientation().isApprox(Quat(q[6], q[3], q[4], q[5]), 1e-12));
  EXPECT_NEAR(stand.knot.q[2], last.q[2], 1e-6);
  const Vec2 centre = support_centroid(stand.knot.feet, stand.knot.contacts);
  EXPECT_LT((stand.knot.com.head<2>() - centre).norm(), 1e-4);
  EXPECT_NEAR(stand.rpy.z(), 2.95, 1e-9);  // unwrapped as the plan's
  // At rest.
  EXPECT_EQ(stand.knot.v.norm(), 0.0);
  EXPECT_EQ(stand.knot.h.norm(), 0.0);
  EXPECT_EQ(stand.joint_acceleration.norm(), 0.0);
  // The weight on the feet, no moment about the CoM.
  model::Data data(robot.model);
  const Vec3 com = model::center_of_mass(robot.model, data, stand.knot.q);
  EXPECT_TRUE(stand.knot.com.isApprox(com, 1e-12));
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    force += stand.knot.forces.col(leg);
    moment += (stand.knot.feet.col(leg) - com).cross(Vec3(stand.knot.forces.col(leg)));
    EXPECT_GT(stand.knot.forces(2, leg), 0.0) << leg;
  }
  EXPECT_NEAR(force.z(), -data.mass * robot.model.gravity.z(), 1e-9);
  EXPECT_NEAR(force.head<2>().norm(), 0.0, 1e-12);
  EXPECT_LT(moment.norm(), 1e-9);
}

TEST(Stand, SupportCentroidIsTheHullsAreaCentroid) {
  LegVectors feet;
  // A 0.4 x 0.2 rectangle (in leg order FR, FL, HR, HL): its centre.
  feet << 0.2, 0.2, -0.2, -0.2, -0.1, 0.1, -0.1, 0.1, 0, 0, 0, 0;
  ContactSet all;
  all.fill(true);
  EXPECT_LT(support_centroid(feet, all).norm(), 1e-12);
  // A foot inside the triangle of the other three does not count: the triangle's centroid.
  feet.col(3) << 0.05, 0.0, 0.0;
  feet.col(2) << -0.2, 0.0, 0.0;
  const Vec2 triangle =
      (feet.col(0).head<2>() + feet.col(1).head<2>() + feet.col(2).head<2>()) / 3.0;
  EXPECT_TRUE(support_centroid(feet, all).isApprox(triangle, 1e-12));
  // Two feet: their midpoint.
  ContactSet two{true, false, false, true};
  EXPECT_TRUE(support_centroid(feet, two).isApprox(Vec2(0.125, -0.05), 1e-12));
}

TEST(Stand, WithoutGravityThePlansFinalPoseAroundTheMeasuredCom) {
  model::Robot robot = testing::mini_cheetah();
  robot.model.gravity.setZero();
  ConfigVector planned = testing::standing_configuration(robot, Vec3(0.0, 0.0, 1.4), 0.5);
  motion::Trajectory trajectory = testing::standing_trajectory(robot, planned, 0.2, 0.01);
  for (auto& k : trajectory.knots) k.contacts.fill(false), k.forces.setZero();
  const Plan plan = testing::make_plan(trajectory);
  ConfigVector q = testing::standing_configuration(robot, Vec3(0.0, 0.1, 1.3), 0.45);
  q[7 + 2] -= 0.2;
  StandReferenceMaker maker(robot.model, robot.foot_frames);
  ReferencePoint stand;
  maker.make(plan, q, stand);
  model::Data data(robot.model);
  for (bool c : stand.knot.contacts) EXPECT_FALSE(c);
  EXPECT_EQ(stand.knot.forces.norm(), 0.0);
  EXPECT_TRUE(stand.knot.q.tail<kNumJoints>().isApprox(planned.tail<kNumJoints>(), 1e-12));
  EXPECT_TRUE(stand.knot.orientation().isApprox(trajectory.knots.back().orientation(), 1e-12));
  const Vec3 com_now = model::center_of_mass(robot.model, data, q);
  EXPECT_LT((model::center_of_mass(robot.model, data, stand.knot.q) - com_now).norm(), 1e-9);
}

// Closed loop: a 0.3 s standing plan at a pose 3 cm lower than the robot's stand, then 8 s
// more. The supervisor stands on the MPC after the plan (no timer ends it): the robot is still
// balanced, at rest, at the plan's height, and the commands are still the MPC's.
class StandAfterPlan : public ::testing::TestWithParam<double> {};

TEST_P(StandAfterPlan, TheMpcKeepsTheRobotStandingWithNoTimer) {
  const double yaw = GetParam();
  const model::Robot& robot = testing::mini_cheetah();
  ControlConfig config = default_control_config(robot.config);
  config.supervisor.ramp_time = 0.2;
  config.supervisor.settle_time = 0.1;
  Supervisor supervisor(robot, make_controller(robot, config), config.supervisor);
  const double height = robot.config.standing_base_height - 0.03;
  const ConfigVector start = testing::standing_configuration(robot, Vec3(0.0, 0.0, yaw), height);
  const Plan plan(testing::standing_trajectory(robot, start, 0.3, 0.01), robot.config, {}, 7);
  ContactSet down;
  down.fill(true);
  testing::ContactSimulation sim(robot, start, VelocityVector::Zero(), down);
  supervisor.set_plan(&plan);
  const double dt = 0.002;
  double now = 0.0;
  bool tracked = false;
  for (; now < 9.0; now += dt) {
    const RobotState state = sim.state();
    const JointCommand& command = supervisor.update(now, &state, 0.0);
    tracked = tracked || supervisor.status().mode == Mode::Tracking;
    for (int k = 0; k < 2; ++k) sim.step(command, dt / 2);
  }
  ASSERT_TRUE(tracked);
  EXPECT_EQ(supervisor.status().mode, Mode::Standing);
  EXPECT_THAT(std::string(supervisor.status().message()),
              HasSubstr("plan 7 finished; standing on centroidal_mpc"));
  EXPECT_EQ(supervisor.active(), nullptr);
  EXPECT_EQ(supervisor.status().plan_id, 0u);
  const auto& mpc = dynamic_cast<const CentroidalMpcController&>(supervisor.controller());
  EXPECT_TRUE(mpc.standing());
  EXPECT_TRUE(supervisor.status().solved || supervisor.status().solve_time > 0.0);
  // The MPC's forces carry the robot (stance gains, feed-forward torques), not the stand PD.
  EXPECT_LT(supervisor.command().kp.maxCoeff(), robot.config.kp[0]);
  EXPECT_GT(supervisor.command().tau_ff.cwiseAbs().maxCoeff(), 1.0);
  EXPECT_NEAR(sim.q()[2], height, 0.01);
  EXPECT_LT(sim.v().head<6>().norm(), 0.02);
  EXPECT_GT(Quat(sim.q()[6], sim.q()[3], sim.q()[4], sim.q()[5]).toRotationMatrix()(2, 2), 0.999);

  // A new plan: the joint PD ramps to its first pose and it runs.
  const Plan next(testing::standing_trajectory(robot, sim.q(), 0.3, 0.01), robot.config, {}, 8);
  supervisor.set_plan(&next);
  for (double end = now + 1.0; now < end; now += dt) {
    const RobotState state = sim.state();
    const JointCommand& command = supervisor.update(now, &state, 0.0);
    if (supervisor.status().mode == Mode::Tracking) break;
    for (int k = 0; k < 2; ++k) sim.step(command, dt / 2);
  }
  EXPECT_EQ(supervisor.status().mode, Mode::Tracking) << supervisor.status().message();
  EXPECT_EQ(supervisor.status().plan_id, 8u);
}

// Heading 0, and the twisting jump's landing heading (179.1 deg: yaw near pi, where the Euler
// angles' yaw wraps).
INSTANTIATE_TEST_SUITE_P(Headings, StandAfterPlan, ::testing::Values(0.0, 3.126, -3.126));

}  // namespace
}  // namespace mato::control
