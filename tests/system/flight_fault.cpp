// Fault test (issue 10): mato-mpc dies while the robot stands in mato-sim (real-time clocks,
// as on the robot). Without commands the simulator's drives go to damping within its command
// timeout (0.1 s of sim time, about as much wall time); a new mato-mpc then stands the robot
// up again from wherever it sank to.
//
// Damping is seen in the simulator's own output: RobotState.joints.effort is the torque the
// drives applied over the last step, in damping -kd qd (kd = 1 N m s/rad, the sim's
// motors.damping_kd; qd of the step before, hence a tolerance of what a knee's velocity
// changes in 1 ms), while a standing PD holds the weight with about 3 N m at each knee.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <thread>

#include "child_process.hpp"
#include "flight_support.hpp"
#include "mato/dds/dds.hpp"
#include "sim_arming.hpp"

namespace mato::test::flight {
namespace {

constexpr Nanoseconds kSecond = 1'000'000'000;
constexpr double kSimDampingKd = 1.0;

std::string write_config() {
  const std::string path = output_path("fault_mpc.yaml");
  std::ofstream out(path);
  out << "robot: " << kDeploy << "/robots/mini_cheetah.yaml\n"
      << "loop: {rate_hz: 500, fifo_priority: 0, lock_memory: false}\n"
      << "start_checks: {health: sim}\n"
      << "status_rate_hz: 20\n"
      // The loaded test machine delays the stream now and then (mpc_system_sim_loop.cpp).
      << "control:\n  supervisor: {ramp_time: 1.0, state_timeout: 0.2}\n";
  return path;
}

struct Observed {
  bool damping = false;
  double height = 0.0, up = 0.0;
};

Observed observe(const dds::RobotStateData& s) {
  Observed o;
  const motion::JointVector qd = s.v.tail<kNumJoints>();
  o.damping = true;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int knee = 3 * leg + 2;
    o.damping = o.damping && std::abs(s.tau[knee] + kSimDampingKd * qd[knee]) < 0.3;
  }
  o.height = s.q[2];
  o.up = Quat(s.q[6], s.q[3], s.q[4], s.q[5]).toRotationMatrix()(2, 2);
  return o;
}

TEST(FlightFault, KilledControllerMeansDampingAndARestartStandsTheRobotAgain) {
  dds::Participant participant;
  dds::Reader<mato_msg_RobotState> states(participant, dds::topics::robot_state);
  dds::Reader<mato_msg_ControllerStatus> status_reader(participant, dds::topics::controller_status);
  ChildProcess sim(MATO_SIM_EXECUTABLE,
                   {"--motion", kDeploy + "/motions/twisting_jump.yaml", "--clock", "realtime",
                    "--spawn", "standing", "--command-timeout", "0.1", "--log-level", "warn"});
  ASSERT_EQ(arm_sim(participant), "") << "mato-sim not armed";
  const std::string config = write_config();
  auto mpc = std::make_unique<ChildProcess>(
      MATO_MPC_EXECUTABLE, std::vector<std::string>{"--config", config, "--log-level", "warn"});

  Observed last;
  mato_msg_ControllerStatus status{};
  std::uint64_t statuses = 0;
  // Pumps the streams for `seconds`; `until` (may be empty) ends it early; returns its verdict.
  const auto pump = [&](double seconds, const std::function<bool()>& until) {
    const Nanoseconds end = monotonic_ns() + to_nanoseconds(seconds);
    while (monotonic_ns() < end) {
      for (auto& s : states.take_valid(64)) last = observe(dds::from_msg(s.data.get()));
      for (auto& s : status_reader.take(16)) {
        status = s.data.get();
        ++statuses;
      }
      if (until && until()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
  };
  const auto standing = [&] {
    return status.mode == mato_msg_CONTROLLER_STANDING && !last.damping && last.height > 0.23 &&
           last.up > 0.98;
  };

  // 1. The controller stands the robot (its ramp takes 1 s).
  pump(3.0, {});
  ASSERT_TRUE(standing()) << "mode " << status.mode << ", height " << last.height << ", damping "
                          << last.damping << ": " << dds::text_of(status.message);

  // 2. It dies without a word (no last damping command): the simulator damps on its own.
  mpc->send_signal(SIGKILL);
  const Nanoseconds killed = monotonic_ns();
  ASSERT_TRUE(pump(2.0, [&] { return last.damping; })) << "the simulator never went to damping";
  const double latency = to_seconds(monotonic_ns() - killed);
  std::printf(
      "mato-mpc killed: the simulator applies damping after %.0f ms (command timeout 100 ms)\n",
      1e3 * latency);
  EXPECT_LT(latency, 0.4);   // 0.1 s of sim time; the rest is this loaded machine's scheduling
  EXPECT_GT(latency, 0.05);  // and not before the timeout
  pump(1.0, {});
  EXPECT_TRUE(last.damping);
  const double sunk_to = last.height;
  mpc.reset();

  // 3. A new controller: it starts from the sunk joints and stands the robot up again.
  status = {};
  mpc = std::make_unique<ChildProcess>(
      MATO_MPC_EXECUTABLE, std::vector<std::string>{"--config", config, "--log-level", "warn"});
  const Nanoseconds restarted = monotonic_ns();
  const bool stood = pump(10.0, [&] { return standing(); });
  std::printf(
      "after 1 s of damping the base was at %.3f m; the restarted mato-mpc stood it up to %.3f m in %.1f s\n",
      sunk_to, last.height, to_seconds(monotonic_ns() - restarted));
  ASSERT_TRUE(stood) << "mode " << status.mode << ", height " << last.height << ": "
                     << dds::text_of(status.message);
  pump(1.0, {});
  EXPECT_TRUE(standing()) << dds::text_of(status.message);

  mpc->send_signal(SIGINT);
  EXPECT_EQ(mpc->wait_exit(10 * kSecond), 0);
  sim.send_signal(SIGINT);
  const auto summary = sim.read_line(10 * kSecond);
  std::printf("%s\n", summary ? summary->c_str() : "(no sim summary)");
  EXPECT_EQ(sim.wait_exit(10 * kSecond), 0);
}

}  // namespace
}  // namespace mato::test::flight
