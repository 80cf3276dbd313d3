// mato-mpc as a process on the loopback profile: this test is the robot (a RobotState stream
// at 500 Hz) and the planner (latched Trajectory samples). Commands arrive at the control rate
// and are always finite; with no plan the robot stands; a plan is tracked; a NaN state, a
// stale stream and a plan for another robot are faults or rejections that the status explains,
// and control recovers when good input returns.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <thread>

#include "mato/core/realtime.hpp"
#include "mato/dds/dds.hpp"
#include "system_test_env.hpp"
#include "test_support.hpp"

namespace mato::test {
namespace {

const std::string kDeploy = MATO_DEPLOY_DIR;

// A config with short ramps and a fast status, next to the shipped one's robot.
std::string write_config() {
  const std::string path = std::string(MATO_BINARY_DIR) + "/mpc_system_service.yaml";
  std::ofstream out(path);
  out << "robot: " << kDeploy << "/robots/mini_cheetah.yaml\n"
      << "loop: {rate_hz: 500, fifo_priority: 0}\n"
      << "start_checks: {health: none}\n"  // the test plays the robot: no gateway, no sim
      << "status_rate_hz: 50\n"
      << "control:\n"
      << "  supervisor: {ramp_time: 0.2, settle_time: 0.1, hold_after_end: 0.2}\n";
  return path;
}

struct Robot {
  dds::Participant participant;
  dds::Writer<mato_msg_RobotState> state_writer{participant, dds::topics::robot_state};
  dds::Writer<mato_msg_Trajectory> plan_writer{participant, dds::topics::trajectory};
  dds::Reader<mato_msg_JointCommand> command_reader{participant, dds::topics::joint_command};
  dds::Reader<mato_msg_ControllerStatus> status_reader{participant, dds::topics::controller_status};

  std::atomic<bool> streaming{true};
  std::atomic<bool> nan{false};
  std::atomic<bool> stop{false};
  std::thread streamer;

  // Commands seen: count, non-finite ones, first and last sequence numbers and times.
  std::atomic<long> commands{0}, non_finite{0};  // non_finite: commands validate() refuses
  mato_msg_ControllerStatus last_status{};
  std::uint64_t first_seq = 0, last_seq = 0;
  Nanoseconds first_time = 0, last_time = 0;
  dds::JointCommandData last_command;

  Robot() {
    streamer = std::thread([this] {
      const model::Robot& robot = control::testing::mini_cheetah();
      dds::RobotStateData s;
      s.q = control::testing::standing_configuration(robot);
      mato::PeriodicLoop loop(2'000'000);
      while (!stop) {
        loop.wait_next();
        if (!streaming) continue;
        mato_msg_RobotState msg = dds::to_msg(s);
        if (nan) msg.joints.position[7] = std::nan("");
        state_writer.publish(msg);
      }
    });
  }
  ~Robot() {
    stop = true;
    streamer.join();
  }

