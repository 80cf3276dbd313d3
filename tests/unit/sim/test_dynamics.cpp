// ODE's dynamics against mato::model's: one step from rest under given torques, and free fall.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace mato::sim {
namespace {

class Dynamics : public ::testing::TestWithParam<std::string> {};

// A command that applies exactly tau (no PD), inside the effort limits so nothing clamps.
JointCommand torque_command(const VecX& tau) {
  JointCommand c = JointCommand::zero(static_cast<int>(tau.size()));
  c.tau_ff = tau;
  return c;
}

// Worst relative difference between ODE's (qd1 - qd0) / h and mato::model's forward dynamics
// over random configurations and torques, one step from rest with time step h.
double worst_step_error(const model::Robot& r, double h, double joint_cfm, double torque_fraction) {
  SimConfig config = test::ideal_config();
  config.time_step = h;
  config.joint_cfm = joint_cfm;
  model::Model m = r.model;
  m.gravity = config.gravity;
  model::Data data(m);
  std::mt19937 rng(5);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    World world(r, motion::Terrain::none(), config);
    const VecX q = test::random_q(r, rng);
    const VecX v0 = VecX::Zero(m.nv);
    VecX tau = VecX::Zero(kNumJoints);
    for (int j = 0; j < kNumJoints; ++j)
      tau[j] = torque_fraction * m.effort_limit[6 + j] *
               std::uniform_real_distribution<double>(-1, 1)(rng);
    world.set_state(q, v0);
    world.set_command(torque_command(tau));
    world.set_motor_mode(MotorMode::Command);
    world.step();
    EXPECT_LT((world.state().tau - tau).norm(), 1e-12) << "torques were clamped";
    const VecX a_ode = (world.state().v - v0) / h;
    VecX tau_full = VecX::Zero(m.nv);
    tau_full.tail(kNumJoints) = tau;
    const VecX a_model = model::forward_dynamics(m, data, q, v0, tau_full);
    worst = std::max(
        worst, (a_ode - a_model).cwiseAbs().maxCoeff() / (1.0 + a_model.cwiseAbs().maxCoeff()));
  }
  return worst;
}

TEST_P(Dynamics, OneStepFromRestMatchesForwardDynamics) {
  // Torques up to 80 % of the limits give accelerations of thousands of rad/s^2 on the light
  // links. Two terms separate the engines, neither of them dynamics:
  //  * the state is read at the end of the step, where the bodies have already turned by about
  //    h^2 alpha, so the joint axes and the base CoM lever that turn body velocities into qd and
  //    v differ from those at t = 0: a readout term O(h^2 alpha^2);
  //  * ODE's rigid rows yield by joint_cfm * force, an acceleration error joint_cfm * f / h.
  // At the defaults (1 kHz, cfm 1e-10) the agreement is a few 1e-6; with cfm 1e-14 at 10 kHz
  // the cfm term is gone and the readout term is 100 times smaller (1e-10 to 1e-8): what is
  // left converges away with h, so the dynamics themselves are the same.
  const model::Robot& r = test::robot(GetParam());
  const double at_defaults = worst_step_error(r, 1e-3, 1e-10, 0.8);
  const double sharp = worst_step_error(r, 1e-4, 1e-14, 0.8);
  std::printf(
      "[ FD agreement %s ] worst relative error %.3g at the defaults, %.3g at 10 kHz, cfm 1e-14\n",
      GetParam().c_str(), at_defaults, sharp);
  EXPECT_LT(at_defaults, 2e-5);
  EXPECT_LT(sharp, 5e-8);
  EXPECT_LT(sharp, 0.02 * at_defaults) << "the difference does not converge away with h";
}

