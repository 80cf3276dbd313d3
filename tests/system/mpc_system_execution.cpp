// Starting and aborting a plan over DDS (mato/execution_request): mato-mpc with auto_start off
// holds a plan it received at its first pose until a start for that plan (or for "any", id 0)
// arrives, and an abort ramps the robot back to its stand. Which plan runs is read from the
// commands themselves (JointCommand.plan_id is the plan being tracked, 0 otherwise). mato-sim
// and mato-mpc run on the lock-step clock.
#include <gtest/gtest.h>

#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "child_process.hpp"
#include "mato/dds/convert_execution.hpp"
#include "mato/dds/dds.hpp"
#include "mpc_execution_support.hpp"
#include "sim_arming.hpp"
#include "system_test_env.hpp"
#include "test_support.hpp"

namespace mato::test {
namespace {

const std::string kDeploy = MATO_DEPLOY_DIR;
constexpr std::uint64_t kPlan = 7;

std::string write_config(const std::string& health = "sim") {
  return write_execution_config("mpc_system_execution_" + health, health);
}

struct Commands {
  std::uint64_t count = 0;         // commands seen
  std::uint64_t last_plan_id = 0;  // of the newest
  std::uint64_t tracking = 0;      // commands that tracked kPlan
};

TEST(MpcSystemExecution, PlansStartAndAbortOnRequest) {
  const model::Robot& robot = control::testing::mini_cheetah();
  dds::Participant participant;
  dds::Writer<mato_msg_Trajectory> plans(participant, dds::topics::trajectory);
  dds::Writer<mato_msg_ExecutionRequest> requests(participant, dds::topics::execution_request);
  dds::Reader<mato_msg_JointCommand> command_reader(participant, dds::topics::joint_command,
                                                    dds::profiles::command.with_history_depth(0));
  dds::Reader<mato_msg_ControllerStatus> status_reader(participant, dds::topics::controller_status);
  // A 40 s standing plan (knots every 50 ms) at the robot's stand: long enough that only an abort
  // ends it here.
  const motion::Trajectory plan = control::testing::standing_trajectory(
      robot, control::testing::standing_configuration(robot), 40.0, 0.05);
  dds::Sample<mato_msg_Trajectory> msg = dds::to_msg(plan, kPlan, robot.config.joint_order());
  plans.publish(msg);

  ChildProcess sim(MATO_SIM_EXECUTABLE,
                   {"--motion", kDeploy + "/motions/twisting_jump.yaml", "--clock", "lockstep",
                    "--spawn", "standing", "--log-level", "warn"});
  ASSERT_EQ(arm_sim(participant), "") << "mato-sim not armed";
  ChildProcess mpc(MATO_MPC_EXECUTABLE, {"--config", write_config(), "--log-level", "warn"});
  Commands c;
  mato_msg_ControllerStatus status{};
  const auto pump = [&](double seconds) {
    const Nanoseconds end = monotonic_ns() + to_nanoseconds(seconds);
    while (monotonic_ns() < end) {
      for (auto& s : command_reader.take(512)) {
        ++c.count;
        c.last_plan_id = s.data->plan_id;
        if (s.data->plan_id == kPlan) ++c.tracking;
      }
      for (auto& s : status_reader.take(16)) status = s.data.get();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  };
  const auto request = [&](dds::ExecutionCommand command, std::uint64_t id) {
    mato_msg_ExecutionRequest r =
        dds::to_msg(dds::ExecutionRequestData{command, id, "mpc_system_execution"});
    requests.publish(r);
  };
  ASSERT_TRUE(requests.wait_for_readers(1, 10 * kSecond));

  // Received, settled at its first pose (ramp 0.5 s + settle 0.2 s of controller time), not
  // started.
  pump(3.0);
  ASSERT_GT(c.count, 500u) << "the closed loop did not run";
  EXPECT_EQ(c.tracking, 0u);
  EXPECT_EQ(status.mode, mato_msg_CONTROLLER_STANDING) << dds::text_of(status.message);
  EXPECT_EQ(status.plan_id, kPlan);  // waiting
  EXPECT_EQ(status.qp_status, mato_msg_QP_NOT_RUN);

  // A start for another plan is not for this one.
  request(dds::ExecutionCommand::Start, kPlan + 1);
  pump(1.0);
  EXPECT_EQ(c.tracking, 0u);

  // The start for it: the commands track plan kPlan, the MPC solves.
  request(dds::ExecutionCommand::Start, kPlan);
  pump(1.5);
  EXPECT_GT(c.tracking, 100u);
  EXPECT_EQ(c.last_plan_id, kPlan);
  EXPECT_EQ(status.mode, mato_msg_CONTROLLER_TRACKING) << dds::text_of(status.message);
  EXPECT_EQ(status.qp_status, mato_msg_QP_SOLVED);
  EXPECT_EQ(status.qp_failures, 0u);

  // Abort ("any" plan): back to standing, the commands carry no plan.
  request(dds::ExecutionCommand::Abort, 0);
  pump(1.5);
  EXPECT_EQ(c.last_plan_id, 0u);
  EXPECT_EQ(status.mode, mato_msg_CONTROLLER_STANDING) << dds::text_of(status.message);
  EXPECT_EQ(status.plan_id, 0u);

  mpc.send_signal(SIGINT);
  EXPECT_EQ(mpc.wait_exit(10 * kSecond), 0);
  sim.send_signal(SIGINT);
  const auto summary = sim.read_line(10 * kSecond);
  EXPECT_TRUE(summary && summary->find("rejected=0") != std::string::npos)
      << (summary ? *summary : "no summary");
  EXPECT_EQ(sim.wait_exit(10 * kSecond), 0);
}

// Safe starts across a restart: a plan flown once is refused by the next mato-mpc, which gets
// the same latched Trajectory again and shares the first one's state directory (the record of
// executed plan ids); a controller that needs a gateway refuses while there is none. Each
// refusal is named in ControllerStatus.start_refusal.
TEST(MpcSystemExecution, ARestartedControllerNeverFliesAPlanAgain) {
  const SharedStateDirectory state(
      "mato_mpc_execution_state");  // every child of this test shares it

  const model::Robot& robot = control::testing::mini_cheetah();
  constexpr std::uint64_t kFlown = 9, kOther = 10;
  dds::Participant participant;
  dds::Writer<mato_msg_Trajectory> plans(participant, dds::topics::trajectory);
  dds::Writer<mato_msg_ExecutionRequest> requests(participant, dds::topics::execution_request);
  dds::Reader<mato_msg_JointCommand> command_reader(participant, dds::topics::joint_command,
                                                    dds::profiles::command.with_history_depth(0));
  dds::Reader<mato_msg_ControllerStatus> status_reader(participant, dds::topics::controller_status);
  const auto publish_plan = [&](std::uint64_t id, double duration) {
    const motion::Trajectory plan = control::testing::standing_trajectory(
        robot, control::testing::standing_configuration(robot), duration, 0.05);
    dds::Sample<mato_msg_Trajectory> msg = dds::to_msg(plan, id, robot.config.joint_order());
    plans.publish(msg);
  };
  publish_plan(kFlown, 0.5);

  ChildProcess sim(MATO_SIM_EXECUTABLE,
                   {"--motion", kDeploy + "/motions/twisting_jump.yaml", "--clock", "lockstep",
                    "--spawn", "standing", "--log-level", "warn"});
  ASSERT_EQ(arm_sim(participant), "") << "mato-sim not armed";
  std::uint64_t tracked = 0;
  mato_msg_ControllerStatus status{};
  const auto pump = [&](double seconds, std::uint64_t id) {
    const Nanoseconds end = monotonic_ns() + to_nanoseconds(seconds);
    while (monotonic_ns() < end) {
      for (auto& s : command_reader.take(512))
        if (s.data->plan_id == id) ++tracked;
      for (auto& s : status_reader.take(16)) status = s.data.get();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  };
  const auto start = [&](std::uint64_t id) { request_start(requests, id, "mpc_system_execution"); };
  {
    ChildProcess first(MATO_MPC_EXECUTABLE, {"--config", write_config(), "--log-level", "warn"});
    ASSERT_TRUE(requests.wait_for_readers(1, 10 * kSecond));
    pump(3.0, kFlown);
    ASSERT_EQ(status.mode, mato_msg_CONTROLLER_STANDING) << dds::text_of(status.message);
    start(kFlown);
    pump(2.5, kFlown);
    ASSERT_GT(tracked, 100u) << "the first controller did not fly the plan: "
                             << dds::text_of(status.message);
    EXPECT_EQ(std::string(dds::text_of(status.start_refusal)), "");
    first.send_signal(SIGTERM);
    ASSERT_EQ(first.wait_exit(10 * kSecond), 0);
  }
  // The restart: the latched plan arrives again and waits; a start for it is refused.
  tracked = 0;
  status = {};
  {
    ChildProcess second(MATO_MPC_EXECUTABLE, {"--config", write_config(), "--log-level", "warn"});
    ASSERT_TRUE(requests.wait_for_readers(1, 10 * kSecond));
    pump(3.0, kFlown);
    EXPECT_EQ(status.plan_id, kFlown) << "the latched plan did not reach the restarted controller";
    start(kFlown);
    pump(2.0, kFlown);
    EXPECT_EQ(tracked, 0u) << "the restarted controller flew plan " << kFlown << " again";
    EXPECT_EQ(status.mode, mato_msg_CONTROLLER_STANDING) << dds::text_of(status.message);
    const std::string refusal(dds::text_of(status.start_refusal));
    EXPECT_NE(refusal.find("plan 9 was already executed"), std::string::npos) << refusal;
    EXPECT_EQ(status.start_refusals, 1u);
    std::cout << "restarted mato-mpc: " << refusal << "\n";
    second.send_signal(SIGTERM);
    ASSERT_EQ(second.wait_exit(10 * kSecond), 0);
  }
  // The robot role's health check with no gateway on the domain: a new plan is refused too.
  publish_plan(kOther, 0.5);
  tracked = 0;
  status = {};
  {
    ChildProcess robot_role(MATO_MPC_EXECUTABLE,
                            {"--config", write_config("gateway"), "--log-level", "warn"});
    ASSERT_TRUE(requests.wait_for_readers(1, 10 * kSecond));
    pump(3.0, kOther);
    start(0);  // whichever plan waits (both are latched): the health check comes first
    pump(1.5, kOther);
    EXPECT_EQ(tracked, 0u);
    const std::string refusal(dds::text_of(status.start_refusal));
    EXPECT_NE(refusal.find("no status from the gateway"), std::string::npos) << refusal;
    std::cout << "no gateway: " << refusal << "\n";
    robot_role.send_signal(SIGTERM);
    EXPECT_EQ(robot_role.wait_exit(10 * kSecond), 0);
  }
  sim.send_signal(SIGINT);
  EXPECT_EQ(sim.wait_exit(10 * kSecond), 0);
}

}  // namespace
}  // namespace mato::test
