// mato-cen's quotas over real DDS (issue 23, item 2): one client (a DDS participant) cannot fill
// the plan queue and so refuse another client's request, and a request cannot ask for more
// iterations than the planner's max_iterations. No mato-wbd runs: the first plan waits for a
// worker (RUNNING) and the others stay QUEUED, so the queue fills deterministically.
#include <gtest/gtest.h>

#include <gmock/gmock.h>

#include "planner_test_support.hpp"

namespace mato::test::planner {
namespace {

using ::testing::HasSubstr;

bool has_status(const mato_msg_PlanStatus&) { return true; }

class PlannerQuotas : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { cen_ = start_cen({"--worker-wait", "600"}); }
  static void TearDownTestSuite() { cen_.reset(); }
  static std::unique_ptr<ChildProcess> cen_;
};
std::unique_ptr<ChildProcess> PlannerQuotas::cen_;

TEST_F(PlannerQuotas, OneClientCannotFillTheQueueForAnother) {
  const motion::MotionSpec stand = load(write_stand_motion("planner_quotas_stand", 1));
  StatusLog statuses;  // refused plans are disposed soon after: a log that keeps them
  Observer flooder;    // one participant: one client, whatever its writers
  Observer other;      // another participant
  constexpr std::uint64_t kFirst = 1000,
                          kFlood = 150;  // 150 fill the 64-plan queue without a share
  for (std::uint64_t id = kFirst; id < kFirst + kFlood; ++id) flooder.request(stand, id);
  ASSERT_TRUE(statuses.wait_all(kFirst, kFlood, has_status, 60)) << "not every plan got a status";
  int queued_or_running = 0, refused = 0;
  for (std::uint64_t id = kFirst; id < kFirst + kFlood; ++id) {
    const mato_msg_PlanStatus& status = statuses.at(id);
    if (status.state == mato_msg_PLAN_FAILED) {
      ++refused;
      EXPECT_THAT(
          Observer::error(status),
          HasSubstr("plans waiting already, its share of the queue (mato-cen client_queue)"));
    } else {
      ++queued_or_running;
    }
  }
  // 16 waiting (client_queue) and the one that waits for a worker; the plan that started
  // running freed its queue place for one more.
  EXPECT_LE(queued_or_running, 18);
  EXPECT_GE(queued_or_running, 16);
  EXPECT_EQ(refused, static_cast<int>(kFlood) - queued_or_running);

  other.request(stand, 5000);
  const auto theirs = other.wait(5000, has_status, 30);
  ASSERT_TRUE(theirs);
  EXPECT_EQ(theirs->state, mato_msg_PLAN_QUEUED) << Observer::error(*theirs);
}

TEST_F(PlannerQuotas, IterationsAboveTheMaximumAreRefusedWithTheRange) {
  Observer client;
  dds::Sample<mato_msg_PlanRequest> greedy =
      dds::to_msg(load(write_stand_motion("planner_quotas_stand", 1)), 6000);
  greedy->options.consensus_iterations = 2147483647;  // held the planner until cancelled
  client.request(greedy);
  const auto refused = client.wait_terminal(6000, 30);
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->state, mato_msg_PLAN_FAILED);
  EXPECT_EQ(
      Observer::error(*refused),
      "PlanRequest.options.consensus_iterations = 2147483647 is outside 1..16 (mato-cen max_iterations)");

  dds::Sample<mato_msg_PlanRequest> named;  // a motion by name, its iterations replaced
  named->plan_id = 6001;
  dds::assign(named->motion, "twisting_jump");
  named->options.consensus_iterations = 17;
  client.request(named);
  const auto too_many = client.wait_terminal(6001, 30);
  ASSERT_TRUE(too_many);
  EXPECT_EQ(too_many->state, mato_msg_PLAN_FAILED);
  EXPECT_EQ(
      Observer::error(*too_many),
      "PlanRequest.options.consensus_iterations = 17 is outside 1..16 (mato-cen max_iterations)");

  named->plan_id = 6002;
  named->options.consensus_iterations = 16;  // at the maximum: accepted
  client.request(named);
  const auto accepted = client.wait(6002, has_status, 30);
  ASSERT_TRUE(accepted);
  EXPECT_NE(accepted->state, mato_msg_PLAN_FAILED) << Observer::error(*accepted);
}

}  // namespace
}  // namespace mato::test::planner
