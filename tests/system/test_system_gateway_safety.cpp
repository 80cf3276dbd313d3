// mato-gateway with the emulated spine (the ODE robot behind the same SPI bytes and VN-100
// packets) against this test over DDS: it comes up damping and drives the legs only once
// armed, commands stream in, the watchdog damps when they stop, a latched e-stop disables
// every leg until every writer that engaged it releases (and survives a gateway restart), bad
// samples are counted and dropped, and the process stops cleanly on SIGTERM.
#include <signal.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "gateway_test_support.hpp"
#include "mato/dds/dds.hpp"
#include "mato/model/robot_config.hpp"

namespace mato::test {
namespace {

using namespace mato::dds;

class GatewayUnderTest : public ::testing::Test {
 protected:
  GatewayUnderTest()
      : state_dir_(std::filesystem::temp_directory_path() /
                   ("mato_gateway_test_" + std::to_string(::getpid()) + "_" +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name())),
        commands_(participant_, topics::joint_command), estops_(participant_, topics::estop),
        arms_(participant_, topics::arm), status_(participant_, topics::gateway_status),
        states_(participant_, topics::robot_state) {
    const model::RobotConfig robot =
        model::load_robot_config(MATO_DEPLOY_DIR "/robots/mini_cheetah.yaml");
    for (int j = 0; j < kNumJoints; ++j) {
      stand_.q_des[j] = robot.standing_joints[static_cast<std::size_t>(j)];
      stand_.kp[j] = robot.kp[static_cast<std::size_t>(j % 3)];
      stand_.kd[j] = robot.kd[static_cast<std::size_t>(j % 3)];
    }
    stand_.leg_mode.fill(LegMode::Enabled);
    std::filesystem::remove_all(state_dir_);
    std::filesystem::create_directories(state_dir_);
    start_gateway();
  }
  ~GatewayUnderTest() override {
    stop_streaming();
    gateway_.reset();
    std::error_code ignored;
    std::filesystem::remove_all(state_dir_, ignored);
  }

  // The e-stop latch lives in the test's own directory, so that a restarted gateway finds it.
  void start_gateway() {
    gateway_ = std::make_unique<ChildProcess>(
        gateway_executable(),
        std::vector<std::string>{"--spine", "emulated", "--fifo-priority", "0", "--duration", "120",
                                 "--estop-file", (state_dir_ / "estop").string()});
  }

  // An operator's arm (or disarm): sent until the gateway says it is armed (the topic is
  // volatile, so a request before discovery would be lost).
  bool arm(bool on = true, Nanoseconds timeout = 10 * kSecond) {
    if (!arms_.wait_for_readers(1, 20 * kSecond)) return false;
    const Nanoseconds deadline = monotonic_ns() + timeout;
    while (monotonic_ns() < deadline) {
      mato_msg_ArmRequest msg{};
      msg.arm = on;
      assign(msg.source, "system_test", "source");
      assign(msg.reason, on ? "test arms" : "test disarms", "reason");
      arms_.publish(msg);
      if (wait_status([on](const mato_msg_GatewayStatus& s) { return s.armed == on && !s.stopped; },
                      300'000'000))
        return true;
    }
    return false;
  }

