// On a state exactly on the reference, the MPC returns the reference forces and joint
// accelerations: for a standing plan, and for plans that are exact solutions of the discrete
// model (10), rolled out here through a general matrix exponential (in stance and in flight).
#include <random>

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "mato/control/centroidal_mpc.hpp"
#include "mato/control/orientation.hpp"
#include "test_support.hpp"

namespace mato::control {
namespace {

using namespace layout;

void expect_reference_inputs(CentroidalMpc& mpc, const Plan& plan, double t, const ConfigVector& q,
                             const VelocityVector& v, double tolerance) {
  ASSERT_EQ(mpc.solve(plan, ReferenceClock::uniform(t), q, v), qp::Status::Solved);
  for (int i = 0; i < mpc.horizon(); ++i) {
    const CentroidalInput& ur = mpc.input_reference()[static_cast<std::size_t>(i)];
    const CentroidalInput u = mpc.solution().segment<kInputSize>(kInputSize * i);
    EXPECT_LT((u - ur).cwiseAbs().maxCoeff(), tolerance)
        << "t " << t << " step " << i << "\nmpc " << u.transpose() << "\nref " << ur.transpose();
  }
}

TEST(MpcOnReference, StandingPlansGiveTheBalancingForces) {
  const model::Robot& robot = testing::mini_cheetah();
  CentroidalMpc mpc(robot.model, robot.foot_frames, CentroidalMpcSettings{});
  for (const Vec3& rpy : {Vec3(0, 0, 0), Vec3(0.1, -0.08, 2.5), Vec3(0, 0, -3.1)}) {
    const ConfigVector q = testing::standing_configuration(robot, rpy);
    const Plan plan = testing::make_plan(testing::standing_trajectory(robot, q, 0.3, 0.01));
    expect_reference_inputs(mpc, plan, 0.05, q, VelocityVector::Zero(), 1e-6);
    // The forces hold the robot: total = -m g, and they are the balancing ones.
    const CentroidalInput u = mpc.first_input();
    double fz = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) fz += u[3 * leg + 2];
    EXPECT_NEAR(fz, -model::total_mass(robot.model) * robot.model.gravity.z(), 1e-5);
    const LegVectors f = testing::balancing_forces(robot, q, {true, true, true, true});
    for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_NEAR(u[3 * leg + 2], f(2, leg), 1e-5);
  }
}

// A plan that is an exact solution of (10) on its own knots (dt = the MPC's step): knot k+1 is
// H~ x_k + G~ u_k with H~, G~ = exp of the model linearized at knot k.
motion::Trajectory rolled_out_plan(bool flight, int knots, double dt) {
  const model::Robot& robot = testing::mini_cheetah();
  model::Data data(robot.model);
  const ContactSet contacts =
      flight ? ContactSet{false, false, false, false} : ContactSet{true, true, true, true};
  ConfigVector q = testing::standing_configuration(robot, Vec3(0.02, -0.03, 0.4));
  const LegVectors f0 = flight ? LegVectors::Zero() : testing::balancing_forces(robot, q, contacts);
  VelocityVector v = VelocityVector::Zero();
  if (flight) v.head<6>() << 0.3, 0.0, 1.0, 0.0, 0.0, 0.5;  // a moving start
  motion::Trajectory traj;
  traj.robot = robot.config.robot;
  traj.motion = flight ? "rolled_out_flight" : "rolled_out_stance";
  CentroidalState x;
  centroidal_state(robot.model, data, q, v, rpy_from_quaternion(Quat(q[6], q[3], q[4], q[5])), x);
  for (int k = 0; k <= knots; ++k) {
    const double t = k * dt;
    // Inputs: forces varying around the balancing ones, joints accelerating smoothly.
    CentroidalInput u = CentroidalInput::Zero();
    LegVectors f = f0;
    if (!flight) {
      for (int leg = 0; leg < kNumLegs; ++leg) {
        f.col(leg) +=
            Vec3(2.0 * std::sin(7 * t + leg), 1.5 * std::cos(5 * t + leg), 3.0 * std::sin(9 * t));
      }
    }
    for (int leg = 0; leg < kNumLegs; ++leg) u.segment<3>(3 * leg) = f.col(leg);
    for (int j = 0; j < kNumJoints; ++j)
      u[kJointAcceleration + j] = 8.0 * std::sin(6 * t + 0.5 * j);
    traj.knots.push_back(testing::make_knot(robot, t, q, v, f, contacts));
    traj.knots.back().h = x.segment<6>(kMomentum);
    if (k == knots) break;
    StepLinearization lin;
    linearize(robot.model, data, q, x.segment<3>(kBaseOrientation), traj.knots.back().feet, lin);
    MatX H, G;
    continuous_dynamics(lin, H, G);
    MatX M = MatX::Zero(kStateSize + kInputSize, kStateSize + kInputSize);
    M.topLeftCorner(kStateSize, kStateSize) = H * dt;
    M.topRightCorner(kStateSize, kInputSize) = G * dt;
    const MatX E = M.exp();
    x = E.topLeftCorner(kStateSize, kStateSize) * x + E.topRightCorner(kStateSize, kInputSize) * u;
    // The configuration and velocities of the next knot, consistent with x.
    q.head<3>() = x.segment<3>(kBasePosition);
    const Quat o = quaternion_from_rpy(x.segment<3>(kBaseOrientation));
    q.segment<4>(3) << o.x(), o.y(), o.z(), o.w();
    q.tail<kNumJoints>() = x.segment<kNumJoints>(kJointPosition);
    v.tail<kNumJoints>() = x.segment<kNumJoints>(kJointVelocity);
    v.head<6>() = testing::base_velocity_for_momentum(robot, data, q, x.segment<6>(kMomentum),
                                                      v.tail<kNumJoints>());
  }
  return traj;
}

TEST(MpcOnReference, ModelConsistentPlansGiveTheirInputs) {
  const model::Robot& robot = testing::mini_cheetah();
  for (bool flight : {false, true}) {
    for (int horizon : {5, 10}) {
      CentroidalMpcSettings s;
      s.horizon = horizon;
      s.time_step = 0.01;
      CentroidalMpc mpc(robot.model, robot.foot_frames, s);
      const Plan plan = testing::make_plan(rolled_out_plan(flight, 30, s.time_step));
      for (int k : {0, 4, 13}) {
        const motion::TrajectoryKnot& knot = plan.trajectory().knots[static_cast<std::size_t>(k)];
        SCOPED_TRACE(::testing::Message()
                     << (flight ? "flight" : "stance") << " N " << horizon << " knot " << k);
        expect_reference_inputs(mpc, plan, knot.time, knot.q, knot.v, 1e-5);
      }
    }
  }
}

}  // namespace
}  // namespace mato::control
