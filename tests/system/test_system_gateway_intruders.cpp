// mato-gateway names the writers it does not expect (dds::IntruderWatch): with the real
// mato-mpc commanding the emulated robot, GatewayStatus counts no intruder; a stranger (this
// test's own participant) that writes JointCommand and then ArmRequest is counted and named in
// GatewayStatus.intruder (topic, participant, process) and in the gateway's log, once each.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include "child_process.hpp"
#include "gateway_test_support.hpp"
#include "mato/dds/dds.hpp"

namespace mato::test {
namespace {

using namespace mato::dds;

class StatusTap {
 public:
  std::optional<mato_msg_GatewayStatus> wait(
      const std::function<bool(const mato_msg_GatewayStatus&)>& pred, Nanoseconds timeout) {
    const Nanoseconds deadline = monotonic_ns() + timeout;
    while (monotonic_ns() < deadline) {
      reader_.wait_for_data(50'000'000);
      for (auto& r : reader_.take_valid()) {
        latest_ = r.data.get();
        if (pred(*latest_)) return latest_;
      }
    }
    return std::nullopt;
  }
  const std::optional<mato_msg_GatewayStatus>& latest() const { return latest_; }

 private:
  Participant participant_{DomainConfig::from_environment()};
  Reader<mato_msg_GatewayStatus> reader_{participant_, topics::gateway_status};
  std::optional<mato_msg_GatewayStatus> latest_;
};

TEST(GatewayIntruders, AStrangerWritingCommandsIsNamedTheControllerIsNot) {
  ChildProcess gateway(gateway_executable(),
                       {"--spine", "emulated", "--fifo-priority", "0", "--duration", "60"});
  ChildProcess mpc(MATO_MPC_EXECUTABLE,
                   {"--robot", std::string(MATO_DEPLOY_DIR) + "/robots/mini_cheetah.yaml",
                    "--log-level", "warn"});
  StatusTap status;
  // mato-mpc's commands reach the gateway (disarmed, it damps, but it takes them): no intruder.
  const auto commanded = status.wait(
      [](const mato_msg_GatewayStatus& s) { return s.commands_accepted > 500; }, 30 * kSecond);
  ASSERT_TRUE(commanded) << "mato-mpc's commands never reached the gateway";
  std::this_thread::sleep_for(std::chrono::seconds(1));  // longer than the watch's period
  const auto quiet = status.wait([](const mato_msg_GatewayStatus&) { return true; }, 2 * kSecond);
  ASSERT_TRUE(quiet);
  EXPECT_EQ(quiet->intruders, 0u) << "the real mato-mpc was taken for an intruder: "
                                  << text_of(quiet->intruder);

  // A stranger's JointCommand writer.
  Participant stranger(DomainConfig::from_environment());
  Writer<mato_msg_JointCommand> commands(stranger, topics::joint_command);
  const Nanoseconds written = monotonic_ns();
  const auto named =
      status.wait([](const mato_msg_GatewayStatus& s) { return s.intruders >= 1; }, 5 * kSecond);
  ASSERT_TRUE(named) << "the stranger's JointCommand writer was never counted";
  const std::string words(text_of(named->intruder));
  std::printf("named %.2f s after its writer appeared: %s\n", to_seconds(monotonic_ns() - written),
              words.c_str());
  EXPECT_EQ(named->intruders, 1u);
  EXPECT_NE(words.find("mato/joint_command is written by participant"), std::string::npos) << words;
  EXPECT_NE(words.find("ProcessName=test_system_gateway_intruders"), std::string::npos) << words;
  EXPECT_NE(words.find("not by mato-mpc"), std::string::npos) << words;

  // Its ArmRequest writer is another one; a second JointCommand writer of the same participant is
  // not.
  Writer<mato_msg_ArmRequest> arms(stranger, topics::arm);
  Writer<mato_msg_JointCommand> more_commands(stranger, topics::joint_command);
  const auto both =
      status.wait([](const mato_msg_GatewayStatus& s) { return s.intruders >= 2; }, 5 * kSecond);
  ASSERT_TRUE(both) << "the stranger's ArmRequest writer was never counted";
  EXPECT_NE(std::string(text_of(both->intruder)).find("mato/arm is written by"), std::string::npos);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const auto after = status.wait([](const mato_msg_GatewayStatus&) { return true; }, 2 * kSecond);
  ASSERT_TRUE(after);
  EXPECT_EQ(after->intruders, 2u);
}

}  // namespace
}  // namespace mato::test