  // A 500 Hz command stream from a thread, as mato-mpc would send it.
  void start_streaming() {
    streaming_ = true;
    streamer_ = std::thread([this] {
      Nanoseconds next = monotonic_ns();
      while (streaming_) {
        mato_msg_JointCommand msg = to_msg(stand_);
        {
          std::lock_guard lock(writer_mutex_);
          commands_.publish(msg);
        }
        next += 2'000'000;
        while (monotonic_ns() < next) std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    });
  }
  void stop_streaming() {
    streaming_ = false;
    if (streamer_.joinable()) streamer_.join();
  }
  void publish_command(mato_msg_JointCommand msg) {
    std::lock_guard lock(writer_mutex_);
    commands_.publish(msg);
  }

  void estop(bool engaged) {
    mato_msg_EStop msg{};
    assign(msg.source, "system_test", "source");
    msg.engaged = engaged;
    assign(msg.reason, engaged ? "test engages" : "test clears", "reason");
    estops_.publish(msg);
  }

  // The first GatewayStatus (from now) that satisfies `pred`, within `timeout`.
  std::optional<mato_msg_GatewayStatus> wait_status(
      const std::function<bool(const mato_msg_GatewayStatus&)>& pred, Nanoseconds timeout) {
    const Nanoseconds deadline = monotonic_ns() + timeout;
    while (monotonic_ns() < deadline) {
      status_.wait_for_data(50'000'000);
      for (auto& received : status_.take_valid()) {
        last_status_ = received.data.get();
        if (pred(*last_status_)) return last_status_;
      }
    }
    return std::nullopt;
  }
  std::optional<mato_msg_GatewayStatus> wait_mode(mato_msg_GatewayMode mode,
                                                  Nanoseconds timeout = 20 * kSecond) {
    return wait_status([mode](const mato_msg_GatewayStatus& s) { return s.mode == mode; }, timeout);
  }
  std::optional<mato_msg_RobotState> latest_state(Nanoseconds timeout = 5 * kSecond) {
    std::optional<mato_msg_RobotState> latest;
    const Nanoseconds deadline = monotonic_ns() + timeout;
    while (!latest && monotonic_ns() < deadline) {
      states_.wait_for_data(50'000'000);
      for (auto& received : states_.take_valid(64)) latest = received.data.get();
    }
    return latest;
  }

  std::filesystem::path state_dir_;
  std::unique_ptr<ChildProcess> gateway_;
  Participant participant_;
  Writer<mato_msg_JointCommand> commands_;
  Writer<mato_msg_EStop> estops_;
  Writer<mato_msg_ArmRequest> arms_;
  Reader<mato_msg_GatewayStatus> status_;
  Reader<mato_msg_RobotState> states_;
  JointCommandData stand_;
  std::optional<mato_msg_GatewayStatus> last_status_;
  std::mutex writer_mutex_;
  std::atomic<bool> streaming_{false};
  std::thread streamer_;
};

const char* mode_name(mato_msg_GatewayMode mode) {
  static const char* names[] = {"DISABLED", "RUNNING", "DAMPING", "ESTOPPED", "FAULT"};
  return names[static_cast<int>(mode)];
}

TEST_F(GatewayUnderTest, WatchdogEStopAndBadSamplesEndToEnd) {
  // Starts disarmed (damping), and publishes its state and status; the commands streaming
  // drive the legs once an operator arms.
  auto status = wait_mode(mato_msg_GATEWAY_DAMPING, 60 * kSecond);
  ASSERT_TRUE(status) << "no DAMPING status from mato-gateway";
  EXPECT_FALSE(status->armed);
  EXPECT_TRUE(status->faults & mato_msg_GATEWAY_FAULT_NOT_ARMED) << text_of(status->message);
  for (bool enabled : status->leg_enabled) EXPECT_TRUE(enabled);  // damping drives the legs
  ASSERT_TRUE(commands_.wait_for_readers(1, 20 * kSecond));
  auto state = latest_state();
  ASSERT_TRUE(state) << "no RobotState";

  // Commands stream in, armed: running, every leg enabled, the base estimated from legs and IMU.
  start_streaming();
  ASSERT_TRUE(arm()) << "never armed";
  status = wait_mode(mato_msg_GATEWAY_RUNNING);
  ASSERT_TRUE(status) << "never RUNNING; last "
                      << (last_status_ ? mode_name(last_status_->mode) : "none") << " "
                      << (last_status_ ? text_of(last_status_->message) : "");
  for (bool enabled : status->leg_enabled) EXPECT_TRUE(enabled);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // past the soft start
  state = latest_state();
  ASSERT_TRUE(state);
  EXPECT_EQ(state->base_source, mato_msg_BASE_ESTIMATED);
  EXPECT_GT(std::abs(state->joints.effort[2]), 0.1) << "a standing knee carries load";
  EXPECT_TRUE(status->imu_ok);
  // Foot forces estimated from the joint torques: standing, they carry the robot's weight
  // (8.9 kg; legs' own weight and the estimate's quasi-static assumption within 25 %).
  EXPECT_EQ(state->foot_force_source, mato_msg_FORCE_ESTIMATED);
  double vertical = 0.0;
  for (const auto& f : state->foot_force) vertical += f[2];
  EXPECT_NEAR(vertical, 8.9 * 9.81, 0.25 * 8.9 * 9.81)
      << "sum of the estimated vertical foot forces";
  const std::int64_t loop_time = state->sim_time_ns;
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  state = latest_state();
  ASSERT_TRUE(state);
  EXPECT_GT(state->sim_time_ns, loop_time + 50'000'000)
      << "RobotState.sim_time_ns follows the loop's clock";
  std::cout << "standing: estimated vertical foot forces sum to " << vertical << " N\n";

  // Silence: the watchdog damps and counts one timeout.
  stop_streaming();
  // (A late emulated-spine reply on a loaded machine damps too, with NO_JOINT_STATE: not this.)
  status = wait_status(
      [](const mato_msg_GatewayStatus& s) {
        return s.mode == mato_msg_GATEWAY_DAMPING &&
               (s.faults & mato_msg_GATEWAY_FAULT_COMMAND_TIMEOUT);
      },
      5 * kSecond);
  ASSERT_TRUE(status) << "no DAMPING after the commands stopped";
  EXPECT_EQ(status->command_timeouts, 1u);
  EXPECT_GE(status->last_command_age_ns, 20'000'000) << "damped before the 20 ms timeout";
  EXPECT_TRUE(status->faults & mato_msg_GATEWAY_FAULT_COMMAND_TIMEOUT) << text_of(status->message);
  EXPECT_NE(std::string(text_of(status->message)).find("command_timeout"), std::string::npos)
      << text_of(status->message);
  EXPECT_GT(status->loop_cycles, 0u) << "loop timing over the status window";
  EXPECT_GE(status->loop_latency_max_ns, status->loop_latency_mean_ns);
  EXPECT_GE(status->loop_work_max_ns, status->loop_work_mean_ns);
  for (bool enabled : status->leg_enabled) EXPECT_TRUE(enabled);  // damping drives the legs
  std::cout << "watchdog: damping at command age " << status->last_command_age_ns / 1e6 << " ms\n";

  // Commands again: running again.
  start_streaming();
  ASSERT_TRUE(wait_mode(mato_msg_GATEWAY_RUNNING));

  // E-stop: every leg off at once, and it stays off while commands keep coming.
  estop(true);
  status = wait_mode(mato_msg_GATEWAY_ESTOPPED, 5 * kSecond);
  ASSERT_TRUE(status) << "no ESTOPPED";
  EXPECT_TRUE(status->faults & mato_msg_GATEWAY_FAULT_ESTOP);
  for (bool enabled : status->leg_enabled) EXPECT_FALSE(enabled);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  state = latest_state();
  ASSERT_TRUE(state);
  for (double effort : state->joints.effort) EXPECT_EQ(effort, 0.0);  // disabled legs: no torque
  status = wait_status([](const mato_msg_GatewayStatus&) { return true; }, 5 * kSecond);
  ASSERT_TRUE(status);
  EXPECT_EQ(status->mode, mato_msg_GATEWAY_ESTOPPED) << "the e-stop did not latch";

  // Cleared: damping (the e-stop disarmed the gateway) until an arm, then running on the
  // commands that keep streaming.
  estop(false);
  status = wait_mode(mato_msg_GATEWAY_DAMPING, 10 * kSecond);
  ASSERT_TRUE(status) << "not DAMPING after the e-stop was cleared";
  EXPECT_FALSE(status->armed);
  ASSERT_TRUE(arm());
  status = wait_mode(mato_msg_GATEWAY_RUNNING, 10 * kSecond);
  ASSERT_TRUE(status) << "not RUNNING after the e-stop was cleared and the gateway armed";
  EXPECT_EQ(status->estops, 1u);
  EXPECT_FALSE(status->faults & mato_msg_GATEWAY_FAULT_ESTOP);

  // A NaN command is dropped and counted; the service carries on.
  stop_streaming();
  mato_msg_JointCommand nan = to_msg(stand_);
  nan.kp[3] = std::numeric_limits<double>::quiet_NaN();
  publish_command(nan);
  const std::uint64_t accepted = last_status_->commands_accepted;
  // The emulated spine's socket transfer can time out when the machine is loaded (a counted
  // transfer error, as a real bus glitch would be); what the NaN must not cause is a new one.
  const std::uint64_t transfer_errors_before = last_status_->spi_transfer_errors;
  status = wait_status([](const mato_msg_GatewayStatus& s) { return s.commands_rejected == 1; },
                       5 * kSecond);
  ASSERT_TRUE(status) << "the NaN command was not counted: "
                      << (last_status_ ? text_of(last_status_->message) : "");
  EXPECT_EQ(status->spi_checksum_errors, 0u);
  EXPECT_EQ(status->spi_invalid_replies, 0u);
  EXPECT_EQ(status->spi_transfer_errors, transfer_errors_before);
  EXPECT_GE(status->commands_accepted, accepted);

  // SIGTERM: a final status, exit 0.
  gateway_->send_signal(SIGTERM);
  status = wait_status([](const mato_msg_GatewayStatus& s) { return s.stopped; }, 10 * kSecond);
  ASSERT_TRUE(status) << "no final status";
  EXPECT_EQ(status->mode, mato_msg_GATEWAY_DISABLED);
  for (bool enabled : status->leg_enabled) EXPECT_FALSE(enabled) << "the legs are left off";
  EXPECT_EQ(gateway_->wait_exit(20 * kSecond), 0);
  std::cout << "last status: " << (last_status_ ? text_of(last_status_->message) : "") << "\n";
}

// A second writer streams NaN commands, each right after a good one from the first. A bad
// sample must never displace the good one in the gateway's keep-last reader: no command
// timeout, no damping, while the NaNs are counted.
TEST_F(GatewayUnderTest, NanStreamBesideAGoodOneNeverCausesDamping) {
  ASSERT_TRUE(wait_mode(mato_msg_GATEWAY_DAMPING, 60 * kSecond)) << "no status from mato-gateway";
  ASSERT_TRUE(arm());
  Writer<mato_msg_JointCommand> bad_writer(participant_, topics::joint_command);
  ASSERT_TRUE(commands_.wait_for_readers(1, 20 * kSecond));
  ASSERT_TRUE(bad_writer.wait_for_readers(1, 20 * kSecond));
  mato_msg_JointCommand nan = to_msg(stand_);
  nan.kp[3] = std::numeric_limits<double>::quiet_NaN();
  std::atomic<bool> streaming{true};
  std::thread both([&] {
    Nanoseconds next = monotonic_ns();
    while (streaming) {
      mato_msg_JointCommand good = to_msg(stand_);
      mato_msg_JointCommand bad = nan;
      commands_.publish(good);
      bad_writer.publish(bad);
      next += 2'000'000;
      while (monotonic_ns() < next) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });
  auto status = wait_mode(mato_msg_GATEWAY_RUNNING);
  EXPECT_TRUE(status) << "never RUNNING; last "
                      << (last_status_ ? mode_name(last_status_->mode) : "none") << " "
                      << (last_status_ ? text_of(last_status_->message) : "");
  // Three seconds of both streams: every status RUNNING, no timeout, the NaNs counted.
  const Nanoseconds until = monotonic_ns() + 3 * kSecond;
  std::uint64_t non_running = 0;
  while (status && monotonic_ns() < until) {
    status = wait_status([](const mato_msg_GatewayStatus&) { return true; }, 2 * kSecond);
    if (status && status->mode != mato_msg_GATEWAY_RUNNING) ++non_running;
  }
  streaming = false;
  both.join();
  ASSERT_TRUE(last_status_);
  EXPECT_EQ(non_running, 0u) << text_of(last_status_->message);
  EXPECT_EQ(last_status_->command_timeouts, 0u) << text_of(last_status_->message);
  EXPECT_GT(last_status_->commands_rejected, 100u) << "the NaN samples are counted";
  EXPECT_GT(last_status_->commands_accepted, 1000u);
}

// Statuses seen over a stretch of time, how many were not the expected mode, the last message.
struct Held {
  std::uint64_t statuses = 0;
  std::uint64_t other = 0;
  std::string last;
};

// Commands streaming since start, but no arm: the legs are damped, never driven.
TEST_F(GatewayUnderTest, ComesUpDampingAndDrivesTheLegsOnlyOnceArmed) {
  ASSERT_TRUE(commands_.wait_for_readers(1, 60 * kSecond));
  start_streaming();
  ASSERT_TRUE(wait_mode(mato_msg_GATEWAY_DAMPING, 60 * kSecond)) << "no status from mato-gateway";
  Held held;
  const Nanoseconds until = monotonic_ns() + 2 * kSecond;
  while (monotonic_ns() < until) {
    auto status = wait_status([](const mato_msg_GatewayStatus&) { return true; }, kSecond);
    if (!status) continue;
    ++held.statuses;
    if (status->mode != mato_msg_GATEWAY_DAMPING ||
        !(status->faults & mato_msg_GATEWAY_FAULT_NOT_ARMED))
      ++held.other;
    held.last = text_of(status->message);
  }
  EXPECT_GT(held.statuses, 10u);
  EXPECT_EQ(held.other, 0u) << "the legs were driven before an arm: " << held.last;
  ASSERT_TRUE(arm());
  auto status = wait_mode(mato_msg_GATEWAY_RUNNING, 10 * kSecond);
  ASSERT_TRUE(status) << "armed, commands streaming, not RUNNING: "
                      << (last_status_ ? text_of(last_status_->message) : "");
  EXPECT_TRUE(status->armed);
  std::cout << "disarmed for 2 s under a 500 Hz command stream: " << held.statuses
            << " statuses, all DAMPING\n";
}

// A second participant writing source "operator", engaged false, does not release what the
// operator's own writer engaged and still says is engaged.
TEST_F(GatewayUnderTest, ASecondWriterWithTheOperatorsNameCannotReleaseTheEStop) {
  ASSERT_TRUE(wait_mode(mato_msg_GATEWAY_DAMPING, 60 * kSecond)) << "no status from mato-gateway";
  ASSERT_TRUE(arm());
  ASSERT_TRUE(commands_.wait_for_readers(1, 20 * kSecond));
  start_streaming();
  ASSERT_TRUE(wait_mode(mato_msg_GATEWAY_RUNNING));
  auto say = [](Writer<mato_msg_EStop>& writer, bool engaged) {
    mato_msg_EStop msg{};
    assign(msg.source, "operator", "source");
    msg.engaged = engaged;
    assign(msg.reason, engaged ? "operator stops" : "someone else releases", "reason");
    writer.publish(msg);
  };
  Participant intruder_participant;
  Writer<mato_msg_EStop> intruder(intruder_participant, topics::estop);
  ASSERT_TRUE(intruder.wait_for_readers(1, 20 * kSecond));
  say(estops_, true);
  ASSERT_TRUE(wait_mode(mato_msg_GATEWAY_ESTOPPED, 5 * kSecond));
  say(intruder, false);
  Held held;
  const Nanoseconds until = monotonic_ns() + kSecond + kSecond / 2;
  while (monotonic_ns() < until) {
    auto status = wait_status([](const mato_msg_GatewayStatus&) { return true; }, kSecond);
    if (!status) continue;
    ++held.statuses;
    if (status->mode != mato_msg_GATEWAY_ESTOPPED) ++held.other;
    held.last = text_of(status->message);
  }
  EXPECT_GT(held.statuses, 5u);
  EXPECT_EQ(held.other, 0u) << "released by a writer that did not engage it: " << held.last;
  EXPECT_NE(held.last.find("operator"), std::string::npos)
      << "the status names who holds the e-stop: " << held.last;
  // An arm is refused while latched.
  mato_msg_ArmRequest msg{};
  msg.arm = true;
  assign(msg.source, "system_test", "source");
  arms_.publish(msg);
  auto status =
      wait_status([](const mato_msg_GatewayStatus& s) { return s.arm_refusals >= 1; }, 5 * kSecond);
  ASSERT_TRUE(status) << "the arm while e-stopped was not refused";
  EXPECT_EQ(status->mode, mato_msg_GATEWAY_ESTOPPED);
  // The operator's own release: released, disarmed (damping) until armed again.
  say(estops_, false);
  status = wait_mode(mato_msg_GATEWAY_DAMPING, 5 * kSecond);
  ASSERT_TRUE(status) << "the operator's release did not release";
  EXPECT_FALSE(status->armed);
  ASSERT_TRUE(arm());
  EXPECT_TRUE(wait_mode(mato_msg_GATEWAY_RUNNING, 10 * kSecond));
}

// The latch is persisted: the gateway stopped while e-stopped (the engaging writer gone with
// it) comes up e-stopped, refuses to arm, and ignores the commands still arriving, until a
// release of that source.
TEST_F(GatewayUnderTest, TheEStopLatchSurvivesAGatewayRestart) {
  ASSERT_TRUE(wait_mode(mato_msg_GATEWAY_DAMPING, 60 * kSecond)) << "no status from mato-gateway";
  ASSERT_TRUE(arm());
  ASSERT_TRUE(commands_.wait_for_readers(1, 20 * kSecond));
  start_streaming();
  ASSERT_TRUE(wait_mode(mato_msg_GATEWAY_RUNNING));
  {
    Participant operator_participant;
    Writer<mato_msg_EStop> operator_writer(operator_participant, topics::estop);
    ASSERT_TRUE(operator_writer.wait_for_readers(1, 20 * kSecond));
    mato_msg_EStop msg{};
    assign(msg.source, "operator", "source");
    msg.engaged = true;
    assign(msg.reason, "operator stops", "reason");
    operator_writer.publish(msg);
    ASSERT_TRUE(wait_mode(mato_msg_GATEWAY_ESTOPPED, 5 * kSecond));
    gateway_->send_signal(SIGTERM);
    ASSERT_EQ(gateway_->wait_exit(20 * kSecond), 0);
  }  // the operator's writer is gone: nothing re-sends the engagement
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  while (!status_.take_valid(64).empty()) {
  }
  start_gateway();  // the command stream goes on
  auto status =
      wait_status([](const mato_msg_GatewayStatus& s) { return !s.stopped; }, 60 * kSecond);
  ASSERT_TRUE(status) << "no status from the restarted gateway";
  const Nanoseconds first = monotonic_ns();
  EXPECT_EQ(status->mode, mato_msg_GATEWAY_ESTOPPED)
      << "the restart forgot the latch: " << text_of(status->message);
  mato_msg_ArmRequest arm_msg{};
  arm_msg.arm = true;
  assign(arm_msg.source, "system_test", "source");
  ASSERT_TRUE(arms_.wait_for_readers(1, 20 * kSecond));
  arms_.publish(arm_msg);
  Held held;
  while (monotonic_ns() < first + 2 * kSecond) {
    status = wait_status([](const mato_msg_GatewayStatus&) { return true; }, kSecond);
    if (!status) continue;
    ++held.statuses;
    if (status->mode != mato_msg_GATEWAY_ESTOPPED) ++held.other;
    for (bool enabled : status->leg_enabled) EXPECT_FALSE(enabled);
    held.last = text_of(status->message);
  }
  EXPECT_GT(held.statuses, 5u);
  EXPECT_EQ(held.other, 0u) << "the restarted gateway left the e-stop: " << held.last;
  ASSERT_TRUE(last_status_);
  EXPECT_GE(last_status_->arm_refusals, 1u) << "arming a restored latch must be refused";
  // The operator, back, releases by name from a new writer: damping, then an arm drives.
  mato_msg_EStop release{};
  assign(release.source, "operator", "source");
  release.engaged = false;
  assign(release.reason, "operator releases after the restart", "reason");
  estops_.publish(release);
  ASSERT_TRUE(wait_mode(mato_msg_GATEWAY_DAMPING, 5 * kSecond))
      << "the release of the restored latch did not release";
  ASSERT_TRUE(arm());
  EXPECT_TRUE(wait_mode(mato_msg_GATEWAY_RUNNING, 10 * kSecond));
}

// The operator's command line: `mato estop engage` (its writer gone once it exits, the latch
// stays), `mato arm` refused while latched, `mato estop release` from another process releases
// it by name, `mato arm` drives the legs, `mato status` shows the gateway.
TEST_F(GatewayUnderTest, TheCommandLineEngagesReleasesArmsAndShowsStatus) {
  ASSERT_TRUE(wait_mode(mato_msg_GATEWAY_DAMPING, 60 * kSecond)) << "no status from mato-gateway";
  ASSERT_TRUE(commands_.wait_for_readers(1, 20 * kSecond));
  start_streaming();
  const auto mato = [](std::vector<std::string> args) {
    ChildProcess cli(MATO_CLI_EXECUTABLE, args);
    std::string out;
    while (auto line = cli.read_line(30 * kSecond)) out += *line + "\n";
    return std::make_pair(cli.wait_exit(30 * kSecond).value_or(-1), out);
  };
  auto [armed, arm_text] = mato({"arm", "--timeout", "10"});
  ASSERT_EQ(armed, 0) << arm_text;
  ASSERT_TRUE(wait_mode(mato_msg_GATEWAY_RUNNING, 10 * kSecond));
  auto [engaged, engage_text] = mato({"estop", "engage", "--reason", "system test"});
  ASSERT_EQ(engaged, 0) << engage_text;
  EXPECT_NE(engage_text.find("ENGAGED"), std::string::npos) << engage_text;
  ASSERT_TRUE(wait_mode(mato_msg_GATEWAY_ESTOPPED, 5 * kSecond));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the engaging writer is gone now
  auto status = wait_status([](const mato_msg_GatewayStatus&) { return true; }, 2 * kSecond);
  ASSERT_TRUE(status);
  EXPECT_EQ(status->mode, mato_msg_GATEWAY_ESTOPPED) << "the e-stop went with its writer";
  auto [refused, refused_text] = mato({"arm", "--timeout", "5"});
  EXPECT_EQ(refused, 1) << "arming while e-stopped: " << refused_text;
  auto [released, release_text] = mato({"estop", "release"});
  ASSERT_EQ(released, 0) << release_text;
  ASSERT_TRUE(wait_mode(mato_msg_GATEWAY_DAMPING, 5 * kSecond))
      << "mato estop release did not release";
  auto [shown, status_text] = mato({"status", "--wait", "1"});
  EXPECT_EQ(shown, 0) << status_text;
  EXPECT_NE(status_text.find("mato-gateway  damping, NOT ARMED"), std::string::npos) << status_text;
  auto [rearmed, rearm_text] = mato({"arm"});
  ASSERT_EQ(rearmed, 0) << rearm_text;
  EXPECT_TRUE(wait_mode(mato_msg_GATEWAY_RUNNING, 10 * kSecond));
  std::cout << "mato status:\n" << status_text;
}

}  // namespace
}  // namespace mato::test
