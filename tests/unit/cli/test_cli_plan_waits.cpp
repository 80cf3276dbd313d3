// `mato plan` over DDS with no mato-cen on the domain (113, nobody else's): a wait that cannot
// succeed ends at once with the reason. Nothing reads the requests, so --planner-wait ends the
// plan naming the domain, and --timeout ends at its time (no 5 s wait for a cancellation no one
// can confirm). Both waits' defaults are in --help; a negative wait is exit 2.
#include <chrono>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace mato::test {
namespace {

using ::testing::HasSubstr;

struct Timed {
  CliResult result;
  double seconds = 0.0;
};

Timed timed_plan(const std::string& options) {
  const auto start = std::chrono::steady_clock::now();
  Timed t{run_mato("plan --motion twisting_jump --json --quiet " + options), 0.0};
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return t;
}

TEST(CliPlanWaits, WithNoMatoCenThePlannerWaitEndsThePlanNamingTheDomain) {
  const Timed t = timed_plan("--timeout 600 --planner-wait 1");
  EXPECT_EQ(t.result.status, 1) << t.result.err;
  const nlohmann::json j = nlohmann::json::parse(t.result.out_lines().at(0));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_THAT(
      j["reason"].get<std::string>(),
      HasSubstr(
          "no mato-cen on DDS domain 113: nothing read mato/plan_request within 1 s (--planner-wait)"));
  EXPECT_LT(t.seconds, 4.0);  // 1 s and the process's start, not 600 s
}

TEST(CliPlanWaits, WithNoMatoCenTheTimeoutEndsAtItsTime) {
  const Timed t = timed_plan("--timeout 2");
  EXPECT_EQ(t.result.status, 1) << t.result.err;
  const nlohmann::json j = nlohmann::json::parse(t.result.out_lines().at(0));
  EXPECT_EQ(j["reason"], "no result within 2 s (--timeout); cancellation sent");
  EXPECT_LT(t.seconds, 4.5);  // it was 7 s: 5 s more for a confirmation no one could send
}

TEST(CliPlanWaits, TheWaitsDefaultsAreInTheHelpAndANegativeWaitIsRefused) {
  const CliResult help = run_mato("plan --help");
  EXPECT_THAT(help.out, HasSubstr("--timeout FLOAT:NUMBER from 0.001 to 86400 (s)=900"));
  EXPECT_THAT(help.out, HasSubstr("--planner-wait FLOAT:NUMBER from 0 to 86400 (s)=10"));
  const CliResult bad = run_mato("plan --motion twisting_jump --planner-wait -1");
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.err, HasSubstr("--planner-wait: '-1' is not a number from 0 to 86400 (s)"));
}

}  // namespace
}  // namespace mato::test
