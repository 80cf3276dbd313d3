// mato-sim in real time with a controller that dies and comes back (what the whole system does
// when mato-mpc is killed and restarted): while commands stream the robot stands; once they
// stop, the drives fall to damping within the command timeout of sim time (SimStatus and the
// torques in RobotState say so); when a new stream starts, it stands up again.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <limits>
#include <mutex>
#include <thread>

#include "sim_arming.hpp"
#include "sim_test_support.hpp"

namespace mato::test {
namespace {

constexpr double kCommandTimeout = 0.05;  // s of sim time

// A 500 Hz stream of one standing command from a thread, as mato-mpc would send it.
class CommandStream {
 public:
  explicit CommandStream(const dds::Participant& participant)
      : writer_(participant, dds::topics::joint_command) {
    command_.q_des = sim_standing_joints();
    command_.kp.setConstant(80.0);
    command_.kd.setConstant(2.0);
    command_.leg_mode.fill(LegMode::Enabled);
  }
  ~CommandStream() { stop(); }
  bool connect(Nanoseconds timeout) { return writer_.wait_for_readers(1, timeout); }
  void start() {
    running_ = true;
    thread_ = std::thread([this] {
      Nanoseconds next = monotonic_ns();
      while (running_) {
        mato_msg_JointCommand msg = dds::to_msg(command_);
        writer_.publish(msg);
        next += 2'000'000;
        while (running_ && monotonic_ns() < next)
          std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    });
  }
  void stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }
  // Stops the stream with one last, recognisable command: no gains, tau_ff = last_torque(), so
  // that RobotState.effort shows exactly when it came into force.
  void stop_with_last_command() {
    stop();
    dds::JointCommandData last = command_;
    last.kp.setZero();
    last.kd.setZero();
    last.tau_ff = last_torque();
    mato_msg_JointCommand msg = dds::to_msg(last);
    writer_.publish(msg);
  }
  static motion::JointVector last_torque() { return motion::JointVector::LinSpaced(0.25, 3.0); }