TEST_P(Dynamics, FreeFallFollowsGravity) {
  // No contact anywhere: the CoM falls as g t^2 / 2 whatever the legs do. Semi-implicit Euler
  // gives exactly z_n = z_0 - g h^2 n (n + 1) / 2, which differs from g t^2 / 2 by g h t / 2.
  const model::Robot& r = test::robot(GetParam());
  const SimConfig config = test::ideal_config();
  World world(r, motion::Terrain::none(), config);
  const VecX q0 = test::standing_q(r, 2.0);
  world.set_state(q0, VecX::Zero(r.model.nv));
  world.set_command(JointCommand::hold(q0.tail(kNumJoints), test::standing_gains(r, false),
                                       test::standing_gains(r, true)));
  world.set_motor_mode(MotorMode::Command);
  const Vec3 c0 = world.center_of_mass();
  const double g = 9.81;
  const double h = config.time_step;
  for (int n = 1; n <= 1000; ++n) {
    world.step();
    const double t = n * h;
    const Vec3 c = world.center_of_mass();
    const double discrete = c0.z() - g * h * h * n * (n + 1) / 2.0;
    ASSERT_NEAR(c.z(), discrete, 1e-9) << "step " << n;
    ASSERT_NEAR(c.z(), c0.z() - g * t * t / 2.0, g * h * t / 2.0 + 1e-9);
    ASSERT_NEAR(c.x(), c0.x(), 1e-9);
    ASSERT_NEAR(c.y(), c0.y(), 1e-9);
  }
  // The IMU of a falling body reads no specific force.
  EXPECT_LT(world.state().imu.linear_acceleration.norm(), 1e-6);
}

TEST_P(Dynamics, GravityChangedMidRunActsFromTheNextStep) {
  // Earth for 100 steps, then a tilted lunar gravity: the CoM velocity gains exactly g h per
  // step in each phase (free bodies, internal joint forces cancel), the IMU still reads zero
  // specific force, and the potential energy uses the new field.
  const model::Robot& r = test::robot(GetParam());
  const SimConfig config = test::ideal_config();
  World world(r, motion::Terrain::none(), config);
  const VecX q0 = test::standing_q(r, 2.0);
  world.set_state(q0, VecX::Zero(r.model.nv));
  world.set_command(JointCommand::hold(q0.tail(kNumJoints), test::standing_gains(r, false),
                                       test::standing_gains(r, true)));
  world.set_motor_mode(MotorMode::Command);
  const double h = config.time_step;
  const double mass = model::total_mass(r.model);
  world.step(100);
  const Vec3 v_earth = world.centroidal_momentum().head<3>() / mass;
  EXPECT_LT((v_earth - 100 * h * Vec3(0, 0, -9.81)).norm(), 1e-9);
  const Vec3 moon(0.3, -0.2, -1.62);
  world.set_gravity(moon);
  EXPECT_EQ(world.gravity(), moon);
  world.step(200);
  const Vec3 v = world.centroidal_momentum().head<3>() / mass;
  EXPECT_LT((v - v_earth - 200 * h * moon).norm(), 1e-9);
  EXPECT_LT(world.state().imu.linear_acceleration.norm(), 1e-6) << "still falling freely";
  EXPECT_NEAR(world.potential_energy(), -mass * moon.dot(world.center_of_mass()), 1e-9);
  EXPECT_THROW(world.set_gravity(Vec3(0, std::nan(""), 0)), Error);
}

TEST_P(Dynamics, ImuReadsGravityAtRest) {
  const model::Robot& r = test::robot(GetParam());
  SimConfig config = test::ideal_config();
  config.fixed_base = true;
  World world(r, motion::Terrain::none(), config);
  VecX q = test::standing_q(r, 1.0);
  q.segment<4>(3) = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitX())).coeffs();
  world.set_state(q, VecX::Zero(r.model.nv));
  world.set_command(JointCommand::hold(q.tail(kNumJoints), test::standing_gains(r, false),
                                       test::standing_gains(r, true)));
  world.set_motor_mode(MotorMode::Command);
  world.step(10);
  const Vec3 expected =
      Quat(q[6], q[3], q[4], q[5]).toRotationMatrix().transpose() * Vec3(0, 0, 9.81);
  EXPECT_LT((world.state().imu.linear_acceleration - expected).norm(), 1e-6);
  EXPECT_LT(world.state().imu.angular_velocity.norm(), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Robots, Dynamics, ::testing::Values("mini_cheetah", "a1"));

}  // namespace
}  // namespace mato::sim
