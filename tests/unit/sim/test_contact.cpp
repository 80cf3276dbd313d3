// Contacts with the terrain: a drop onto flat ground under PD, standing on an incline and on a
// box, falling through a gap. Checks are static equilibrium (feet carry the weight), the
// friction cone, the contact springs' physical stiffness, and the terrain's heights.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mato/motion/motion_spec.hpp"
#include "mato/sim/spawn.hpp"
#include "test_support.hpp"

namespace mato::sim {
namespace {

class Contact : public ::testing::TestWithParam<std::string> {};

JointCommand standing_command(const model::Robot& r, const VecX& joints) {
  return JointCommand::hold(joints, test::standing_gains(r, false), test::standing_gains(r, true));
}

double roll_pitch_tilt(const VecX& q) {
  const Quat orientation(q[6], q[3], q[4], q[5]);
  return std::acos(std::clamp((orientation * Vec3::UnitZ()).z(), -1.0, 1.0));
}

TEST_P(Contact, DroppedFromAboveSettlesStandingUnderPd) {
  const model::Robot& r = test::robot(GetParam());
  const SimConfig config;  // defaults: joint friction on, as the real robot
  World world(r, motion::Terrain::flat(), config);
  const double stand = r.config.standing_base_height;
  const VecX q0 = test::standing_q(r, stand + 0.3);
  world.set_state(q0, VecX::Zero(r.model.nv));
  world.set_command(standing_command(r, q0.tail(kNumJoints)));
  world.set_motor_mode(MotorMode::Command);
  double lowest = q0[2];
  double fastest = 0.0;
  for (int n = 0; n < 3000; ++n) {
    world.step();
    const SimState& s = world.state();
    ASSERT_TRUE(s.q.allFinite() && s.v.allFinite()) << "step " << n;
    lowest = std::min(lowest, s.q[2]);
    fastest = std::max(fastest, s.v.head<3>().norm());
  }
  const SimState& s = world.state();
  const double weight = model::total_mass(r.model) * 9.81;
  std::printf(
      "[ drop %s ] from %.2f m: lowest base %.3f m, fastest %.2f m/s, rest at %.4f m (standing %.2f), tilt "
      "%.2g rad, feet carry %.4f of the weight\n",
      GetParam().c_str(), 0.3, lowest, fastest, s.q[2], stand, roll_pitch_tilt(s.q),
      s.foot_force.row(2).sum() / weight);
  EXPECT_GT(lowest, 0.5 * stand) << "the legs collapsed on impact";
  EXPECT_LT(fastest, 3.0) << "faster than the 2.4 m/s of a 0.3 m free fall";
  EXPECT_NEAR(s.q[2], stand, 0.04) << "did not come to rest standing";
  EXPECT_LT(roll_pitch_tilt(s.q), 0.05);
  EXPECT_LT(s.v.norm(), 0.05) << "still moving after 3 s";
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_TRUE(s.foot_contact[leg]) << "leg " << leg;
  EXPECT_FALSE(s.body_contact);
  EXPECT_NEAR(s.foot_force.row(2).sum(), weight, 0.01 * weight);
  EXPECT_LT(s.foot_force.topRows<2>().rowwise().sum().norm(), 0.01 * weight)
      << "net horizontal force at rest";
}

TEST_P(Contact, FootSpringsHaveTheConfiguredStiffness) {
  // At rest each foot sinks by its normal force over the contact stiffness (one contact point
  // per sphere on a plane): the erp/cfm mapping reproduces the physical spring.
  const model::Robot& r = test::robot(GetParam());
  const SimConfig config;
  World world(r, motion::Terrain::flat(), config);
  const VecX q0 = test::standing_q(r, r.config.standing_base_height);
  world.set_state(q0, VecX::Zero(r.model.nv));
  world.set_command(standing_command(r, q0.tail(kNumJoints)));
  world.set_motor_mode(MotorMode::Command);
  world.step(2000);
  model::Data data(r.model);
  model::forward_kinematics(r.model, data, world.state().q);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double foot_z = model::frame_placement(r.model, data, r.foot_frames[leg]).translation.z();
    const double sink = r.config.foot_radius - foot_z;
    const double force = world.state().foot_force(2, leg);
    ASSERT_GT(force, 1.0) << "leg " << leg;
    EXPECT_NEAR(sink, force / config.contact.stiffness,
                2e-3 * force / config.contact.stiffness + 1e-7)
        << "leg " << leg;
  }
}

// A motion spec for spawning: base pose and footholds on a terrain.
motion::MotionSpec spec_on(const motion::Terrain& terrain, const Vec3& base, const Vec3& rpy,
                           const Eigen::Matrix<double, 3, kNumLegs>& feet) {
  motion::MotionSpec spec;
  spec.name = "test";
  spec.terrain = terrain;
  spec.initial.position = base;
  spec.initial.rpy = rpy;
  spec.initial.feet = feet;
  return spec;
}

TEST_P(Contact, StandsOnAnInclineInsideTheFrictionCone) {
  const model::Robot& r = test::robot(GetParam());
  const double angle = 15.0 * M_PI / 180.0;
  motion::Terrain terrain = motion::Terrain::none();
  motion::TerrainIncline ramp;
  ramp.area = {-2.0, 2.0, -1.0, 1.0};
  ramp.angle = angle;
  terrain.inclines.push_back(ramp);
  SimConfig config;
  config.contact.friction = 0.8;
  World world(r, terrain, config);

  // Trunk pitched with the ramp, feet on it under the hips, legs along the ramp normal.
  model::Data data(r.model);
  const VecX stand = test::standing_q(r, r.config.standing_base_height);
  model::forward_kinematics(r.model, data, stand);
  const Vec3 rpy(0.0, -angle, 0.0);
  const Mat3 tilt = motion::quaternion_from_rpy(rpy).toRotationMatrix();
  const Vec3 base = tilt * Vec3(0, 0, r.config.standing_base_height);
  Eigen::Matrix<double, 3, kNumLegs> feet;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 foot = model::frame_placement(r.model, data, r.foot_frames[leg]).translation;
    const Vec3 on_ramp = tilt * Vec3(foot.x(), foot.y(), 0.0);
    feet.col(leg) = Vec3(on_ramp.x(), on_ramp.y(), ramp.height_at(on_ramp.x(), on_ramp.y()));
  }
  const SpawnState spawn = spawn_state(r, spec_on(terrain, base, rpy, feet));
  world.set_state(spawn.q, spawn.v);
  world.set_command(standing_command(r, spawn.q.tail(kNumJoints)));
  world.set_motor_mode(MotorMode::Command);
  world.step(2000);
  const Vec3 settled = world.state().q.head<3>();
  world.step(1000);
  const SimState& s = world.state();
  const double weight = model::total_mass(r.model) * 9.81;
  const Vec3 total = s.foot_force.rowwise().sum();
  const Vec3 n = ramp.normal();
  double worst_ratio = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    ASSERT_TRUE(s.foot_contact[leg]) << "leg " << leg;
    const Vec3 f = s.foot_force.col(leg);
    const double normal = f.dot(n);
    const double tangential = (f - normal * n).norm();
    EXPECT_GT(normal, 0.0);
    worst_ratio = std::max(worst_ratio, tangential / normal);
  }
  std::printf(
      "[ incline %s ] 15 deg ramp, mu %.2f: base sagged %.2g m in 2 s then moved %.2g m in 1 s, total foot force (%.3g, %.3g, %.4g) N "
      "vs weight %.4g N, worst |f_t| / f_n %.3f (tan 15 deg = %.3f)\n",
      GetParam().c_str(), config.contact.friction, (settled - spawn.q.head<3>()).norm(),
      (s.q.head<3>() - settled).norm(), total.x(), total.y(), total.z(), weight, worst_ratio,
      std::tan(angle));
  EXPECT_LT((settled - spawn.q.head<3>()).norm(), 0.08) << "sagged or slid while settling";
  EXPECT_LT((s.q.head<3>() - settled).norm(), 1e-3) << "creeps down the ramp";
  EXPECT_LT(s.v.norm(), 0.01);
  EXPECT_LT((total - Vec3(0, 0, weight)).norm(), 0.01 * weight)
      << "feet do not carry exactly the weight";
  EXPECT_LE(worst_ratio, config.contact.friction + 1e-6) << "outside the friction cone";
  EXPECT_GT(worst_ratio, 0.5 * std::tan(angle)) << "friction should hold the robot on the slope";
}

