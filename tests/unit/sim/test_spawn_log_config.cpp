// Spawning at a motion's initial pose, the CSV log, and the sim config file.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/sim/spawn.hpp"
#include "mato/sim/state_log.hpp"
#include "test_support.hpp"

namespace mato::sim {
namespace {

motion::MotionSpec shipped(const std::string& name) {
  return motion::load_motion_spec(std::string(MATO_DEPLOY_DIR) + "/motions/" + name + ".yaml",
                                  std::string(MATO_DEPLOY_DIR) + "/robots");
}

TEST(Spawn, FeetLandOnTheMotionsFootholds) {
  const model::Robot& r = test::robot("mini_cheetah");
  const motion::MotionSpec spec = shipped("parkour");
  ASSERT_TRUE(spec.initial.feet.has_value());
  const SpawnState s = spawn_state(r, spec);
  model::Data data(r.model);
  model::forward_kinematics(r.model, data, s.q);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 foothold = spec.initial.feet->col(leg);
    const Vec3 center = model::frame_placement(r.model, data, r.foot_frames[leg]).translation;
    EXPECT_LT((center - (foothold + r.config.foot_radius * Vec3::UnitZ())).norm(), 1e-8)
        << "leg " << leg;
  }
  EXPECT_LT((s.q.head<3>() - *spec.initial.position).norm(), 1e-15);
  EXPECT_EQ(s.v.norm(), 0.0);
}

TEST(Spawn, InAirRaisesTheWholeRobot) {
  const model::Robot& r = test::robot("mini_cheetah");
  const motion::MotionSpec spec = shipped("parkour");
  const SpawnState standing = spawn_state(r, spec);
  const SpawnState air = spawn_state(r, spec, {SpawnMode::InAir, 0.25});
  EXPECT_NEAR(air.q[2] - standing.q[2], 0.25, 1e-15);
  EXPECT_EQ((air.q.tail(kNumJoints) - standing.q.tail(kNumJoints)).norm(), 0.0);
}

TEST(Spawn, UnreachableFootholdIsOneClearError) {
  const model::Robot& r = test::robot("mini_cheetah");
  motion::MotionSpec spec = shipped("parkour");
  (*spec.initial.feet)(2, 0) = -0.5;  // FR foothold 0.8 m below the hip
  try {
    spawn_state(r, spec);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("leg FR"), std::string::npos) << e.what();
  }
}

TEST(StateLog, HeaderNamesEveryColumnAndRowsRoundTrip) {
  const model::Robot& r = test::robot("mini_cheetah");
  World world(r, motion::Terrain::flat(), SimConfig{});
  const VecX q0 = test::standing_q(r, r.config.standing_base_height);
  world.set_state(q0, VecX::Zero(r.model.nv));
  const JointCommand command = JointCommand::hold(
      q0.tail(kNumJoints), test::standing_gains(r, false), test::standing_gains(r, true));
  world.set_command(command);
  world.set_motor_mode(MotorMode::Command);
  const std::string path = std::string(MATO_BINARY_DIR) + "/test_sim_log.csv";
  {
    StateLog log(path, r.model);
    for (int k = 0; k < 3; ++k) {
      world.step();
      log.write(world.state(), command);
    }
    EXPECT_EQ(log.rows(), 3u);
  }
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string cell; std::getline(hs, cell, ',');) names.push_back(cell);
  EXPECT_EQ(names, log_columns(r.model));
  // 3 + 19 + 18 + 12 + 4 + 12 + 1 + 10 + 60 columns.
  EXPECT_EQ(names.size(), 139u);
  std::string last;
  while (std::getline(in, row)) last = row;
  std::vector<double> values;
  std::stringstream rs(last);
  for (std::string cell; std::getline(rs, cell, ',');) values.push_back(std::stod(cell));
  ASSERT_EQ(values.size(), names.size());
  const SimState& s = world.state();
  EXPECT_EQ(values[0], s.time);
  for (int k = 0; k < 19; ++k)
    EXPECT_EQ(values[3 + k], s.q[k]) << names[3 + k] << " does not round-trip";
  for (int k = 0; k < 18; ++k) EXPECT_EQ(values[22 + k], s.v[k]);
  EXPECT_EQ(names[3 + 7], "q_" + r.config.legs[0].joints[0]);
  EXPECT_EQ(values[52], s.foot_contact[0] ? 1.0 : 0.0);
  std::remove(path.c_str());
}

TEST(SimConfigYaml, ReadsEveryFieldAndNamesBadOnes) {
  const YamlNode node = YamlNode::load_string(R"(
time_step: 0.0005
gravity: [0, 0, 0]
fixed_base: true
joint_friction: false
contact: {friction: 0.5, stiffness: 20000, damping: 100, max_points: 2}
joint_stops: {stiffness: 200, damping: 1}
terrain: {depth: 0.5, extent: 100}
motors:
  low_torque_limit: 4
  damping_kd: [0.5, 0.5, 0.8]
  max_kp: [100, 100, 150]
  max_kd: [5, 5, 5]
  torque_speed: {stall_torque: [41.6, 41.6, 64.7], no_load_velocity: [80, 80, 51.4]}
)",
                                              "sim.yaml");
  const SimConfig c = parse_sim_config(node);
  EXPECT_DOUBLE_EQ(c.time_step, 0.0005);
  EXPECT_EQ(c.gravity.norm(), 0.0);
  EXPECT_TRUE(c.fixed_base);
  EXPECT_FALSE(c.joint_friction);
  EXPECT_DOUBLE_EQ(c.contact.friction, 0.5);
  EXPECT_EQ(c.contact.max_points, 2);
  EXPECT_DOUBLE_EQ(c.joint_stops.stiffness, 200);
  EXPECT_DOUBLE_EQ(c.motors.max_kp[2], 150);
  ASSERT_TRUE(c.motors.torque_speed.has_value());
  EXPECT_DOUBLE_EQ(c.motors.torque_speed->no_load_velocity[2], 51.4);
  EXPECT_DOUBLE_EQ(c.terrain.extent, 100);

  // Absent keys keep the defaults given.
  SimConfig defaults;
  defaults.contact.friction = 0.6;
  EXPECT_DOUBLE_EQ(
      parse_sim_config(YamlNode::load_string("time_step: 0.002", "x"), defaults).contact.friction,
      0.6);

  const auto error_of = [](const std::string& text) {
    try {
      parse_sim_config(YamlNode::load_string(text, "sim.yaml"));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("contact: {stifness: 1}").find("stifness"), std::string::npos);
  EXPECT_NE(error_of("contact:\n  stiffness: -5").find("sim.yaml:2"), std::string::npos)
      << error_of("contact:\n  stiffness: -5");
  EXPECT_NE(error_of("motors: {max_kp: [1, 2]}").find("max_kp"), std::string::npos);
  EXPECT_NE(error_of("time_step: 0.5").find("time_step"), std::string::npos);
  EXPECT_NE(error_of("motors: {torque_speed: {stall_torque: [1, 1, 1]}}").find("no_load_velocity"),
            std::string::npos);
}

}  // namespace
}  // namespace mato::sim
