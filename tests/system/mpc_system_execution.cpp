// Starting and aborting a plan over DDS (mato/execution_request): mato-mpc with auto_start off
// holds a plan it received at its first pose until a start for that plan (or for "any", id 0)
// arrives, and an abort ramps the robot back to its stand. Which plan runs is read from the
// commands themselves (JointCommand.plan_id is the plan being tracked, 0 otherwise). mato-sim
// and mato-mpc run on the lock-step clock.
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <thread>

#include "child_process.hpp"
#include "mato/dds/convert_execution.hpp"
#include "mato/dds/dds.hpp"
#include "system_test_env.hpp"
#include "test_support.hpp"

namespace mato::test {
namespace {

const std::string kDeploy = MATO_DEPLOY_DIR;
constexpr std::uint64_t kPlan = 7;

std::string write_config() {
  const std::string path = std::string(MATO_BINARY_DIR) + "/mpc_system_execution.yaml";
  std::ofstream out(path);
  out << "robot: " << kDeploy << "/robots/mini_cheetah.yaml\n"
      << "loop: {rate_hz: 500, clock: lockstep, fifo_priority: 0, lock_memory: false}\n"
      << "status_rate_hz: 50\n"
      << "control:\n  supervisor: {ramp_time: 0.5, settle_time: 0.2, auto_start: false}\n";
  return path;
}

struct Commands {
  std::uint64_t count = 0;          // commands seen
  std::uint64_t last_plan_id = 0;   // of the newest
  std::uint64_t tracking = 0;       // commands that tracked kPlan
};

TEST(MpcSystemExecution, PlansStartAndAbortOnRequest) {
  const model::Robot& robot = control::testing::mini_cheetah();
  dds::Participant participant;
  dds::Writer<mato_msg_Trajectory> plans(participant, dds::topics::trajectory);
  dds::Writer<mato_msg_ExecutionRequest> requests(participant, dds::topics::execution_request);
  dds::Reader<mato_msg_JointCommand> command_reader(participant, dds::topics::joint_command,
                                                    dds::profiles::command.with_history_depth(0));
  dds::Reader<mato_msg_ControllerStatus> status_reader(participant, dds::topics::controller_status);
  // A 40 s standing plan (knots every 50 ms) at the robot's stand: long enough that only an abort ends it here.
  const motion::Trajectory plan =
      control::testing::standing_trajectory(robot, control::testing::standing_configuration(robot), 40.0, 0.05);
  dds::Sample<mato_msg_Trajectory> msg = dds::to_msg(plan, kPlan, robot.config.joint_order());
  plans.publish(msg);

  ChildProcess sim(MATO_SIM_EXECUTABLE, {"--motion", kDeploy + "/motions/twisting_jump.yaml", "--clock", "lockstep",
                                         "--spawn", "standing", "--log-level", "warn"});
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
    mato_msg_ExecutionRequest r = dds::to_msg(dds::ExecutionRequestData{command, id, "mpc_system_execution"});
    requests.publish(r);
  };
  ASSERT_TRUE(requests.wait_for_readers(1, 10 * kSecond));

  // Received, settled at its first pose (ramp 0.5 s + settle 0.2 s of controller time), not started.
  pump(3.0);
  ASSERT_GT(c.count, 500u) << "the closed loop did not run";
  EXPECT_EQ(c.tracking, 0u);
  EXPECT_EQ(status.mode, mato_msg_CONTROLLER_STANDING) << dds::text_of(status.message);
  EXPECT_EQ(status.plan_id, kPlan);  // waiting
  EXPECT_EQ(status.qp_status, mato_msg_QP_NOT_RUN);

  // A start for another plan is not for this one.
  request(dds::ExecutionCommand::start, kPlan + 1);
  pump(1.0);
  EXPECT_EQ(c.tracking, 0u);

  // The start for it: the commands track plan kPlan, the MPC solves.
  request(dds::ExecutionCommand::start, kPlan);
  pump(1.5);
  EXPECT_GT(c.tracking, 100u);
  EXPECT_EQ(c.last_plan_id, kPlan);
  EXPECT_EQ(status.mode, mato_msg_CONTROLLER_TRACKING) << dds::text_of(status.message);
  EXPECT_EQ(status.qp_status, mato_msg_QP_SOLVED);
  EXPECT_EQ(status.qp_failures, 0u);

  // Abort ("any" plan): back to standing, the commands carry no plan.
  request(dds::ExecutionCommand::abort, 0);
  pump(1.5);
  EXPECT_EQ(c.last_plan_id, 0u);
  EXPECT_EQ(status.mode, mato_msg_CONTROLLER_STANDING) << dds::text_of(status.message);
  EXPECT_EQ(status.plan_id, 0u);

  mpc.send_signal(SIGINT);
  EXPECT_EQ(mpc.wait_exit(10 * kSecond), 0);
  sim.send_signal(SIGINT);
  const auto summary = sim.read_line(10 * kSecond);
  EXPECT_TRUE(summary && summary->find("rejected=0") != std::string::npos) << (summary ? *summary : "no summary");
  EXPECT_EQ(sim.wait_exit(10 * kSecond), 0);
}

}  // namespace
}  // namespace mato::test
