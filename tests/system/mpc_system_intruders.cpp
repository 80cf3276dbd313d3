// mato-mpc names the writers of what starts or stops the robot that it does not expect
// (dds::IntruderWatch, services/mpc/watched_writers.hpp): a real `mato execute` asking it to
// start a plan is no intruder; a stranger (this test's own participant) writing
// ExecutionRequest is counted and named in ControllerStatus.intruder within 1 s.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include "child_process.hpp"
#include "mato/dds/convert_execution.hpp"
#include "mato/dds/dds.hpp"
#include "system_test_env.hpp"

namespace mato::test {
namespace {

using namespace mato::dds;

// mato-mpc as the robot's, without a robot: no health checks, a fast status.
std::string write_config() {
  const std::string path = std::string(MATO_BINARY_DIR) + "/mpc_system_intruders.yaml";
  std::ofstream out(path);
  out << "robot: " << MATO_DEPLOY_DIR << "/robots/mini_cheetah.yaml\n"
      << "loop: {rate_hz: 500, fifo_priority: 0, lock_memory: false}\n"
      << "start_checks: {health: none}\n"
      << "status_rate_hz: 20\n";
  return path;
}

class StatusTap {
 public:
  std::optional<mato_msg_ControllerStatus> wait(
      const std::function<bool(const mato_msg_ControllerStatus&)>& pred, Nanoseconds timeout) {
    const Nanoseconds deadline = monotonic_ns() + timeout;
    while (monotonic_ns() < deadline) {
      reader_.wait_for_data(20'000'000);
      for (auto& r : reader_.take_valid()) {
        latest_ = r.data.get();
        if (pred(*latest_)) return latest_;
      }
    }
    return std::nullopt;
  }
  // The next ExecutionRequest on the domain (proof that a writer wrote one).
  std::optional<mato_msg_ExecutionRequest> wait_request(Nanoseconds timeout) {
    const Nanoseconds deadline = monotonic_ns() + timeout;
    while (monotonic_ns() < deadline) {
      requests_.wait_for_data(20'000'000);
      for (auto& r : requests_.take_valid()) return r.data.get();
    }
    return std::nullopt;
  }

 private:
  Participant participant_{DomainConfig::from_environment()};
  Reader<mato_msg_ControllerStatus> reader_{participant_, topics::controller_status};
  Reader<mato_msg_ExecutionRequest> requests_{participant_, topics::execution_request};
  std::optional<mato_msg_ControllerStatus> latest_;
};

TEST(MpcIntruders, AStrangerAskingForAStartIsNamedTheCliIsNot) {
  ChildProcess mpc(MATO_MPC_EXECUTABLE, {"--config", write_config(), "--log-level", "warn"});
  StatusTap status;
  ASSERT_TRUE(status.wait([](const mato_msg_ControllerStatus&) { return true; }, 30 * kSecond))
      << "mato-mpc published no status";

  // The operator's `mato execute`: it waits for mato-mpc, asks for plan 4242 (which never
  // comes) and stays for its 2 s timeout, long enough for the watch (0.25 s).
  {
    ChildProcess cli(MATO_CLI_EXE, {"execute", "--plan-id", "4242", "--start", "--timeout", "2"});
    const auto request = status.wait_request(10 * kSecond);
    ASSERT_TRUE(request) << "mato execute wrote no ExecutionRequest";
    EXPECT_EQ(request->plan_id, 4242u);
    EXPECT_EQ(std::string(text_of(request->source)), "mato execute");
    ASSERT_TRUE(cli.wait_exit(10 * kSecond));
  }
  const auto quiet =
      status.wait([](const mato_msg_ControllerStatus&) { return true; }, 2 * kSecond);
  ASSERT_TRUE(quiet);
  EXPECT_EQ(quiet->intruders, 0u) << "the mato CLI was taken for an intruder: "
                                  << text_of(quiet->intruder);

  // A stranger's ExecutionRequest writer, asking for an abort.
  Participant stranger(DomainConfig::from_environment());
  Writer<mato_msg_ExecutionRequest> requests(stranger, topics::execution_request);
  const Nanoseconds written = monotonic_ns();
  mato_msg_ExecutionRequest abort =
      to_msg(ExecutionRequestData{ExecutionCommand::Abort, 0, "stranger"});
  requests.publish(abort);
  ASSERT_TRUE(status.wait_request(5 * kSecond)) << "the stranger's request was not written";
  const auto named =
      status.wait([](const mato_msg_ControllerStatus& s) { return s.intruders >= 1; }, 5 * kSecond);
  ASSERT_TRUE(named) << "the stranger's ExecutionRequest writer was never counted";
  const double after = to_seconds(monotonic_ns() - written);
  const std::string words(text_of(named->intruder));
  std::printf("named %.2f s after its writer appeared: %s\n", after, words.c_str());
  EXPECT_LT(after, 1.0);
  EXPECT_EQ(named->intruders, 1u);
  EXPECT_NE(words.find("mato/execution_request is written by participant"), std::string::npos)
      << words;
  EXPECT_NE(words.find("ProcessName=mpc_system_intruders"), std::string::npos) << words;
  EXPECT_NE(words.find("not by mato"), std::string::npos) << words;
  EXPECT_NE(std::string(text_of(named->message)).find("intruders=1"), std::string::npos)
      << text_of(named->message);
}

}  // namespace
}  // namespace mato::test