  // Reads commands and status for `seconds`.
  void pump(double seconds) {
    const Nanoseconds end = monotonic_ns() + to_nanoseconds(seconds);
    while (monotonic_ns() < end) {
      for (auto& c : command_reader.take(64)) {
        ++commands;
        // validate() refuses NaN and Inf anywhere in the command (and negative gains).
        if (dds::validate(c.data.get())) {
          ++non_finite;
          continue;
        }
        const dds::JointCommandData d = dds::from_msg(c.data.get());
        if (first_seq == 0) {
          first_seq = c.data->header.seq;
          first_time = monotonic_ns();
        }
        last_seq = c.data->header.seq;
        last_time = monotonic_ns();
        last_command = d;
      }
      for (auto& s : status_reader.take(64)) last_status = s.data.get();
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
  }
  // Pumps until the status satisfies `done` or `timeout` s pass.
  template <typename Done> bool wait_status(Done done, double timeout) {
    const Nanoseconds end = monotonic_ns() + to_nanoseconds(timeout);
    while (monotonic_ns() < end) {
      pump(0.01);
      if (done(last_status)) return true;
    }
    return false;
  }
  std::string message() const { return std::string(dds::text_of(last_status.message)); }
  void publish_plan(motion::Trajectory trajectory, std::uint64_t id) {
    const model::Robot& robot = control::testing::mini_cheetah();
    const std::vector<std::string> names = robot.config.joint_order();
    dds::Sample<mato_msg_Trajectory> msg = dds::to_msg(trajectory, id, names);
    plan_writer.publish(msg);
  }
};

TEST(MpcSystemService, StandsTracksRejectsAndRecovers) {
  Robot robot;
  ChildProcess mpc(MATO_MPC_EXECUTABLE, {"--config", write_config(), "--log-level", "warn"});
  ASSERT_TRUE(robot.command_reader.wait_for_writers(1, 20 * kSecond));

  // No plan: a stand at the control rate.
  ASSERT_TRUE(
      robot.wait_status([](const auto& s) { return s.mode == mato_msg_CONTROLLER_STANDING; }, 10))
      << robot.message();
  robot.pump(1.0);
  const double rate = static_cast<double>(robot.last_seq - robot.first_seq) /
                      to_seconds(robot.last_time - robot.first_time);
  std::printf("JointCommand rate %.1f Hz (sequence numbers), %ld received\n", rate,
              robot.commands.load());
  EXPECT_GT(rate, 450.0);
  EXPECT_LT(rate, 550.0);
  EXPECT_GT(robot.last_command.kp.minCoeff(), 0.0);  // standing PD

  // A plan for another robot is refused, and says so.
  const model::Robot& mc = control::testing::mini_cheetah();
  motion::Trajectory stand = control::testing::standing_trajectory(
      mc, control::testing::standing_configuration(mc), 1.0, 0.01);
  motion::Trajectory other = stand;
  other.robot = "a1";
  robot.publish_plan(other, 6);
  robot.pump(0.3);
  EXPECT_NE(robot.message().find("rejected plan 6"), std::string::npos) << robot.message();
  EXPECT_NE(robot.message().find("'a1'"), std::string::npos) << robot.message();

  // A plan for this robot is tracked.
  robot.publish_plan(stand, 5);
  ASSERT_TRUE(robot.wait_status(
      [](const auto& s) { return s.mode == mato_msg_CONTROLLER_TRACKING && s.plan_id == 5; }, 10))
      << robot.message();
  robot.pump(0.2);
  EXPECT_GT(robot.last_status.qp_solve_time_s, 0.0);
  EXPECT_EQ(robot.last_command.plan_id, 5u);

  // NaN in the state: a fault naming the field, then damping; then a stand again.
  robot.nan = true;
  ASSERT_TRUE(
      robot.wait_status([](const auto& s) { return s.mode == mato_msg_CONTROLLER_DAMPING; }, 5))
      << robot.message();
  EXPECT_NE(robot.message().find("NaN"), std::string::npos) << robot.message();
  EXPECT_EQ(robot.last_command.kp.maxCoeff(), 0.0);
  robot.nan = false;
  ASSERT_TRUE(
      robot.wait_status([](const auto& s) { return s.mode == mato_msg_CONTROLLER_STANDING; }, 5))
      << robot.message();
  EXPECT_NE(robot.message().find("plan aborted"), std::string::npos) << robot.message();

  // A stale stream: damping, saying so; good states again: standing.
  robot.streaming = false;
  ASSERT_TRUE(
      robot.wait_status([](const auto& s) { return s.mode == mato_msg_CONTROLLER_DAMPING; }, 5))
      << robot.message();
  EXPECT_NE(robot.message().find("stale"), std::string::npos) << robot.message();
  const long before = robot.commands;
  robot.pump(0.2);
  EXPECT_GT(robot.commands - before, 40) << "commands stop while the state is stale";
  robot.streaming = true;
  ASSERT_TRUE(
      robot.wait_status([](const auto& s) { return s.mode == mato_msg_CONTROLLER_STANDING; }, 5))
      << robot.message();

  EXPECT_EQ(robot.non_finite, 0);
  mpc.send_signal(SIGINT);
  EXPECT_EQ(mpc.wait_exit(10 * kSecond), 0);
  std::printf("last status: %s\n", robot.message().c_str());
}

TEST(MpcSystemService, BadConfigIsExitTwo) {
  const std::string path = std::string(MATO_BINARY_DIR) + "/mpc_system_bad.yaml";
  std::ofstream(path) << "robot: " << kDeploy
                      << "/robots/mini_cheetah.yaml\ncontrol:\n  controller: wbc\n";
  ChildProcess mpc(MATO_MPC_EXECUTABLE, {"--config", path});
  EXPECT_EQ(mpc.wait_exit(20 * kSecond), 2);
}

TEST(MpcSystemService, UnknownLoopClockIsExitTwo) {
  const std::string path = std::string(MATO_BINARY_DIR) + "/mpc_system_bad_clock.yaml";
  std::ofstream(path) << "robot: " << kDeploy
                      << "/robots/mini_cheetah.yaml\nloop: {clock: sometimes}\n";
  ChildProcess from_file(MATO_MPC_EXECUTABLE, {"--config", path});
  EXPECT_EQ(from_file.wait_exit(20 * kSecond), 2);
  ChildProcess from_flag(MATO_MPC_EXECUTABLE, {"--robot", kDeploy + "/robots/mini_cheetah.yaml",
                                               "--clock", "sometimes"});
  EXPECT_EQ(from_flag.wait_exit(20 * kSecond), 2);
}

}  // namespace
}  // namespace mato::test
