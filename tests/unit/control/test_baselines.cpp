// The controllers in closed loop on a small rigid-contact simulation (contact_simulation.hpp),
// and the convex MPC's basic behaviour: it holds a stand under gravity with the total vertical
// force m g; the Cartesian swing PD tracks a foot; the joint PD sends the plan.
#include <iostream>

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "contact_simulation.hpp"
#include "mato/control/config.hpp"
#include "mato/control/orientation.hpp"
#include "mato/model/algorithms.hpp"
#include "test_support.hpp"

namespace mato::control {
namespace {

constexpr double kControlDt = 0.002;
constexpr int kSubsteps = 4;

struct StandResult {
  double final_position_error = 0;     // m
  double final_orientation_error = 0;  // rad
  double max_position_error = 0;
  double min_normal_force = 1e9;  // N, over the run
  double min_normal_force_time = 0;
  double final_vertical_force = 0;  // N, sum over the feet at the end
  double final_speed = 0;           // m/s, base
};

// Runs `controller` on a standing plan from a pushed start for `duration` s.
StandResult run_stand(Controller& controller, const model::Robot& robot, double duration,
                      const VelocityVector& push) {
  const ConfigVector q0 = testing::standing_configuration(robot);
  const Plan plan =
      testing::make_plan(testing::standing_trajectory(robot, q0, duration + 0.5, 0.01));
  testing::ContactSimulation sim(robot, q0, push, {true, true, true, true});
  controller.start(plan);
  ControlOutput out;
  StandResult r;
  for (double t = 0; t < duration; t += kControlDt) {
    controller.compute(t, sim.state(), out);
    EXPECT_TRUE(out.ok) << out.problem << " at " << t;
    EXPECT_TRUE(out.command.all_finite());
    for (int s = 0; s < kSubsteps; ++s) {
      sim.step(out.command, kControlDt / kSubsteps);
      // The first 20 ms are the transient of the artificial pushed start (bilateral contacts
      // give whatever force the push needs there).
      if (t > 0.02 && sim.contact_forces().row(2).minCoeff() < r.min_normal_force) {
        r.min_normal_force = sim.contact_forces().row(2).minCoeff();
        r.min_normal_force_time = t;
      }
    }
    r.max_position_error =
        std::max(r.max_position_error, (sim.q().head<3>() - q0.head<3>()).norm());
  }
  r.final_position_error = (sim.q().head<3>() - q0.head<3>()).norm();
  r.final_orientation_error = rotation_angle_between(
      Quat(sim.q()[6], sim.q()[3], sim.q()[4], sim.q()[5]), Quat::Identity());
  r.final_vertical_force = sim.contact_forces().row(2).sum();
  r.final_speed = sim.v().head<3>().norm();
  return r;
}

// A push of the base with the feet kept still (the joint rates that cancel the feet's motion),
// so that the start is consistent with the contacts.
VelocityVector push(const model::Robot& robot, const ConfigVector& q) {
  VelocityVector v = VelocityVector::Zero();
  v.head<6>() << 0.05, -0.04, 0.03, 0.15, -0.1, 0.15;
  model::Data data(robot.model);
  model::forward_kinematics(robot.model, data, q);
  MatX J(3, robot.model.nv);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    model::frame_point_jacobian(robot.model, data, robot.foot_frames[static_cast<std::size_t>(leg)],
                                J);
    const Mat3 Jleg = J.block<3, 3>(0, 6 + 3 * leg);
    v.segment<3>(6 + 3 * leg) = Jleg.lu().solve(-J.leftCols<6>() * v.head<6>());
  }
  return v;
}

void report(const char* name, const StandResult& r) {
  std::cout << name << ": final error " << 1e3 * r.final_position_error << " mm, "
            << r.final_orientation_error << " rad; worst " << 1e3 * r.max_position_error
            << " mm; min foot normal force " << r.min_normal_force << " N at "
            << r.min_normal_force_time << " s; final total vertical force "
            << r.final_vertical_force << " N\n";
}

TEST(Baselines, ConvexMpcBalancesGravityOnAStandingState) {
  // With a negligible regularization every step's forces carry exactly the controller's
  // weight m g, with zero moment about the CoM (the SRB at the robot's CoM).
  const model::Robot& robot = testing::mini_cheetah();
  const ConfigVector q = testing::standing_configuration(robot);
  const Plan plan = testing::make_plan(testing::standing_trajectory(robot, q, 1.0, 0.01));
  for (double mass : {9.0, model::total_mass(robot.model)}) {
    ConvexMpcSettings s;
    s.mass = mass;
    s.alpha = 1e-9;
    ConvexMpc mpc(robot.model, robot.foot_frames, s);
    ASSERT_EQ(mpc.solve(plan, ReferenceClock::uniform(0.1), q, VelocityVector::Zero()),
              qp::Status::Solved);
    ReferencePoint ref;
    plan.sample(0.1, ref);
    // The first step (the one applied); later ones matter less and less to the cost.
    for (int i = 0; i < 2; ++i) {
      Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
      for (int leg = 0; leg < kNumLegs; ++leg) {
        const Vec3 f = mpc.result().x.segment<3>(12 * i + 3 * leg);
        force += f;
        moment += (ref.knot.feet.col(leg) - ref.knot.com).cross(f);
      }
      EXPECT_NEAR(force.z(), -mass * robot.model.gravity.z(), 1e-3 * mass)
          << "mass " << mass << " step " << i;
      EXPECT_LT(force.head<2>().norm(), 1e-3);
      EXPECT_LT(moment.norm(), 3e-3);
    }
  }
  // With the original alpha = 4e-5 the forces shrink along the horizon (the last ones barely
  // move the predicted states), so the first step asks for more than the weight.
  ConvexMpc original(robot.model, robot.foot_frames, ConvexMpcSettings{});
  ASSERT_EQ(original.solve(plan, ReferenceClock::uniform(0.1), q, VelocityVector::Zero()),
            qp::Status::Solved);
  EXPECT_GT(original.first_forces().row(2).sum(), 9.0 * 9.81);
}

TEST(Baselines, ConvexMpcDiscretizationIsTheMatrixExponential) {
  ConvexMpc mpc(testing::mini_cheetah().model, testing::mini_cheetah().foot_frames,
                ConvexMpcSettings{});
  LegVectors lever;
  lever << 0.19, 0.19, -0.19, -0.19, -0.11, 0.11, -0.11, 0.11, -0.27, -0.27, -0.27, -0.27;
  MatX A, B, Ad, Bd;
  mpc.continuous(0.7, lever, A, B);
  mpc.discretize(0.7, lever, Ad, Bd);
  MatX M = MatX::Zero(25, 25);
  M.topLeftCorner(13, 13) = A * 0.026;
  M.topRightCorner(13, 12) = B * 0.026;
  const MatX E = M.exp();
  EXPECT_LT((E.topLeftCorner(13, 13) - Ad).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((E.topRightCorner(13, 12) - Bd).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Baselines, EveryControllerHoldsAPushedStand) {
  const model::Robot& robot = testing::mini_cheetah();
  const double weight = -model::total_mass(robot.model) * robot.model.gravity.z();
  ControlConfig config = default_control_config(robot.config);
  for (ControllerKind kind :
       {ControllerKind::CentroidalMpc, ControllerKind::ConvexMpc, ControllerKind::JointPd}) {
    config.kind = kind;
    std::unique_ptr<Controller> controller = make_controller(robot, config);
    const StandResult r =
        run_stand(*controller, robot, 2.0, push(robot, testing::standing_configuration(robot)));
    report(to_string(kind), r);
    EXPECT_GT(r.min_normal_force, 0.0) << to_string(kind) << " pulled on the ground";
    EXPECT_NEAR(r.final_vertical_force, weight, 0.01 * weight) << to_string(kind);
    EXPECT_LT(r.max_position_error, 0.05) << to_string(kind);
    if (kind == ControllerKind::JointPd) {
      EXPECT_LT(r.final_position_error, 0.02);  // sags under its own weight: no feed-forward
    } else if (kind == ControllerKind::ConvexMpc) {
      // The original's weights leave a steady-state offset (the first forces overshoot the
      // weight because of alpha, see above; x and y weigh little): it settles about 1 cm off.
      EXPECT_LT(r.final_position_error, 0.02);
      EXPECT_LT(r.final_orientation_error, 0.01);
      EXPECT_LT(r.final_speed, 0.01);
    } else {
      EXPECT_LT(r.final_position_error, 0.005) << to_string(kind);
      EXPECT_LT(r.final_orientation_error, 0.01) << to_string(kind);
    }
  }
}

TEST(Baselines, JointPdSendsThePlan) {
  const model::Robot& robot = testing::mini_cheetah();
  const ConfigVector q = testing::standing_configuration(robot);
  motion::Trajectory traj = testing::standing_trajectory(robot, q, 1.0, 0.01);
  for (auto& k : traj.knots) {
    k.q[7 + 2] += 0.3 * k.time;
    k.v[6 + 2] = 0.3;
    k.tau[2] = 1.5;
  }
  const Plan plan = testing::make_plan(traj);
  JointPdSettings s;
  s.gains = {{10, 20, 30}, {1, 2, 3}};
  for (bool ff : {false, true}) {
    s.feedforward = ff;
    JointPdController pd(robot, s, TouchdownSettings{});
    pd.start(plan);
    ControlOutput out;
    RobotState state;
    state.q = q;
    pd.compute(0.5, state, out);
    EXPECT_NEAR(out.command.q_des[2], q[7 + 2] + 0.15, 1e-12);
    EXPECT_NEAR(out.command.qd_des[2], 0.3, 1e-12);
    EXPECT_EQ(out.command.kp[5], 30.0);
    EXPECT_EQ(out.command.kd[3], 1.0);
    EXPECT_EQ(out.command.tau_ff[2], ff ? 1.5 : 0.0);
  }
}

TEST(Baselines, CartesianSwingPdTracksTheFeetInFlight) {
  // Zero gravity, no contacts: the convex MPC controller has every leg in swing, so only its
  // Cartesian PD acts; the plan's legs move while the body floats.
  model::Robot robot = testing::mini_cheetah();
  robot.model.gravity.setZero();
  const ConfigVector q0 = testing::standing_configuration(robot, Vec3::Zero(), 0.5);
  const JointVector stand = q0.tail<kNumJoints>();
  testing::JointMotion joints{[stand](double t) {
                                JointVector q = stand;
                                for (int j = 0; j < kNumJoints; ++j)
                                  q[j] += 0.2 * std::sin(3 * t + j);
                                return q;
                              },
                              [](double t) {
                                JointVector qd;
                                for (int j = 0; j < kNumJoints; ++j)
                                  qd[j] = 0.6 * std::cos(3 * t + j);
                                return qd;
                              }};
  const Plan plan(testing::ballistic_trajectory(robot, q0, Vec6::Zero(), joints, 1.5, 0.01),
                  robot.config);
  ConvexMpcControllerSettings s;
  ConvexMpcController controller(robot, s, TouchdownSettings{});
  ConfigVector q = plan.trajectory().knots.front().q;
  q.tail<kNumJoints>().array() += 0.1;  // start with every joint off by 0.1 rad
  VelocityVector v = plan.trajectory().knots.front().v;
  testing::ContactSimulation sim(robot, q, v, {});
  controller.start(plan);
  LegKinematics kin(robot.model, robot.foot_frames), kin_ref(robot.model, robot.foot_frames);
  ControlOutput out;
  ReferencePoint ref;
  double initial = 0, final = 0;
  for (double t = 0; t < 1.0; t += kControlDt) {
    controller.compute(t, sim.state(), out);
    ASSERT_TRUE(out.ok) << out.problem;
    // Foot error relative to the base, in the base frame.
    plan.sample(t, ref);
    kin.update(sim.q());
    kin_ref.update(ref.knot.q);
    double err = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      Vec3 p, vv, pr, vr;
      foot_in_base(kin, leg, sim.v().tail<kNumJoints>(), p, vv);
      foot_in_base(kin_ref, leg, ref.knot.v.tail<kNumJoints>(), pr, vr);
      err = std::max(err, (p - pr).norm());
    }
    if (t == 0) initial = err;
    if (t > 0.8) final = std::max(final, err);
    for (int k = 0; k < kSubsteps; ++k) sim.step(out.command, kControlDt / kSubsteps);
  }
  std::cout << "swing PD: foot error " << 1e3 * initial << " mm at the start, at most "
            << 1e3 * final << " mm after 0.8 s\n";
  EXPECT_GT(initial, 0.02);
  EXPECT_LT(final, 0.3 * initial);
}

}  // namespace
}  // namespace mato::control
