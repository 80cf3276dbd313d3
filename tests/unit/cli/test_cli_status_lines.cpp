// The lines `mato status` prints (services/cli/status_lines.hpp): the gateway's and the
// controller's show their mode, message and, once a stranger writes one of their topics, how many
// intruders they saw and the newest in words; nothing about intruders while there are none.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mato/dds/sample.hpp"
#include "status_lines.hpp"

namespace mato::cli {
namespace {

using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr const char* kStranger =
    "mato/joint_command is written by participant 0110a1b2c3d4e5f6... (host/77), not by mato-mpc";

TEST(StatusLines, TheGatewayLineHasItsModeAndMessageAndNoIntrudersWhileThereAreNone) {
  mato_msg_GatewayStatus s{};
  s.mode = mato_msg_GATEWAY_DAMPING;
  dds::assign(s.message, "damping faults=not_armed");
  EXPECT_EQ(status_line(s), "mato-gateway  damping, NOT ARMED: damping faults=not_armed");
}

TEST(StatusLines, TheGatewayLineCountsIntrudersAndNamesTheNewest) {
  mato_msg_GatewayStatus s{};
  s.mode = mato_msg_GATEWAY_RUNNING;
  s.armed = true;
  dds::assign(s.message, "running");
  s.intruders = 2;
  dds::assign(s.intruder, kStranger);
  EXPECT_EQ(
      status_line(s),
      std::string("mato-gateway  running, armed: running | 2 intruders, newest: ") + kStranger);
}

TEST(StatusLines, TheControllerLineCountsIntrudersAndNamesTheNewest) {
  mato_msg_ControllerStatus s{};
  s.mode = mato_msg_CONTROLLER_STANDING;
  s.plan_id = 9;
  dds::assign(s.message, "standing");
  EXPECT_EQ(status_line(s), "mato-mpc      standing, plan 9: standing");
  EXPECT_THAT(status_line(s), Not(HasSubstr("intruder")));
  s.intruders = 1;
  dds::assign(s.intruder,
              "mato/trajectory is written by participant 0110... (host/9), not by "
              "mato-cen");
  EXPECT_THAT(status_line(s), HasSubstr("plan 9: standing | 1 intruder, newest: mato/trajectory"));
  EXPECT_THAT(status_line(s), EndsWith("not by mato-cen"));
}

}  // namespace
}  // namespace mato::cli
