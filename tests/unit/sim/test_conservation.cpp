// Conservation laws in ODE's integration: energy of a passive swing, momentum in zero gravity,
// both measured with mato::model's independent algorithms at the states ODE produces.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace mato::sim {
namespace {

class Conservation : public ::testing::TestWithParam<std::string> {};

// The trunk welded to the world, the legs swing under gravity, with
//  * the Mini Cheetah: motors off, a purely passive swing from straight legs, each turned about
//    its abad axis near its hanging equilibrium (+-1.1 rad: the leg's mass sits in the hip motors,
//    0.043 m outboard of and only 0.022 m below the abad axis, so a hanging leg swings far in);
//  * the A1: its knees cannot straighten (calf in [-2.697, -0.916]), so hanging legs rest on a
//    stop, which dissipates; its joints get kd = 0 springs (kp only, a conservative force
//    whose energy kp (q - q_set)^2 / 2 is counted) around its bent standing pose.
struct EnergyDrift {
  double kinetic_peak = 0.0;  // J
  double model = 0.0;         // max |E - E0|, E from mato::model (CRBA, CoM) at ODE's states
  double ode = 0.0;           // the same from ODE's bodies
  double final_model = 0.0;   // E(T) - E0
};

EnergyDrift swing_run(const model::Robot& r, bool springs, double h) {
  SimConfig config = test::ideal_config();
  config.fixed_base = true;
  config.time_step = h;
  World world(r, motion::Terrain::none(), config);
  model::Model m = r.model;
  m.gravity = config.gravity;
  model::Data data(m);

  const VecX q_stand = test::standing_q(r, 1.0);
  const VecX kp = (springs ? 0.2 : 0.0) * test::standing_gains(r, false);
  const JointCommand spring =
      JointCommand::hold(q_stand.tail(kNumJoints), kp, VecX::Zero(kNumJoints));
  VecX q = q_stand;
  if (!springs) {
    q.tail(kNumJoints).setZero();  // legs straight
    for (int leg = 0; leg < kNumLegs; ++leg) q[7 + 3 * leg] = leg % 2 == 0 ? 1.1 : -1.1;
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    q[7 + 3 * leg + 1] += 0.3 * (leg < 2 ? 1.0 : -1.0);  // hips swung fore and aft
    q[7 + 3 * leg + 2] += 0.3;
  }
  world.set_state(q, VecX::Zero(m.nv));
  world.set_command(spring);
  world.set_motor_mode(springs ? MotorMode::Command : MotorMode::Off);

  const auto spring_energy = [&](const VecX& q_now) {
    const VecX dq = q_now.tail(kNumJoints) - spring.q_des;
    return 0.5 * dq.dot(kp.cwiseProduct(dq));
  };
  const auto model_energy = [&](const SimState& s) {
    const double kinetic = 0.5 * s.v.dot(model::crba(m, data, s.q) * s.v);
    const double potential =
        -model::total_mass(m) * m.gravity.dot(model::center_of_mass(m, data, s.q));
    return kinetic + potential + spring_energy(s.q);
  };
  const auto ode_energy = [&]() {
    return world.kinetic_energy() + world.potential_energy() + spring_energy(world.state().q);
  };
  const double e0 = model_energy(world.state());
  const double ode_e0 = ode_energy();
  EnergyDrift out;
  for (int n = 0; n < static_cast<int>(std::lround(3.0 / h)); ++n) {
    world.step();
    const SimState& s = world.state();
    for (int j = 0; j < kNumJoints; ++j) {
      const JointPhysics& stop = world.geometry().joints[static_cast<std::size_t>(j)];
      EXPECT_TRUE(s.q[7 + j] > stop.hard_lower && s.q[7 + j] < stop.hard_upper)
          << "joint " << j << " = " << s.q[7 + j] << " reached a stop (stops dissipate)";
    }
    out.kinetic_peak = std::max(out.kinetic_peak, world.kinetic_energy());
    out.final_model = model_energy(s) - e0;
    out.model = std::max(out.model, std::abs(out.final_model));
    out.ode = std::max(out.ode, std::abs(ode_energy() - ode_e0));
  }
  return out;
}

TEST_P(Conservation, PassiveSwingKeepsItsEnergy) {
  const model::Robot& r = test::robot(GetParam());
  const bool springs = GetParam() == "a1";
  const EnergyDrift at_1khz = swing_run(r, springs, 1e-3);
  const EnergyDrift at_2khz = swing_run(r, springs, 5e-4);
  std::printf(
      "[ energy %s ] 3 s %s swing, peak kinetic %.4g J: max |E - E0| at 1 kHz %.3g J (model), %.3g J "
      "(ODE), E(3 s) - E0 %.3g J; at 2 kHz %.3g J (model)\n",
      GetParam().c_str(), springs ? "spring" : "passive", at_1khz.kinetic_peak, at_1khz.model,
      at_1khz.ode, at_1khz.final_model, at_2khz.model);
  ASSERT_GT(at_1khz.kinetic_peak, 0.01) << "the legs did not swing";
  EXPECT_LT(at_1khz.model, 0.05 * at_1khz.kinetic_peak);
  EXPECT_LT(at_1khz.ode, 0.05 * at_1khz.kinetic_peak);
  EXPECT_LT(at_2khz.model, 0.7 * at_1khz.model) << "the energy error does not shrink with h";
}

// Zero gravity, no terrain, legs driven by PD through sinusoids: internal torques only, so the
// total linear and angular momentum stay at their initial values.
struct MomentumDrift {
  double h0 = 0.0;           // |h(0)|
  double ode = 0.0;          // max |h - h0| from ODE's bodies
  double model = 0.0;        // max |A(q) v - h0| at the (q, v) read back from ODE
  double joint_speed = 0.0;  // max |qd|, to see the legs moved
};

MomentumDrift zero_gravity_run(const model::Robot& r, double h) {
  SimConfig config = test::ideal_config(Vec3::Zero());
  config.time_step = h;
  World world(r, motion::Terrain::none(), config);
  model::Model m = r.model;
  m.gravity = Vec3::Zero();
  model::Data data(m);

  const VecX q0 = test::standing_q(r, 0.5);
  VecX v0 = VecX::Zero(m.nv);
  v0.head<6>() << 0.3, -0.2, 0.1, 0.5, -0.4, 0.8;  // a tumbling, drifting robot
  world.set_state(q0, v0);
  world.set_motor_mode(MotorMode::Command);
  const VecX kp = test::standing_gains(r, false);
  const VecX kd = test::standing_gains(r, true);

  MomentumDrift out;
  const Vec6 h0 = model::centroidal_momentum(m, data, world.state().q, world.state().v);
  out.h0 = h0.norm();
  for (int n = 0; n < static_cast<int>(std::lround(2.0 / h)); ++n) {
    const double t = n * h;
    VecX target = q0.tail(kNumJoints);
    for (int j = 0; j < kNumJoints; ++j)
      target[j] += 0.4 * std::sin(2.0 * M_PI * (1.5 + 0.2 * j) * t);
    world.set_command(JointCommand::hold(target, kp, kd));
    world.step();
    const SimState& s = world.state();
    out.joint_speed = std::max(out.joint_speed, s.v.tail(kNumJoints).cwiseAbs().maxCoeff());
    out.model = std::max(out.model, (model::centroidal_momentum(m, data, s.q, s.v) - h0).norm());
    out.ode = std::max(out.ode, (world.centroidal_momentum() - h0).norm());
  }
  return out;
}

TEST_P(Conservation, ZeroGravityMomentumIsConstantWhileLegsMove) {
  // ODE's own momentum (sum over its bodies) is conserved by its integrator up to the rotation
  // update. mato::model's A(q) v at the state read back through the hinges also sees a second,
  // first-order term: maximal coordinates drift off the joint manifold by about h^2 w^2 r per
  // step and ODE's error reduction pulls them back with velocities the hinge rates do not
  // report. That term halves with h, which the second run shows.
  const model::Robot& r = test::robot(GetParam());
  const MomentumDrift at_1khz = zero_gravity_run(r, 1e-3);
  const MomentumDrift at_2khz = zero_gravity_run(r, 5e-4);
  std::printf(
      "[ momentum %s ] |h0| %.4g, 2 s of leg motion (|qd| up to %.3g rad/s): max |h - h0| at 1 kHz "
      "%.3g (ODE bodies), %.3g (model A(q)v); at 2 kHz %.3g, %.3g\n",
      GetParam().c_str(), at_1khz.h0, at_1khz.joint_speed, at_1khz.ode, at_1khz.model, at_2khz.ode,
      at_2khz.model);
  ASSERT_GT(at_1khz.joint_speed, 2.0) << "the legs did not move";
  EXPECT_LT(at_1khz.ode, 1e-3 * at_1khz.h0);
  EXPECT_LT(at_1khz.model, 5e-3 * at_1khz.h0);
  EXPECT_LT(at_2khz.model, 0.7 * at_1khz.model)
      << "A(q) v does not converge to ODE's momentum with h";
}

INSTANTIATE_TEST_SUITE_P(Robots, Conservation, ::testing::Values("mini_cheetah", "a1"));

}  // namespace
}  // namespace mato::sim