TEST_P(Contact, SlidesDownAnInclineSteeperThanItsFriction) {
  // mu = 0.2 < tan 15 deg: no friction force can hold the robot.
  const model::Robot& r = test::robot(GetParam());
  motion::Terrain terrain = motion::Terrain::none();
  motion::TerrainIncline ramp;
  ramp.area = {-5.0, 5.0, -1.0, 1.0};
  ramp.angle = 15.0 * M_PI / 180.0;
  terrain.inclines.push_back(ramp);
  SimConfig config;
  config.contact.friction = 0.2;
  World world(r, terrain, config);
  VecX q = test::standing_q(r, r.config.standing_base_height + 0.02);
  q.segment<4>(3) = motion::quaternion_from_rpy(Vec3(0, -ramp.angle, 0)).coeffs();
  world.set_state(q, VecX::Zero(r.model.nv));
  world.set_command(standing_command(r, q.tail(kNumJoints)));
  world.set_motor_mode(MotorMode::Command);
  world.step(1000);
  EXPECT_LT(world.state().v.x(), -0.3) << "should slide downhill (-x)";
}

TEST_P(Contact, StandsOnABoxAtItsHeight) {
  const model::Robot& r = test::robot(GetParam());
  motion::Terrain terrain = motion::Terrain::flat();
  terrain.boxes.push_back({{-0.5, 0.5, -0.4, 0.4}, 0.2});
  World world(r, terrain, SimConfig{});
  const VecX q0 = test::standing_q(r, 0.2 + r.config.standing_base_height + 0.05);
  world.set_state(q0, VecX::Zero(r.model.nv));
  world.set_command(standing_command(r, q0.tail(kNumJoints)));
  world.set_motor_mode(MotorMode::Command);
  world.step(2000);
  const SimState& s = world.state();
  EXPECT_NEAR(s.q[2], 0.2 + r.config.standing_base_height, 0.04);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_TRUE(s.foot_contact[leg]);
  EXPECT_NEAR(s.foot_force.row(2).sum(), model::total_mass(r.model) * 9.81,
              0.01 * model::total_mass(r.model) * 9.81);
}

