// mato-mpc checks every RobotState it takes before the controller sees it (docs/safety.md):
// this test is the robot (RobotState streams at 500 Hz from one or two writers). A NaN sample
// or one out of range (a knee far past its limit) is rejected, counted and named in
// ControllerStatus; rejected samples never displace good ones, so a bad stream beside a good
// one never makes the controller leave its stand; a bad stream alone is a fault naming the
// field once the state timeout has passed, and good states bring the stand back.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <fstream>
#include <thread>

#include "mato/core/realtime.hpp"
#include "mato/dds/dds.hpp"
#include "system_test_env.hpp"
#include "test_support.hpp"

namespace mato::test {
namespace {

const std::string kDeploy = MATO_DEPLOY_DIR;

std::string write_config() {
  const std::string path = std::string(MATO_BINARY_DIR) + "/mpc_system_state_check.yaml";
  std::ofstream out(path);
  out << "robot: " << kDeploy << "/robots/mini_cheetah.yaml\n"
      << "loop: {rate_hz: 500, fifo_priority: 0}\n"
      << "start_checks: {health: none}\n"  // the test plays the robot
      << "status_rate_hz: 50\n"
      << "control:\n"
      << "  supervisor: {ramp_time: 0.2, settle_time: 0.1}\n";
  return path;
}

enum class Bad { None, Nan, KneeOutOfRange };

// Two RobotState writers: `good` streams the standing robot, `bad` (when set) a corrupted copy
// right after each good sample, or alone when `good_on` is false.
struct Robot {
  dds::Participant participant;
  dds::Writer<mato_msg_RobotState> good_writer{participant, dds::topics::robot_state};
  dds::Writer<mato_msg_RobotState> bad_writer{participant, dds::topics::robot_state};
  dds::Reader<mato_msg_ControllerStatus> status_reader{
      participant, dds::topics::controller_status,
      dds::topics::controller_status.qos.with_history_depth(64)};
  std::atomic<bool> good_on{true};
  std::atomic<Bad> bad{Bad::None};
  std::atomic<bool> stop{false};
  std::thread streamer;
  mato_msg_ControllerStatus last{};
  long faulted = 0;  // statuses in FAULT or DAMPING since the last reset_counts()

  Robot() {
    streamer = std::thread([this] {
      dds::RobotStateData s;
      s.q = control::testing::standing_configuration(control::testing::mini_cheetah());
      PeriodicLoop loop(2'000'000);
      while (!stop) {
        loop.wait_next();
        mato_msg_RobotState msg = dds::to_msg(s);
        if (good_on) good_writer.publish(msg);
        switch (bad.load()) {
          case Bad::None: continue;
          case Bad::Nan: msg.joints.position[7] = std::nan(""); break;
          case Bad::KneeOutOfRange:
            msg.joints.position[8] = -4.0;
            break;  // the knee: limits [-0.2, 2.7]
        }
        bad_writer.publish(msg);
      }
    });
  }
  ~Robot() {
    stop = true;
    streamer.join();
  }
  void pump(double seconds) {
    const Nanoseconds end = monotonic_ns() + to_nanoseconds(seconds);
    while (monotonic_ns() < end) {
      for (auto& s : status_reader.take_valid(64)) {
        last = s.data.get();
        if (last.mode == mato_msg_CONTROLLER_FAULT || last.mode == mato_msg_CONTROLLER_DAMPING)
          ++faulted;
      }
      status_reader.wait_for_data(10'000'000);
    }
  }
  template <typename Done> bool wait_status(Done done, double timeout) {
    const Nanoseconds end = monotonic_ns() + to_nanoseconds(timeout);
    while (monotonic_ns() < end) {
      pump(0.01);
      if (done(last)) return true;
    }
    return false;
  }
  std::string message() const { return std::string(dds::text_of(last.message)); }
  std::string rejection() const { return std::string(dds::text_of(last.state_rejection)); }
};

bool standing(const mato_msg_ControllerStatus& s) { return s.mode == mato_msg_CONTROLLER_STANDING; }

TEST(MpcSystemStateCheck, BadSamplesBesideGoodOnesAreRejectedNamedAndNeverFault) {
  Robot robot;
  ChildProcess mpc(MATO_MPC_EXECUTABLE, {"--config", write_config(), "--log-level", "warn"});
  ASSERT_TRUE(robot.wait_status(standing, 30)) << robot.message();
  robot.pump(0.3);
  EXPECT_EQ(robot.last.states_rejected, 0u);
  EXPECT_EQ(robot.rejection(), "");

  for (const Bad bad : {Bad::Nan, Bad::KneeOutOfRange}) {
    const std::uint64_t before = robot.last.states_rejected;
    robot.faulted = 0;
    robot.bad = bad;
    robot.pump(2.0);
    robot.bad = Bad::None;
    robot.pump(0.2);
    EXPECT_EQ(robot.faulted, 0)
        << "a bad stream beside a good one made the controller leave its stand: "
        << robot.message();
    EXPECT_TRUE(standing(robot.last)) << robot.message();
    EXPECT_GT(robot.last.states_rejected - before, 500u) << "about 1000 bad samples in 2 s";
    const std::string named = bad == Bad::Nan
                                  ? "RobotState.joints.position[7] is NaN"
                                  : "RobotState.joints.position[8] = -4 is beyond the limits";
    EXPECT_NE(robot.rejection().find(named), std::string::npos) << robot.rejection();
  }
  mpc.send_signal(SIGINT);
  EXPECT_EQ(mpc.wait_exit(10 * kSecond), 0);
}

TEST(MpcSystemStateCheck, ABadStreamAloneIsAFaultNamingTheFieldAfterTheStateTimeout) {
  Robot robot;
  ChildProcess mpc(MATO_MPC_EXECUTABLE, {"--config", write_config(), "--log-level", "warn"});
  ASSERT_TRUE(robot.wait_status(standing, 30)) << robot.message();
  robot.good_on = false;
  robot.bad = Bad::KneeOutOfRange;
  ASSERT_TRUE(
      robot.wait_status([](const auto& s) { return s.mode == mato_msg_CONTROLLER_DAMPING; }, 5))
      << robot.message();
  EXPECT_NE(robot.message().find("RobotState.joints.position[8]"), std::string::npos)
      << "the fault names the field: " << robot.message();
  robot.bad = Bad::None;
  robot.good_on = true;
  ASSERT_TRUE(robot.wait_status(standing, 5)) << "good states again: " << robot.message();
  mpc.send_signal(SIGINT);
  EXPECT_EQ(mpc.wait_exit(10 * kSecond), 0);
}

}  // namespace
}  // namespace mato::test
