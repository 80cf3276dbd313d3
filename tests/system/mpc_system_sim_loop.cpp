// mato-mpc and mato-sim in closed loop over DDS (the ODE simulator's contacts and motors, not
// the model's): the robot stands up from the sim's spawn, then tracks a squat plan built by
// hand (the base goes down 4 cm and back up in 2 s, legs straight under the hips), with each of
// the three controllers. The MPC's own status says how well: the CoM and orientation errors
// stay small, the mode stays TRACKING, no command is refused by the simulator.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <thread>

#include "mato/dds/dds.hpp"
#include "sim_arming.hpp"
#include "system_test_env.hpp"
#include "test_support.hpp"

namespace mato::test {
namespace {

using control::ConfigVector;
using control::ContactSet;
using control::JointVector;
using control::VelocityVector;

const std::string kDeploy = MATO_DEPLOY_DIR;

// Joints that put the feet straight under the hips with the base at `height` (the robot
// YAML's standing-pose construction: thigh 0.209 m, shank 0.195 m, foot radius).
JointVector joints_at(double height) {
  const model::Robot& robot = control::testing::mini_cheetah();
  const double l1 = 0.209, l2 = 0.195;
  const double span = height - robot.config.foot_radius;
  const double knee = std::acos((span * span - l1 * l1 - l2 * l2) / (2 * l1 * l2));
  const double hip = -std::atan2(l2 * std::sin(knee), l1 + l2 * std::cos(knee));
  JointVector q;
  for (int leg = 0; leg < kNumLegs; ++leg) q.segment<3>(3 * leg) << 0.0, hip, knee;
  return q;
}

motion::Trajectory squat(double duration, double depth) {
  const model::Robot& robot = control::testing::mini_cheetah();
  const double h0 = robot.config.standing_base_height;
  const auto height = [&](double t) {
    return h0 - depth * 0.5 * (1 - std::cos(2 * std::numbers::pi * t / duration));
  };
  motion::Trajectory traj;
  traj.robot = robot.config.robot;
  traj.motion = "squat";
  const ContactSet all{true, true, true, true};
  const double dt = 0.01, eps = 1e-5;
  for (int k = 0; k <= static_cast<int>(std::lround(duration / dt)); ++k) {
    const double t = k * dt;
    ConfigVector q = control::testing::standing_configuration(robot, Vec3::Zero(), height(t));
    q.tail<kNumJoints>() = joints_at(height(t));
    VelocityVector v = VelocityVector::Zero();
    v[2] = (height(t + eps) - height(t - eps)) / (2 * eps);
    v.tail<kNumJoints>() = (joints_at(height(t + eps)) - joints_at(height(t - eps))) / (2 * eps);
    traj.knots.push_back(control::testing::make_knot(
        robot, t, q, v, control::testing::balancing_forces(robot, q, all), all));
  }
  return traj;
}

std::string write_config(const std::string& controller) {
  const std::string path =
      std::string(MATO_BINARY_DIR) + "/mpc_system_sim_loop_" + controller + ".yaml";
  std::ofstream out(path);
  out << "robot: " << kDeploy << "/robots/mini_cheetah.yaml\n"
      << "loop: {rate_hz: 500, fifo_priority: 0}\n"
      << "start_checks: {health: sim}\n"
      << "status_rate_hz: 50\n"
      << "control:\n"
      << "  controller: " << controller
      << "\n"
      // The loaded test machine delays the sim's stream by more than the default 20 ms now
      // and then: that is mpc_system_service's subject, not this test's.
      << "  supervisor: {ramp_time: 0.5, settle_time: 0.3, hold_after_end: 0.3, state_timeout: 0.2}\n";
  return path;
}

struct Result {
  double max_com_error = 0, max_orientation_error = 0;  // after the first 0.3 s of the plan
  double initial_com_error = 0;                         // when tracking starts (the stand's sag)
  long tracking_samples = 0, fault_samples = 0;
  std::string last_message, fault_message;
};

Result run(const std::string& controller, std::uint64_t plan_id) {
  dds::Participant participant;
  dds::Writer<mato_msg_Trajectory> plan_writer(participant, dds::topics::trajectory);
  dds::Reader<mato_msg_ControllerStatus> status_reader(participant, dds::topics::controller_status);
  ChildProcess sim(MATO_SIM_EXECUTABLE,
                   {"--motion", kDeploy + "/motions/twisting_jump.yaml", "--clock", "realtime",
                    "--spawn", "standing", "--log-level", "warn"});
  EXPECT_EQ(arm_sim(participant), "") << "mato-sim not armed";
  ChildProcess mpc(MATO_MPC_EXECUTABLE,
                   {"--config", write_config(controller), "--log-level", "warn"});
  Result r;
  mato_msg_ControllerStatus status{};
  const auto pump = [&](double seconds, bool record) {
    const Nanoseconds end = monotonic_ns() + to_nanoseconds(seconds);
    while (monotonic_ns() < end) {
      for (auto& s : status_reader.take(64)) {
        status = s.data.get();
        r.last_message = std::string(dds::text_of(status.message));
        if (!record) continue;
        if (status.mode == mato_msg_CONTROLLER_TRACKING && status.plan_id == plan_id) {
          if (r.tracking_samples++ == 0) r.initial_com_error = status.com_error;
          if (status.plan_time_ns > 300'000'000) {
            r.max_com_error = std::max(r.max_com_error, status.com_error);
            r.max_orientation_error = std::max(r.max_orientation_error, status.orientation_error);
          }
        }
        if (status.mode == mato_msg_CONTROLLER_FAULT ||
            status.mode == mato_msg_CONTROLLER_DAMPING) {
          ++r.fault_samples;
          r.fault_message = r.last_message;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  };
  // Stand up, then the plan (transient-local: published once), then wait for it to run out.
  pump(2.0, false);
  EXPECT_EQ(status.mode, mato_msg_CONTROLLER_STANDING) << controller << ": " << r.last_message;
  dds::Sample<mato_msg_Trajectory> msg =
      dds::to_msg(squat(2.0, 0.04), plan_id, control::testing::mini_cheetah().config.joint_order());
  plan_writer.publish(msg);
  pump(1.8 + 2.0 + 0.3, true);
  pump(0.5, false);
  EXPECT_EQ(status.mode, mato_msg_CONTROLLER_STANDING) << controller << ": " << r.last_message;
  mpc.send_signal(SIGINT);
  EXPECT_EQ(mpc.wait_exit(10 * kSecond), 0);
  sim.send_signal(SIGINT);
  const auto summary = sim.read_line(10 * kSecond);
  EXPECT_TRUE(summary && summary->find("rejected=0") != std::string::npos)
      << (summary ? *summary : "no summary");
  EXPECT_EQ(sim.wait_exit(10 * kSecond), 0);
  std::printf(
      "%s: squat tracked with CoM error <= %.1f mm (%.1f mm at the start), orientation error <= %.4f rad"
      " (%ld status samples); %s%s%s\n",
      controller.c_str(), 1e3 * r.max_com_error, 1e3 * r.initial_com_error, r.max_orientation_error,
      r.tracking_samples, r.last_message.c_str(),
      r.fault_message.empty() ? "" : "; fault: ", r.fault_message.c_str());
  return r;
}

TEST(MpcSystemSimLoop, EveryControllerTracksASquatOnTheSimulator) {
  const Result mpc = run("centroidal_mpc", 11);
  const Result convex = run("convex_mpc", 12);
  const Result pd = run("joint_pd", 13);
  for (const Result* r : {&mpc, &convex, &pd}) {
    EXPECT_GT(r->tracking_samples, 50);
    EXPECT_EQ(r->fault_samples, 0) << r->fault_message;
    EXPECT_LT(r->max_com_error, 0.03);
    EXPECT_LT(r->max_orientation_error, 0.05);
  }
  // The full-centroidal MPC tracks best (the ordering of Fig. 8): it removes the stand's sag
  // and follows the CoM within a few mm; the joint PD sags under the weight, the convex MPC
  // keeps its steady-state offset (test_baselines.cpp).
  EXPECT_LT(mpc.max_com_error, 0.01);
  EXPECT_LT(mpc.max_com_error, 0.7 * pd.max_com_error);
  EXPECT_LT(mpc.max_com_error, 0.7 * convex.max_com_error);
}

}  // namespace
}  // namespace mato::test