 private:
  dds::Writer<mato_msg_JointCommand> writer_;
  dds::JointCommandData command_;
  std::atomic<bool> running_{false};
  std::thread thread_;
};

// tau = -kd qd with kd = 1 N m s/rad at the start of the step; the state shows qd at its end.
bool damping(const dds::RobotStateData& s) {
  return s.tau.cwiseAbs().maxCoeff() <= 1.5 * s.v.tail<kNumJoints>().cwiseAbs().maxCoeff() + 0.05;
}

TEST(SimSystemWatchdog, ControllerDiesDrivesDampControllerReturnsRobotStands) {
  ChildProcess sim(MATO_SIM_EXECUTABLE,
                   {"--motion", kSimMotion, "--clock", "realtime", "--spawn", "standing",
                    "--command-timeout", std::to_string(kCommandTimeout), "--log-level", "warn"});
  dds::Participant participant;
  SimOperator op(participant);
  dds::Reader<mato_msg_RobotState> states(participant, dds::topics::robot_state);
  CommandStream stream(participant);
  ASSERT_TRUE(op.connect(20 * kSecond)) << "mato-sim did not appear";
  ASSERT_EQ(arm_sim(participant), "");
  ASSERT_TRUE(stream.connect(20 * kSecond));
  ASSERT_TRUE(states.wait_for_writers(1, 20 * kSecond));
  std::optional<dds::RobotStateData> latest;
  const auto drain = [&] {
    for (auto& received : states.take_valid(64)) latest = dds::from_msg(received.data.get());
  };

  stream.start();
  auto status =
      op.wait([](const mato_msg_SimStatus& s) { return s.commands_accepted > 100; }, 30 * kSecond);
  ASSERT_TRUE(status) << "commands did not arrive";
  EXPECT_EQ(status->drives, mato_msg_SIM_DRIVES_COMMAND);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // settled on its feet
  drain();
  ASSERT_TRUE(latest);
  const double standing_height = latest->q[2];
  ASSERT_FALSE(damping(*latest)) << "standing needs torque";

  // The controller dies (its last command recognisable by its torques).
  stream.stop_with_last_command();
  // Each change is seen at the first state that shows it; it happened after the state before
  // that one (states can be lost on the best-effort topic when the machine is loaded).
  std::optional<Nanoseconds> last_in_force, damped_at, before_in_force, before_damped;
  std::optional<Nanoseconds> previous = latest->sim_time;  // the newest state before the stop
  double lowest = standing_height;
  const Nanoseconds deadline = monotonic_ns() + 20 * kSecond;
  while (!damped_at && monotonic_ns() < deadline) {
    states.wait_for_data(10'000'000);
    for (auto& received : states.take_valid(64)) {
      const dds::RobotStateData s = dds::from_msg(received.data.get());
      if (!last_in_force && s.tau == CommandStream::last_torque()) {
        last_in_force = s.sim_time;
        before_in_force = previous;
      }
      // The last command holds (tau exactly its feed-forward) until the drives change over.
      if (last_in_force && !damped_at && s.tau != CommandStream::last_torque()) {
        damped_at = s.sim_time;
        before_damped = previous;
        EXPECT_TRUE(damping(s)) << "after the last command, damping";
      }
      previous = s.sim_time;
      lowest = std::min(lowest, s.q[2]);
      latest = s;
    }
  }
  ASSERT_TRUE(last_in_force) << "the last command never showed in the torques";
  ASSERT_TRUE(damped_at) << "the drives never damped after the commands stopped";
  ASSERT_TRUE(before_in_force && before_damped) << "no state before the changes";
  const double after = to_seconds(*damped_at - *last_in_force);
  // What the states seen allow: the command came into force after before_in_force and damping
  // began after before_damped.
  const double shortest = to_seconds(*before_damped - *last_in_force);
  const double longest = to_seconds(*damped_at - *before_in_force);
  std::printf(
      "damping %.3f s of sim time after the last command came into force (seen: between %.3f and %.3f s; "
      "timeout %.3f s)\n",
      after, shortest, longest, kCommandTimeout);
  // Exactly the timeout, to a step (the command counts from the step before it shows).
  constexpr double kStep = 0.001;
  EXPECT_GE(kCommandTimeout, shortest - kStep);
  EXPECT_LE(kCommandTimeout, longest + kStep);
  EXPECT_LE(longest - shortest, 0.02) << "too many states lost to judge the timeout";
  status =
      op.wait([](const mato_msg_SimStatus& s) { return s.drives == mato_msg_SIM_DRIVES_DAMPING; },
              10 * kSecond);
  ASSERT_TRUE(status);
  EXPECT_TRUE(status->command_timed_out);
  EXPECT_EQ(status->command_timeouts, 1u);

  // A new controller: commands again, the robot stands up again.
  CommandStream second(participant);
  ASSERT_TRUE(second.connect(20 * kSecond));
  second.start();
  status =
      op.wait([](const mato_msg_SimStatus& s) { return s.drives == mato_msg_SIM_DRIVES_COMMAND; },
              10 * kSecond);
  ASSERT_TRUE(status) << "the drives did not follow the new controller";
  const Nanoseconds resumed = latest->sim_time;
  while (monotonic_ns() < deadline + 20 * kSecond && latest->sim_time < resumed + 1'500'000'000) {
    states.wait_for_data(10'000'000);
    for (auto& received : states.take_valid(64)) {
      latest = dds::from_msg(received.data.get());
      lowest = std::min(lowest, latest->q[2]);
    }
  }
  std::printf("base height standing %.4f m, lowest %.4f m, 1.5 s after the new controller %.4f m\n",
              standing_height, lowest, latest->q[2]);
  EXPECT_NEAR(latest->q[2], standing_height, 0.01) << "standing again";
  EXPECT_FALSE(damping(*latest));

  const auto summary = stop_sim(sim);  // while the stream still runs: no second timeout
  second.stop();
  EXPECT_EQ(summary.at("timeouts"), "1");
  std::printf("summary: rtf %s, overruns %s\n", summary.at("rtf").c_str(),
              summary.at("overruns").c_str());
}

// A second writer streams NaN commands, each right after a good one from the first: in real
// time the bad samples must never displace the good ones in mato-sim's keep-last reader, so
// the drives stay on the commands and no timeout is counted.
TEST(SimSystemWatchdog, NanStreamBesideAGoodOneNeverTimesOut) {
  ChildProcess sim(MATO_SIM_EXECUTABLE,
                   {"--motion", kSimMotion, "--clock", "realtime", "--spawn", "standing",
                    "--command-timeout", std::to_string(kCommandTimeout), "--log-level", "warn"});
  dds::Participant participant;
  SimOperator op(participant);
  dds::Writer<mato_msg_JointCommand> good(participant, dds::topics::joint_command);
  dds::Writer<mato_msg_JointCommand> bad(participant, dds::topics::joint_command);
  ASSERT_TRUE(op.connect(20 * kSecond)) << "mato-sim did not appear";
  ASSERT_EQ(arm_sim(participant), "");
  ASSERT_TRUE(good.wait_for_readers(1, 20 * kSecond));
  ASSERT_TRUE(bad.wait_for_readers(1, 20 * kSecond));
  dds::JointCommandData command;
  command.q_des = sim_standing_joints();
  command.kp.setConstant(80.0);
  command.kd.setConstant(2.0);
  command.leg_mode.fill(LegMode::Enabled);
  std::atomic<bool> running{true};
  std::thread both([&] {
    Nanoseconds next = monotonic_ns();
    while (running) {
      mato_msg_JointCommand msg = dds::to_msg(command);
      good.publish(msg);
      msg.kd[5] = std::numeric_limits<double>::quiet_NaN();
      bad.publish(msg);
      next += 2'000'000;
      while (running && monotonic_ns() < next)
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });
  auto status =
      op.wait([](const mato_msg_SimStatus& s) { return s.commands_accepted > 100; }, 30 * kSecond);
  EXPECT_TRUE(status) << "commands did not arrive";
  std::this_thread::sleep_for(std::chrono::seconds(2));
  status = op.wait([](const mato_msg_SimStatus&) { return true; }, 10 * kSecond);
  running = false;
  both.join();
  ASSERT_TRUE(status);
  EXPECT_EQ(status->command_timeouts, 0u) << dds::text_of(status->message);
  EXPECT_EQ(status->drives, mato_msg_SIM_DRIVES_COMMAND);
  EXPECT_GT(status->commands_rejected, 100u) << "the NaN samples are counted";
}

}  // namespace
}  // namespace mato::test
