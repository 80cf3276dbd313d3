// A crash right after a plan starts cannot make a restarted mato-mpc fly it again (issue 23,
// safe starts): the plan id is in the executed-plan record, fsynced (file and directory, written
// beside it and renamed over it), before the first JointCommand that tracks the plan leaves
// mato-mpc. The test kills mato-mpc with SIGKILL the moment that command arrives, reads the
// record, and starts a second mato-mpc on the same state directory, which refuses the plan.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>

#include "child_process.hpp"
#include "mato/dds/dds.hpp"
#include "mpc_execution_support.hpp"
#include "sim_arming.hpp"
#include "system_test_env.hpp"
#include "test_support.hpp"

namespace mato::test {
namespace {

const std::string kDeploy = MATO_DEPLOY_DIR;
constexpr std::uint64_t kPlan = 4242;

// The plan ids in the record (the lines after its header), as they are on disk now.
std::vector<std::string> recorded_ids(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> ids;
  std::string line;
  if (!std::getline(in, line)) return ids;
  while (std::getline(in, line)) ids.push_back(line);
  return ids;
}

TEST(MpcSystemCrashStart, AKillAtTheFirstTrackingCommandLeavesThePlanRecorded) {
  const SharedStateDirectory state("mato_mpc_crash_start");  // both mato-mpc share it
  const std::filesystem::path record = state.path() / "mato-mpc.executed";
  const std::string config = write_execution_config("mpc_system_crash_start", "sim");

  const model::Robot& robot = control::testing::mini_cheetah();
  dds::Participant participant;
  dds::Writer<mato_msg_Trajectory> plans(participant, dds::topics::trajectory);
  dds::Writer<mato_msg_ExecutionRequest> requests(participant, dds::topics::execution_request);
  dds::Reader<mato_msg_JointCommand> command_reader(participant, dds::topics::joint_command,
                                                    dds::profiles::command.with_history_depth(0));
  dds::Reader<mato_msg_ControllerStatus> status_reader(participant, dds::topics::controller_status);
  const motion::Trajectory plan = control::testing::standing_trajectory(
      robot, control::testing::standing_configuration(robot), 20.0, 0.05);
  dds::Sample<mato_msg_Trajectory> msg = dds::to_msg(plan, kPlan, robot.config.joint_order());
  plans.publish(msg);  // latched: the restarted mato-mpc gets it again

  ChildProcess sim(MATO_SIM_EXECUTABLE,
                   {"--motion", kDeploy + "/motions/twisting_jump.yaml", "--clock", "lockstep",
                    "--spawn", "standing", "--log-level", "warn"});
  ASSERT_EQ(arm_sim(participant), "") << "mato-sim not armed";

  mato_msg_ControllerStatus status{};
  std::uint64_t tracked = 0;
  // Takes commands and statuses for `seconds`; with `on_tracking`, calls it at the first command
  // that tracks kPlan and returns at once.
  const auto pump = [&](double seconds, const std::function<void()>& on_tracking = {}) {
    const Nanoseconds end = monotonic_ns() + to_nanoseconds(seconds);
    while (monotonic_ns() < end) {
      for (auto& s : command_reader.take(512)) {
        if (s.data->plan_id != kPlan) continue;
        if (++tracked == 1 && on_tracking) return on_tracking();
      }
      for (auto& s : status_reader.take(16)) status = s.data.get();
      command_reader.wait_for_data(2'000'000);
    }
  };
  const auto start = [&] { request_start(requests, kPlan, "mpc_system_crash_start"); };

  std::vector<std::string> on_disk_at_first_command;
  bool killed = false;
  {
    ChildProcess first(MATO_MPC_EXECUTABLE, {"--config", config, "--log-level", "warn"});
    ASSERT_TRUE(requests.wait_for_readers(1, 10 * kSecond));
    pump(3.0);
    ASSERT_EQ(status.mode, mato_msg_CONTROLLER_STANDING) << dds::text_of(status.message);
    ASSERT_EQ(recorded_ids(record), std::vector<std::string>{}) << "recorded before the start";
    start();
    pump(5.0, [&] {
      first.send_signal(SIGKILL);  // the crash: nothing after this command runs
      on_disk_at_first_command = recorded_ids(record);
      killed = true;
    });
    ASSERT_TRUE(killed) << "plan " << kPlan << " never started: " << dds::text_of(status.message);
    EXPECT_EQ(first.wait_exit(10 * kSecond), 128 + SIGKILL);
  }
  EXPECT_EQ(on_disk_at_first_command, std::vector<std::string>{std::to_string(kPlan)})
      << "the plan id was not in " << record << " when its first command arrived";
  EXPECT_FALSE(std::filesystem::exists(record.string() + ".tmp"))
      << "the record was not renamed into place";

  // The first mato-mpc's commands sent between the one that triggered the kill and the kill
  // itself are still queued in the keep-all reader: they are the dead process's, not the
  // restarted one's, so they are drained before counting again (they made this test flaky).
  std::uint64_t stale = 0;
  const Nanoseconds drained = monotonic_ns() + to_nanoseconds(0.5);
  while (monotonic_ns() < drained) {
    for (auto& s : command_reader.take(512)) stale += s.data->plan_id == kPlan ? 1 : 0;
    command_reader.wait_for_data(2'000'000);
  }
  std::cout << "tracking commands of the killed mato-mpc drained: " << stale << "\n";

  // The restart after the crash: the latched plan arrives again, its start is refused.
  tracked = 0;
  status = {};
  {
    ChildProcess second(MATO_MPC_EXECUTABLE, {"--config", config, "--log-level", "warn"});
    ASSERT_TRUE(requests.wait_for_readers(1, 10 * kSecond));
    pump(3.0);
    EXPECT_EQ(status.plan_id, kPlan) << "the latched plan did not reach the restarted controller";
    start();
    pump(2.0);
    EXPECT_EQ(tracked, 0u) << "the restarted controller flew plan " << kPlan
                           << " again after the crash";
    const std::string refusal(dds::text_of(status.start_refusal));
    EXPECT_NE(refusal.find("plan 4242 was already executed"), std::string::npos) << refusal;
    std::cout << "after the crash: " << refusal << "\n";
    second.send_signal(SIGTERM);
    EXPECT_EQ(second.wait_exit(10 * kSecond), 0);
  }
  sim.send_signal(SIGINT);
  EXPECT_EQ(sim.wait_exit(10 * kSecond), 0);
}

}  // namespace
}  // namespace mato::test
