// Perturbed flights (issue 22): one instance per seed, and each knob changes what it should in
// the ODE world, measured by physics (foot forces, momentum, sliding, resting height), not read
// back from the perturbation code's own numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mato/model/algorithms.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/sim/disturbances.hpp"
#include "mato/sim/perturbation.hpp"
#include "mato/sim/sensor_noise.hpp"
#include "mato/sim/spawn.hpp"
#include "mato/sim/world.hpp"
#include "test_support.hpp"

namespace mato::sim {
namespace {

const std::string kDeploy = MATO_DEPLOY_DIR;

PerturbationRanges nominal_ranges() {
  return load_perturbation_ranges(kDeploy + "/perturbations/nominal.yaml");
}

PerturbationRanges ranges_of(const std::string& yaml) {
  return parse_perturbation_ranges(YamlNode::load_string(yaml, "test"));
}

JointCommand stand_command(const model::Robot& r, const VecX& joints) {
  return JointCommand::hold(joints, test::standing_gains(r, false), test::standing_gains(r, true));
}

// Stands `robot` on flat ground at `ground` for 1.5 s under the YAML PD; returns the world.
struct Stood {
  double base_height = 0.0;   // mean over the last 0.2 s
  double foot_force_z = 0.0;  // mean total vertical foot force over the last 0.2 s, N
};
Stood stand(const model::Robot& robot, double ground, const SimConfig& config = {}) {
  World world(robot, motion::Terrain::flat(ground), config);
  VecX q = test::standing_q(robot, robot.config.standing_base_height + ground);
  world.set_state(q, VecX::Zero(robot.model.nv));
  world.set_command(stand_command(robot, q.tail(kNumJoints)));
  world.set_motor_mode(MotorMode::Command);
  world.step(1300);
  Stood out;
  for (int k = 0; k < 200; ++k) {
    world.step();
    out.base_height += world.state().q[2] / 200.0;
    out.foot_force_z += world.state().foot_force.row(2).sum() / 200.0;
  }
  return out;
}

TEST(Perturbation, SameSeedSameInstanceOtherSeedOther) {
  const model::Robot& r = test::robot("mini_cheetah");
  const PerturbationRanges ranges = nominal_ranges();
  const Perturbation a = draw_perturbation(ranges, 42, r.model);
  const Perturbation b = draw_perturbation(ranges, 42, r.model);
  const Perturbation c = draw_perturbation(ranges, 43, r.model);
  EXPECT_EQ(to_json(a), to_json(b));
  EXPECT_NE(to_json(a), to_json(c));
  std::printf("[ perturbation ] seed 42: %s\n", to_json(a).c_str());
  // Inside the file's ranges.
  EXPECT_LE(std::abs(a.total_mass_scale - 1.0), 0.10);
  EXPECT_GE(a.friction, 0.5);
  EXPECT_LE(a.friction, 1.0);
  EXPECT_LE(std::abs(a.ground_height), 0.01);
  EXPECT_LE(a.latency, 0.004);
  for (const Vec3& d : a.com_offset) EXPECT_LE(d.cwiseAbs().maxCoeff(), 0.01);
}

TEST(Perturbation, RangesFileErrorsNameTheField) {
  EXPECT_THROW(ranges_of("friction: {min: 0.9, max: 0.5}"), Error);
  EXPECT_THROW(ranges_of("total_mas: 0.1"), Error);
  EXPECT_THROW(ranges_of("link_mass: -0.1"), Error);
  try {
    ranges_of("latency: {min: 0.0, max: 0.5}");
    FAIL() << "a 0.5 s latency was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("latency"), std::string::npos) << e.what();
  }
}

// The feet of the perturbed robot carry its weight: total mass = the drawn scale x the nominal
// mass (the nominal from the URDF through mato::model, the weight from ODE's contact forces).
TEST(Perturbation, FeetCarryThePerturbedTotalMass) {
  const model::Robot& r = test::robot("mini_cheetah");
  const Perturbation p =
      draw_perturbation(ranges_of("total_mass: 0.1\nlink_mass: 0.1\nlink_inertia: 0.2\n"
                                  "com_offset: 0.01\narmature: 0.2\n"),
                        5, r.model);
  const double nominal = model::total_mass(r.model);
  const Stood s = stand(perturbed_robot(r, p), 0.0);
  const double measured = s.foot_force_z / 9.81;
  std::printf(
      "[ perturbation ] total mass: nominal %.4f kg, drawn scale %.4f, feet carry %.4f kg\n",
      nominal, p.total_mass_scale, measured);
  EXPECT_GT(std::abs(p.total_mass_scale - 1.0), 0.01) << "seed 5 should change the mass noticeably";
  EXPECT_NEAR(measured, p.total_mass_scale * nominal, 0.005 * nominal);
}

// The drawn friction is ODE's: on a 15 deg ramp (tan = 0.27) a drawn 0.2 slides, a drawn 0.9 holds.
TEST(Perturbation, DrawnFrictionDecidesWhetherTheRobotSlides) {
  const model::Robot& r = test::robot("mini_cheetah");
  motion::Terrain terrain = motion::Terrain::none();
  motion::TerrainIncline ramp;
  ramp.area = {-5.0, 5.0, -1.0, 1.0};
  ramp.angle = 15.0 * M_PI / 180.0;
  terrain.inclines.push_back(ramp);
  double speed[2] = {0.0, 0.0};
  const char* files[2] = {"friction: {min: 0.2, max: 0.2}", "friction: {min: 0.9, max: 0.9}"};
  for (int k = 0; k < 2; ++k) {
    SimConfig config;
    config.contact.friction = 0.55;  // "the plan's"
    apply_perturbation(draw_perturbation(ranges_of(files[k]), 1, r.model), config);
    World world(r, terrain, config);
    VecX q = test::standing_q(r, r.config.standing_base_height + 0.02);
    q.segment<4>(3) = motion::quaternion_from_rpy(Vec3(0, -ramp.angle, 0)).coeffs();
    world.set_state(q, VecX::Zero(r.model.nv));
    world.set_command(stand_command(r, q.tail(kNumJoints)));
    world.set_motor_mode(MotorMode::Command);
    world.step(1000);
    speed[k] = world.state().v.x();
  }
  std::printf(
      "[ perturbation ] 15 deg ramp after 1 s: v_x %.3f m/s with friction 0.2, %.4f m/s with 0.9\n",
      speed[0], speed[1]);
  EXPECT_LT(speed[0], -0.3);
  EXPECT_GT(speed[1], -0.01);
}

// The ground moves with the drawn height: the robot rests that much higher (or lower), and the
// shifted spec spawns it on the moved ground.
TEST(Perturbation, GroundHeightMovesTheRestingBase) {
  const model::Robot& r = test::robot("mini_cheetah");
  const Perturbation p = draw_perturbation(ranges_of("ground_height: 0.01"), 3, r.model);
  ASSERT_GT(std::abs(p.ground_height), 0.002);
  const motion::MotionSpec spec =
      motion::load_motion_spec(kDeploy + "/motions/twisting_jump.yaml", kDeploy + "/robots");
  const motion::MotionSpec moved = shifted_ground(spec, p.ground_height);
  const Stood nominal = stand(r, 0.0);
  const Stood shifted = stand(r, moved.terrain.height(0.0, 0.0));
  std::printf("[ perturbation ] ground %+.4f m: base rests at %.5f m vs %.5f m nominal\n",
              p.ground_height, shifted.base_height, nominal.base_height);
  EXPECT_NEAR(shifted.base_height - nominal.base_height, p.ground_height, 1e-4);
  // The spawn on the moved spec starts with its feet on the moved ground.
  const SpawnState spawn = spawn_state(r, moved);
  World world(r, moved.terrain, SimConfig{});
  world.set_state(spawn.q, spawn.v);
  world.set_command(stand_command(r, spawn.q.tail(kNumJoints)));
  world.set_motor_mode(MotorMode::Command);
  world.step(5);
  for (int leg = 0; leg < kNumLegs; ++leg)
    EXPECT_TRUE(world.state().foot_contact[leg]) << "leg " << leg;
  EXPECT_NEAR(spawn.q[2] - spawn_state(r, spec).q[2], p.ground_height, 1e-12);
}

// The push is the impulse: in zero gravity the robot's linear momentum changes by exactly it,
// in the step that starts at the drawn time, and never again.
TEST(Perturbation, PushChangesTheMomentumByTheImpulseOnce) {
  const model::Robot& r = test::robot("mini_cheetah");
  const Perturbation p = draw_perturbation(
      ranges_of("push: {impulse: {min: 1.5, max: 1.5}, time: {min: 0.05, max: 0.05}}"), 9, r.model);
  World world(r, motion::Terrain::none(), test::ideal_config(Vec3::Zero()));
  const VecX q = test::standing_q(r, 1.0);
  world.set_state(q, VecX::Zero(r.model.nv));
  world.set_command(stand_command(r, q.tail(kNumJoints)));
  world.set_motor_mode(MotorMode::Command);
  Disturbances disturbances(p, r.config, world.time_step(), 0.002);
  std::vector<Vec3> momentum;
  for (int k = 0; k < 100; ++k) {
    world.set_command(disturbances.before_step(world, stand_command(r, q.tail(kNumJoints))));
    world.step();
    momentum.push_back(world.centroidal_momentum().head<3>());
  }
  // Step k starts at k ms; the push is in the step starting at 50 ms (index 50).
  EXPECT_LT(momentum[49].norm(), 1e-9);
  EXPECT_NEAR((momentum[50] - p.push_impulse).norm(), 0.0, 1e-9 * p.push_impulse.norm() + 1e-9);
  EXPECT_NEAR((momentum[99] - p.push_impulse).norm(), 0.0, 1e-8);
  EXPECT_NEAR(p.push_impulse.norm(), 1.5, 1e-12);
  EXPECT_NEAR(p.push_impulse.z(), 0.0, 1e-15);
  std::printf("[ perturbation ] push (%.3f, %.3f, 0) N s: momentum after (%.6f, %.6f, %.2g)\n",
              p.push_impulse.x(), p.push_impulse.y(), momentum[50].x(), momentum[50].y(),
              momentum[50].z());
}

// A command reaches the drives round(latency / h) steps late: a feed-forward step shows in the
// applied torque that many steps after it was given.
TEST(Perturbation, LatencyDelaysTheCommandByWholeSteps) {
  const model::Robot& r = test::robot("mini_cheetah");
  for (const double latency : {0.0, 0.003}) {
    Perturbation p = nominal_perturbation(r.model);
    p.latency = latency;
    World world(r, motion::Terrain::none(), test::ideal_config(Vec3::Zero()));
    world.set_state(test::standing_q(r, 1.0), VecX::Zero(r.model.nv));
    world.set_motor_mode(MotorMode::Command);
    Disturbances d(p, r.config, world.time_step(), 0.002);
    JointCommand command = JointCommand::zero(kNumJoints);
    int first = -1;
    for (int k = 0; k < 10; ++k) {
      if (k == 2) command.tau_ff.setConstant(0.5);
      world.set_command(d.before_step(world, command));
      world.step();
      if (first < 0 && world.state().tau[0] > 0.25) first = k;
    }
    EXPECT_EQ(first, 2 + static_cast<int>(std::lround(latency / world.time_step())))
        << "latency " << latency;
  }
}

// Sensor noise at the datasheet levels: the gyro's mean over many samples is its bias, its
// spread the noise density at the sample rate; encoder angles are quantised and offset.
TEST(Perturbation, SensorNoiseHasTheDatasheetStatistics) {
  const model::Robot& r = test::robot("mini_cheetah");
  ASSERT_TRUE(r.config.sensors.has_value());
  const model::SensorConfig& c = *r.config.sensors;
  SensorNoise noise(r.config, 1.0, 0.002, 77);
  SimState truth;
  truth.q = test::standing_q(r, 0.3);
  truth.v = VecX::Zero(r.model.nv);
  const int n = 20000;
  Vec3 sum = Vec3::Zero(), sq = Vec3::Zero();
  for (int k = 0; k < n; ++k) {
    const Vec3 w = noise.measure(truth).imu.angular_velocity;
    sum += w;
    sq += w.cwiseProduct(w);
  }
  const Vec3 mean = sum / n;
  const double sigma = c.imu.gyro_noise_density * std::sqrt(500.0);
  for (int a = 0; a < 3; ++a) {
    const double sd = std::sqrt(sq[a] / n - mean[a] * mean[a]);
    EXPECT_NEAR(mean[a], noise.gyro_bias()[a], 4.0 * sigma / std::sqrt(n));
    EXPECT_NEAR(sd, sigma, 0.03 * sigma);
  }
  const SimState& m = noise.measure(truth);
  const int first = static_cast<int>(truth.q.size()) - kNumJoints;
  for (int j = 0; j < kNumJoints; ++j) {
    const double step = c.encoders.resolution[static_cast<std::size_t>(j % 3)];
    const double counts = m.q[first + j] / step;
    EXPECT_NEAR(counts, std::round(counts), 1e-6);
    EXPECT_NEAR(m.q[first + j] - truth.q[first + j], noise.encoder_offset()[j], 0.5 * step + 1e-12);
  }
  EXPECT_EQ(m.q.head<7>(), truth.q.head<7>()) << "the base is ground truth";
  // Sensor noise for a robot without datasheet levels is an error, not silence.
  EXPECT_THROW(SensorNoise(test::robot("a1").config, 1.0, 0.002, 1), Error);
}

}  // namespace
}  // namespace mato::sim