TEST_P(Contact, FallsThroughAGapButNotBesideIt) {
  const model::Robot& r = test::robot(GetParam());
  motion::Terrain terrain = motion::Terrain::flat();
  terrain.gaps.push_back({{-0.5, 0.5, -0.5, 0.5}});
  const double stand = r.config.standing_base_height;
  for (const double x : {0.0, 1.5}) {
    World world(r, terrain, SimConfig{});
    VecX q0 = test::standing_q(r, stand + 0.05);
    q0[0] = x;
    world.set_state(q0, VecX::Zero(r.model.nv));
    world.set_command(standing_command(r, q0.tail(kNumJoints)));
    world.set_motor_mode(MotorMode::Command);
    world.step(800);
    if (x == 0.0) {
      EXPECT_LT(world.state().q[2], -0.5) << "over the gap the robot must fall";
    } else {
      EXPECT_NEAR(world.state().q[2], stand, 0.04) << "beside the gap the ground holds";
    }
  }
}

TEST_P(Contact, LimpRobotCollapsesOntoItsTrunkBox) {
  // Motors off: the legs give way and the URDF's trunk collision box lands on the ground.
  const model::Robot& r = test::robot(GetParam());
  World world(r, motion::Terrain::flat(), SimConfig{});
  const VecX q0 = test::standing_q(r, r.config.standing_base_height + 0.05);
  world.set_state(q0, VecX::Zero(r.model.nv));
  world.set_motor_mode(MotorMode::Off);
  world.step(3000);
  const SimState& s = world.state();
  const auto box =
      std::find_if(world.geometry().shapes.begin(), world.geometry().shapes.end(),
                   [](const CollisionShape& c) { return c.kind == ShapeKind::Box && c.body == 0; });
  ASSERT_NE(box, world.geometry().shapes.end()) << "the trunk has a collision box in the URDF";
  const double half_height = 0.5 * box->size.z();
  std::printf(
      "[ limp %s ] base at %.4f m after 3 s (trunk box half height %.3f m), body contact %d\n",
      GetParam().c_str(), s.q[2], half_height, s.body_contact);
  EXPECT_TRUE(s.body_contact);
  EXPECT_GT(s.q[2], half_height - 0.01) << "the trunk sank into the ground";
  EXPECT_LT(s.q[2], 0.6 * r.config.standing_base_height) << "the robot did not collapse";
  EXPECT_LT(s.v.head<3>().norm(), 0.05);
}

INSTANTIATE_TEST_SUITE_P(Robots, Contact, ::testing::Values("mini_cheetah", "a1"));

}  // namespace
}  // namespace mato::sim
