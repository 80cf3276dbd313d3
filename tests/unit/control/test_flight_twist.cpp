// The controllers on a momentum-rich plan, in closed loop (contact_simulation.hpp): a zero-
// gravity twist, the legs circling so that the body turns with zero angular momentum (the
// reorientation of Fig. 5, built by hand from the model). The robot starts with its joints off
// the plan. With no external force the momentum stays zero, so every joint correction turns
// the body too: a joint tracker (the joint PD, or the convex MPC's Cartesian swing PD, all legs
// being in swing) pays for its corrections with the body's orientation. The full-centroidal
// MPC has the joint accelerations as decision variables and the orientation in its state: when
// its joint PD follows its own prediction (joint_targets: prediction), it trades joint error for
// orientation and keeps the body near the plan (the point of Fig. 8). With the default
// (joint_targets: plan) it tracks the plan as well as the others.
#include <cmath>
#include <iostream>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

#include "contact_simulation.hpp"
#include "mato/control/config.hpp"
#include "mato/control/orientation.hpp"
#include "test_support.hpp"

namespace mato::control {
namespace {

constexpr double kControlDt = 0.002;

model::Robot zero_gravity_robot() {
  model::Robot robot = testing::mini_cheetah();
  robot.model.gravity.setZero();
  return robot;
}

motion::Trajectory twist_plan(const model::Robot& robot, double duration) {
  const ConfigVector q0 = testing::standing_configuration(robot, Vec3::Zero(), 1.0);
  const JointVector stand = q0.tail<kNumJoints>();
  constexpr double w = 2 * std::numbers::pi * 2.0;  // 2 circles per second
  // Each leg circles: abad and hip a quarter period apart (a cone), all legs in phase.
  const auto angle = [](int j, double t, double& q, double& qd) {
    const int kind = j % kJointsPerLeg;
    const double a = kind == 0 ? 0.35 : (kind == 1 ? 0.6 : 0.0);
    const double phase = kind == 0 ? 0.0 : std::numbers::pi / 2;
    q = a * std::sin(w * t + phase);
    qd = a * w * std::cos(w * t + phase);
  };
  testing::JointMotion joints{[stand, angle](double t) {
                                JointVector q = stand;
                                for (int j = 0; j < kNumJoints; ++j) {
                                  double dq, dqd;
                                  angle(j, t, dq, dqd);
                                  q[j] += dq;
                                }
                                return q;
                              },
                              [angle](double t) {
                                JointVector qd;
                                for (int j = 0; j < kNumJoints; ++j) {
                                  double dq;
                                  angle(j, t, dq, qd[j]);
                                }
                                return qd;
                              }};
  return testing::ballistic_trajectory(robot, q0, Vec6::Zero(), joints, duration, 0.01);
}

struct FlightRun {
  double final_orientation_error = 0;  // rad
  double plan_rotation = 0;            // rad, how far the plan turns the body
  double max_joint_error = 0;          // rad
};

// Starts on the plan's first knot with the joints `joint_offset` rad off (and the base twist
// that keeps the momentum zero), and flies the plan.
FlightRun fly(Controller& controller, const model::Robot& robot, const Plan& plan,
              double joint_offset) {
  const motion::TrajectoryKnot& k0 = plan.trajectory().knots.front();
  ConfigVector q = k0.q;
  for (int j = 0; j < kNumJoints; ++j) q[7 + j] += joint_offset;
  VelocityVector v = k0.v;
  model::Data data(robot.model);
  v.head<6>() =
      testing::base_velocity_for_momentum(robot, data, q, Vec6::Zero(), v.tail<kNumJoints>());
  testing::ContactSimulation sim(robot, q, v, {});
  controller.start(plan);
  ControlOutput out;
  ReferencePoint ref;
  FlightRun r;
  const double duration = plan.duration();
  for (double t = 0; t < duration; t += kControlDt) {
    controller.compute(t, sim.state(), out);
    EXPECT_TRUE(out.ok) << out.problem;
    for (int s = 0; s < 4; ++s) sim.step(out.command, kControlDt / 4);
    plan.sample(t + kControlDt, ref);
    r.max_joint_error = std::max(
        r.max_joint_error,
        (sim.q().tail<kNumJoints>() - ref.knot.q.tail<kNumJoints>()).cwiseAbs().maxCoeff());
  }
  plan.sample(duration, ref);
  r.final_orientation_error = rotation_angle_between(
      Quat(sim.q()[6], sim.q()[3], sim.q()[4], sim.q()[5]), ref.knot.orientation());
  r.plan_rotation = rotation_angle_between(ref.knot.orientation(), k0.orientation());
  return r;
}

TEST(FlightTwist, WithItsOwnJointTargetsTheMpcKeepsTheBodyOnThePlan) {
  const model::Robot robot = zero_gravity_robot();
  const Plan plan(twist_plan(robot, 2.0), robot.config);
  ControlConfig config = default_control_config(robot.config);
  config.touchdown.enabled = false;  // no contacts in this plan
  // The MPC's joint decisions only count if the joint PD follows them (with the plan as its
  // target the PD pulls the joints back, whatever the MPC chose), and the orientation must
  // weigh more than the joints: what this test is about.
  config.centroidal_mpc.joint_targets = JointTargets::Prediction;
  config.centroidal_mpc.mpc.orientation_weight.setConstant(2e5);
  std::map<ControllerKind, FlightRun> runs;
  for (ControllerKind kind :
       {ControllerKind::CentroidalMpc, ControllerKind::ConvexMpc, ControllerKind::JointPd}) {
    config.kind = kind;
    std::unique_ptr<Controller> controller = make_controller(robot, config);
    runs[kind] = fly(*controller, robot, plan, 0.15);
    const FlightRun& r = runs[kind];
    std::cout << to_string(kind) << ": the plan turns the body " << r.plan_rotation
              << " rad; final orientation error " << r.final_orientation_error
              << " rad, largest joint deviation " << r.max_joint_error << " rad\n";
  }
  EXPECT_GT(runs[ControllerKind::JointPd].plan_rotation, 0.2);  // a real twist
  for (const auto& [kind, r] : runs) EXPECT_LT(r.max_joint_error, 0.35) << to_string(kind);
  EXPECT_LT(runs[ControllerKind::CentroidalMpc].final_orientation_error,
            0.5 * runs[ControllerKind::JointPd].final_orientation_error);
  EXPECT_LT(runs[ControllerKind::CentroidalMpc].final_orientation_error,
            0.5 * runs[ControllerKind::ConvexMpc].final_orientation_error);
}

TEST(FlightTwist, OnThePlanTheMpcStaysOnIt) {
  const model::Robot robot = zero_gravity_robot();
  const Plan plan(twist_plan(robot, 1.0), robot.config);
  ControlConfig config = default_control_config(robot.config);
  config.touchdown.enabled = false;
  config.kind = ControllerKind::CentroidalMpc;
  std::unique_ptr<Controller> controller = make_controller(robot, config);
  const FlightRun r = fly(*controller, robot, plan, 0.0);
  std::cout << "centroidal_mpc on the plan: final orientation error " << r.final_orientation_error
            << " rad of a " << r.plan_rotation << " rad turn, joints within " << r.max_joint_error
            << " rad\n";
  EXPECT_LT(r.final_orientation_error, 0.02);
  EXPECT_LT(r.max_joint_error, 0.05);
}

}  // namespace
}  // namespace mato::control
