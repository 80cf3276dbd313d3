// mato-sim's own pieces: its config file, the wire conversions, operator requests, the pacer's
// bookkeeping.
#include <gtest/gtest.h>

#include <fstream>

#include "convert.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "operator_request.hpp"
#include "pacer.hpp"
#include "service_config.hpp"

namespace mato::sim_service {
namespace {

const std::string kDeploy = MATO_DEPLOY_DIR;

motion::MotionSpec zero_g() {
  return motion::load_motion_spec(kDeploy + "/motions/zero_g_reorientation.yaml",
                                  kDeploy + "/robots");
}

TEST(ServiceConfig, ShippedFileHasTheDefaultsAndKeepsTheMotionsGravity) {
  const motion::MotionSpec spec = zero_g();
  const ServiceConfig defaults = default_config(spec);
  EXPECT_EQ(defaults.sim.gravity, spec.gravity);
  EXPECT_DOUBLE_EQ(defaults.sim.contact.friction, spec.options.friction);
  const ServiceConfig shipped = load_service_config(MATO_SERVICE_DIR "/mato-sim.yaml", defaults);
  EXPECT_EQ(shipped.sim.gravity, spec.gravity) << "the file leaves gravity to the motion";
  EXPECT_EQ(shipped.clock, ClockMode::RealTime);
  // Without gravity: a quarter of the step, the same command period and state rate.
  EXPECT_DOUBLE_EQ(shipped.sim.time_step, 2.5e-4);
  EXPECT_EQ(shipped.steps_per_command, 8);
  EXPECT_EQ(shipped.publish_every, 4);
  const ServiceConfig jump =
      load_service_config(MATO_SERVICE_DIR "/mato-sim.yaml",
                          default_config(motion::load_motion_spec(
                              kDeploy + "/motions/twisting_jump.yaml", kDeploy + "/robots")));
  EXPECT_DOUBLE_EQ(jump.sim.time_step, 1e-3);
  EXPECT_EQ(jump.steps_per_command, 2);
  EXPECT_EQ(jump.publish_every, 1);
  EXPECT_DOUBLE_EQ(shipped.command_timeout, 0.1);
  const sim::SimConfig library_defaults;
  EXPECT_DOUBLE_EQ(shipped.sim.contact.stiffness, library_defaults.contact.stiffness);
  EXPECT_DOUBLE_EQ(shipped.sim.joint_stops.damping, library_defaults.joint_stops.damping);
  EXPECT_EQ(shipped.sim.motors.max_kd, library_defaults.motors.max_kd);
}

TEST(ServiceConfig, ErrorsNameFileLineAndField) {
  const std::string path = std::string(MATO_BINARY_DIR) + "/test_sim_service.yaml";
  const auto error_of = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      load_service_config(path, ServiceConfig{});
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("service:\n  clock: fast\n").find("test_sim_service.yaml:2"),
            std::string::npos);
  EXPECT_NE(error_of("service:\n  clock: fast\n").find("realtime"), std::string::npos);
  EXPECT_NE(error_of("service:\n  steps_per_command: 0\n").find("steps_per_command"),
            std::string::npos);
  EXPECT_NE(error_of("servce: {}\n").find("servce"), std::string::npos);
  EXPECT_NE(error_of("sim:\n  contact: {damping: -1}\n").find("damping"), std::string::npos);
  EXPECT_EQ(error_of("service: {clock: lockstep, spawn: air, drop_height: 0.5}\n"), "no error");
  std::remove(path.c_str());
}

TEST(ServiceConfig, PerturbationSectionResolvesPathsAndSeeds) {
  const std::string dir = std::string(MATO_BINARY_DIR);
  const std::string path = dir + "/test_sim_service_perturbation.yaml";
  std::ofstream(path)
      << "perturbation: {ranges: ranges.yaml, seed: 18446744073709551615, record: out/p.json}\n";
  const ServiceConfig c = load_service_config(path, ServiceConfig{});
  EXPECT_EQ(c.perturbation_ranges, dir + "/ranges.yaml");
  EXPECT_EQ(c.perturbation_record, dir + "/out/p.json");
  EXPECT_EQ(c.perturbation_seed, 18446744073709551615ULL);
  std::ofstream(path) << "perturbation: {seed: -3}\n";
  try {
    load_service_config(path, ServiceConfig{});
    ADD_FAILURE() << "a negative seed was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("seed"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_perturbation_seed("12x"), Error);
  EXPECT_EQ(parse_perturbation_seed("0"), 0u);
  std::remove(path.c_str());
}

TEST(Convert, StateAndCommandCrossUnchanged) {
  sim::SimState s;
  s.q = VecX::LinSpaced(19, -1.0, 1.0);
  s.q.segment<4>(3) = Quat(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized())).coeffs();
  s.v = VecX::LinSpaced(18, 2.0, -2.0);
  s.tau = VecX::LinSpaced(12, -5.0, 5.0);
  s.foot_contact = {true, false, true, true};
  s.imu.linear_acceleration = Vec3(0.1, 0.2, 9.7);
  s.step = 1234;
  s.time = 1234 * 0.001;
  for (int leg = 0; leg < kNumLegs; ++leg)
    s.foot_force.col(leg) = Vec3(0.5 * leg, -leg, 20.0 + leg);
  const dds::RobotStateData back = dds::from_msg([&] {
    mato_msg_RobotState msg = dds::to_msg(robot_state_of(s));
    msg.header.stamp_ns = 1;
    msg.header.seq = 1;
    return msg;
  }());
  EXPECT_EQ(back.q, motion::ConfigVector(s.q));
  EXPECT_EQ(back.v, motion::VelocityVector(s.v));
  EXPECT_EQ(back.tau, motion::JointVector(s.tau));
  EXPECT_EQ(back.foot_contact, s.foot_contact);
  EXPECT_EQ(back.base_source, dds::BaseSource::GroundTruth);
  EXPECT_EQ(back.sim_time, 1'234'000'000) << "sim time in whole nanoseconds";
  EXPECT_EQ(back.foot_force, s.foot_force);
  EXPECT_EQ(back.foot_force_source, dds::ForceSource::GroundTruth);

  dds::JointCommandData c;
  c.q_des.setConstant(0.3);
  c.kp.setConstant(40.0);
  c.leg_mode = {LegMode::Enabled, LegMode::LowTorque, LegMode::Disabled, LegMode::Enabled};
  const sim::JointCommand j = joint_command_of(c);
  EXPECT_EQ(j.q_des, VecX(c.q_des));
  EXPECT_EQ(j.kp, VecX(c.kp));
  EXPECT_EQ(j.leg_mode[1], LegMode::LowTorque);
  EXPECT_EQ(j.leg_mode[2], LegMode::Disabled);
}

TEST(OperatorRequest, SimControlAndSignalsMapToTheSameRequests) {
  mato_msg_SimControl msg{};
  msg.header.seq = 7;
  msg.request = mato_msg_SIM_RESET;
  msg.spawn = mato_msg_SIM_SPAWN_CONFIGURED;
  OperatorRequest r = request_of(msg, 0.3);
  EXPECT_EQ(r.action, OperatorAction::Reset);
  EXPECT_FALSE(r.spawn.has_value()) << "configured: the spawn mato-sim started with";
  EXPECT_EQ(r.seq, 7u);
  msg.spawn = mato_msg_SIM_SPAWN_AIR;
  r = request_of(msg, 0.3);
  ASSERT_TRUE(r.spawn);
  EXPECT_EQ(r.spawn->mode, sim::SpawnMode::InAir);
  EXPECT_EQ(r.spawn->drop_height, 0.3) << "drop height 0: the configured one";
  msg.drop_height = 0.05;
  EXPECT_EQ(request_of(msg, 0.3).spawn->drop_height, 0.05);
  msg.spawn = mato_msg_SIM_SPAWN_STANDING;
  EXPECT_EQ(request_of(msg, 0.3).spawn->mode, sim::SpawnMode::Standing);
  msg.request = mato_msg_SIM_STEP;
  msg.steps = 12;
  r = request_of(msg, 0.3);
  EXPECT_EQ(r.action, OperatorAction::Step);
  EXPECT_EQ(r.steps, 12u);
  msg.request = mato_msg_SIM_SET_GRAVITY;
  msg.gravity[2] = -1.62;
  EXPECT_EQ(request_of(msg, 0.3).gravity, Vec3(0.0, 0.0, -1.62));
  msg.request = mato_msg_SIM_PAUSE;
  EXPECT_EQ(request_of(msg, 0.3).action, OperatorAction::Pause);
  msg.request = mato_msg_SIM_RESUME;
  EXPECT_EQ(request_of(msg, 0.3).action, OperatorAction::Resume);

  r = request_of(ControlRequest::Reset);
  EXPECT_EQ(r.action, OperatorAction::Reset);
  EXPECT_FALSE(r.seq.has_value());
  EXPECT_FALSE(r.spawn.has_value());
  EXPECT_EQ(request_of(ControlRequest::TogglePause).action, OperatorAction::TogglePause);
  EXPECT_THROW(request_of(ControlRequest::None), Error);
  // A toggle reports what it did.
  EXPECT_EQ(to_msg(OperatorAction::TogglePause, true), mato_msg_SIM_PAUSE);
  EXPECT_EQ(to_msg(OperatorAction::TogglePause, false), mato_msg_SIM_RESUME);
}

TEST(OperatorRequest, NumbersOutsideTheirRangesAreRefusedNamingFieldAndRange) {
  mato_msg_SimControl msg{};
  msg.request = mato_msg_SIM_SET_GRAVITY;
  msg.gravity[2] = -9.81;
  EXPECT_FALSE(out_of_range(msg));
  msg.gravity[2] = -1e300;  // aborted mato-sim inside ODE
  std::optional<std::string> problem = out_of_range(msg);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("SimControl.gravity"), std::string::npos) << *problem;
  EXPECT_NE(problem->find("at most 100 m/s^2"), std::string::npos) << *problem;
  msg.gravity[0] = 80.0;
  msg.gravity[2] = -80.0;  // each component fine, the magnitude 113 is not
  EXPECT_TRUE(out_of_range(msg));
  msg.gravity[0] = 0.0;
  msg.gravity[2] = -100.0;
  EXPECT_FALSE(out_of_range(msg));

  msg = {};
  msg.request = mato_msg_SIM_RESET;
  msg.spawn = mato_msg_SIM_SPAWN_AIR;
  msg.drop_height = 1e300;
  problem = out_of_range(msg);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("SimControl.drop_height"), std::string::npos) << *problem;
  EXPECT_NE(problem->find("[0, 10] m"), std::string::npos) << *problem;
  msg.drop_height = 0.5;
  EXPECT_FALSE(out_of_range(msg));
}

TEST(Pacer, CountsOverrunsAndSkipsWhenFarBehind) {
  RealTimePacer pacer(1'000'000, 5'000'000);  // 1 ms periods, skip ahead beyond 5 ms behind
  pacer.start();
  const Nanoseconds busy_until = monotonic_ns() + 20'000'000;
  while (monotonic_ns() < busy_until) {
  }
  EXPECT_FALSE(pacer.wait());
  EXPECT_EQ(pacer.overruns(), 1u);
  EXPECT_EQ(pacer.skips(), 1u) << "20 ms behind: the schedule restarts instead of racing";
  EXPECT_THROW(RealTimePacer(0), Error);
}

}  // namespace
}  // namespace mato::sim_service
