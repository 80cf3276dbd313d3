// The estimator against the ODE simulator's ground truth: the Mini Cheetah standing on flat
// ground under joint PD while the controller squats and sways it; the estimator sees only what
// the gateway would (joint positions, rates and torques, the IMU) at 500 Hz; the feet as
// rolling spheres (LegOdometryConfig::rolling_feet) and as points, with and without the slip
// gate.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "estimation_test_support.hpp"
#include "mato/model/configuration.hpp"
#include "mato/motion/terrain.hpp"
#include "mato/sim/world.hpp"

namespace mato::estimation {
namespace {

struct Errors {
  double rms_v = 0.0, worst_v = 0.0, fastest = 0.0, worst_z = 0.0, worst_angle = 0.0, drift = 0.0;
  double gated_share = 0.0;  // share of foot-samples the slip gate weighed down
};

// The squat-and-sway flight, estimated with the feet as rolling spheres or as points.
Errors squat_and_sway(bool rolling_feet, double slip_gate = 0.0) {
  const model::Robot& robot = test::mini_cheetah();
  sim::World world(robot, motion::Terrain::flat(), sim::SimConfig{});
  VecX q0 = model::neutral(robot.model);
  q0[2] = robot.config.standing_base_height;
  const JointVector stand = test::standing_joints();
  q0.tail<kNumJoints>() = stand;
  world.set_state(q0, VecX::Zero(robot.model.nv));
  VecX kp(kNumJoints), kd(kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) {
    kp[j] = robot.config.kp[static_cast<std::size_t>(j % 3)];
    kd[j] = robot.config.kd[static_cast<std::size_t>(j % 3)];
  }
  world.set_command(sim::JointCommand::hold(stand, kp, kd));
  world.set_motor_mode(sim::MotorMode::Command);
  world.step(500);  // settle

  EstimatorConfig config;
  config.filter.rolling_feet = rolling_feet;
  config.filter.slip_gate = slip_gate;
  StateEstimator estimator(robot, config);
  const int steps_per_update = static_cast<int>(std::lround(0.002 / world.time_step()));
  const double w = 2.0 * std::numbers::pi * 1.5;
  double sum_v2 = 0.0, worst_v = 0.0, fastest = 0.0, worst_z = 0.0, worst_angle = 0.0;
  Vec3 p_start = Vec3::Zero(), drift = Vec3::Zero();
  int samples = 0, gated = 0;
  for (int k = 0; k < 1500; ++k) {  // 3 s
    const double t = k * 0.002;
    // Squat: hip and knee together (+-3 cm of base height); sway: abad side to side.
    JointVector target = stand;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      target[3 * leg + 0] += 0.08 * std::sin(0.7 * w * t);
      target[3 * leg + 1] -= 0.12 * std::sin(w * t);
      target[3 * leg + 2] += 0.24 * std::sin(w * t);
    }
    world.set_command(sim::JointCommand::hold(target, kp, kd));
    world.step(steps_per_update);
    const sim::SimState& s = world.state();
    ImuReading imu;
    imu.orientation = s.imu.orientation;
    imu.angular_velocity = s.imu.angular_velocity;
    imu.linear_acceleration = s.imu.linear_acceleration;
    const BaseEstimate& e =
        estimator.update(s.q.tail<kNumJoints>(), s.v.tail<kNumJoints>(), s.tau, imu, 0.002);
    const Quat truth(s.q[6], s.q[3], s.q[4], s.q[5]);
    if (k == 0) p_start = s.q.head<3>() - e.position;
    if (k < 50) continue;  // the first 0.1 s: the filter converging from its initial guess
    const double ev = (e.linear_velocity - s.v.head<3>()).norm();
    sum_v2 += ev * ev;
    worst_v = std::max(worst_v, ev);
    fastest = std::max(fastest, s.v.head<3>().norm());
    worst_z = std::max(worst_z, std::abs(e.position.z() - s.q[2]));
    worst_angle = std::max(worst_angle, e.orientation.angularDistance(truth));
    drift = (s.q.head<3>() - e.position) - p_start;
    ++samples;
    for (double scale : estimator.filter().slip_scale()) gated += scale > 1.0 ? 1 : 0;
    for (int leg = 0; leg < kNumLegs; ++leg)
      EXPECT_TRUE(e.contact[static_cast<std::size_t>(leg)]) << "t " << t;
  }
  Errors e{std::sqrt(sum_v2 / samples),
           worst_v,
           fastest,
           worst_z,
           worst_angle,
           drift.head<2>().norm(),
           static_cast<double>(gated) / (kNumLegs * samples)};
  std::printf(
      "[ estimator vs sim, %s feet, slip gate %.0f ] base speed up to %.3f m/s; velocity error "
      "rms %.4f max %.4f m/s, height max error %.4f m, xy drift %.4f m, orientation %.1e rad, "
      "gated %.3f of foot-samples\n",
      rolling_feet ? "rolling" : "point", slip_gate, e.fastest, e.rms_v, e.worst_v, e.worst_z,
      e.drift, e.worst_angle, e.gated_share);
  return e;
}

TEST(EstimatorAgainstSimulator, SquattingAndSwayingRobot) {
  const Errors rolling = squat_and_sway(true);
  const Errors point = squat_and_sway(false);
  for (const Errors& e : {rolling, point}) {
    // The sim's IMU is exact and its base starts with yaw 0: the orientation is the truth.
    EXPECT_LT(e.worst_angle, 1e-6);
    EXPECT_GT(e.fastest, 0.2);  // the motion is not trivially slow
    // Feet on the ground assumption: sinking into the soft contact (< 1 mm).
    EXPECT_LT(e.worst_z, 0.005);
    EXPECT_LT(e.drift, 0.02);
  }
  // ODE's sphere feet roll: measured rms 0.0019 / max 0.0057 m/s rolling, 0.019 / 0.027 as
  // points (the shanks' rotation times the foot radius).
  EXPECT_LT(rolling.rms_v, 0.005);
  EXPECT_LT(rolling.worst_v, 0.015);
  EXPECT_LT(point.rms_v, 0.03);
  EXPECT_LT(point.worst_v, 0.1);
  EXPECT_LT(rolling.rms_v, 0.25 * point.rms_v);
}

// Feet that stand still (ODE's rolling spheres, modelled as such) are not slipping: a 3-sigma
// slip gate must leave the estimate as it was, however fast the squat.
TEST(EstimatorAgainstSimulator, SlipGateLeavesStandingFeetAlone) {
  const Errors plain = squat_and_sway(true);
  const Errors gated = squat_and_sway(true, 3.0);
  EXPECT_LT(gated.gated_share, 0.01);
  EXPECT_LT(gated.rms_v, 1.1 * plain.rms_v);
  EXPECT_LT(gated.worst_v, 1.1 * plain.worst_v);
  EXPECT_LT(gated.drift, 0.02);
}

}  // namespace
}  // namespace mato::estimation
