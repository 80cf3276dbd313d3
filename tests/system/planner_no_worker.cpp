// mato-cen with no mato-wbd worker on the domain: a plan that reaches its whole-body phase says
// in its PlanStatus that it waits with no worker on the roster (dds/plan_wait.hpp), a worker
// that joins then still takes it, and `mato plan --worker-wait S` ends at once after S s with
// that reason (the plan cancelled on mato-cen) instead of mato-cen's 30 s worker_wait; such a
// plan is not stored (--store), one planned over DDS once a worker is there is.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>

#include "mato/dds/plan_wait.hpp"
#include "planner_test_support.hpp"

namespace mato::test::planner {
namespace {

using ::testing::HasSubstr;

bool waits_without_worker(const mato_msg_PlanStatus& s) {
  return s.state == mato_msg_PLAN_RUNNING && s.phase == mato_msg_PLAN_PHASE_WHOLEBODY &&
         s.worker[0] == '\0' &&
         std::string(s.error).find(dds::kNoWorkerOnRoster) != std::string::npos;
}

TEST(PlannerNoWorker, TheStatusSaysSoAndAWorkerThatJoinsTakesThePlan) {
  auto cen = start_cen();
  Observer observer;
  observer.request(load(write_stand_motion("planner_no_worker_join", 1)), 1);
  const auto waiting = observer.wait(1, waits_without_worker, 60);
  ASSERT_TRUE(waiting && waits_without_worker(*waiting))
      << "the plan never said it waits for a worker";
  EXPECT_EQ(Observer::error(*waiting),
            "waiting for a worker: no mato-wbd worker on the roster: none heard yet");
  auto worker = start_wbd("late-wbd");
  const auto done = observer.wait_terminal(1, 120);
  ASSERT_TRUE(done);
  EXPECT_EQ(done->state, mato_msg_PLAN_NOT_CONVERGED) << Observer::error(*done);
  EXPECT_STREQ(done->worker, "late-wbd");
  EXPECT_EQ(Observer::error(*done), "");  // the wait's words are gone once a worker had it
}

TEST(PlannerNoWorker, MatoPlanEndsAtItsWorkerWaitWithTheReason) {
  auto cen = start_cen();  // worker_wait 30 s: mato plan must not wait that out
  const std::string motion = write_stand_motion("planner_no_worker_plan", 1);
  const std::string store = std::string(MATO_BINARY_DIR) + "/planner_no_worker_store";
  std::filesystem::remove_all(store);
  std::filesystem::create_directories(store);
  const Nanoseconds start = monotonic_ns();
  const CliPlan plan = run_mato_plan({"--motion", motion, "--robots", kRobots, "--plan-id", "2",
                                      "--worker-wait", "1", "--timeout", "120", "--store", store},
                                     90);
  const double seconds = to_seconds(monotonic_ns() - start);
  EXPECT_EQ(plan.status, 1);
  ASSERT_TRUE(plan.json.is_object()) << "mato plan printed no JSON line";
  EXPECT_EQ(plan.json.value("status", ""), "failed");
  const std::string reason = plan.json.value("reason", "");
  EXPECT_THAT(
      reason,
      HasSubstr(": no mato-wbd worker on the roster: none heard yet for 1 s (--worker-wait); is "
                "mato-wbd running on DDS domain "));
  EXPECT_LT(seconds, 20.0) << reason;  // the CEN solve, then 1 s; not mato-cen's 30 s
  std::printf("mato plan ended after %.1f s: %s\n", seconds, reason.c_str());
  // mato-cen was told: the plan is cancelled there, not left waiting for its worker_wait.
  Observer observer;
  const auto ended = observer.wait_terminal(2, 10);
  ASSERT_TRUE(ended);
  EXPECT_EQ(ended->state, mato_msg_PLAN_CANCELLED);
  EXPECT_THAT(Observer::error(*ended),
              HasSubstr("mato plan gave up: no mato-wbd worker on the roster"));
  // A plan given up is not one to report (--store keeps nothing); once a worker is there, the
  // plan over DDS is stored as mato report reads it.
  const std::string record = store + "/plans/planner_no_worker_plan.hierarchical.json";
  EXPECT_FALSE(std::filesystem::exists(record));
  auto worker = start_wbd("store-wbd");
  const CliPlan again =
      run_mato_plan({"--motion", motion, "--robots", kRobots, "--store", store}, 90);
  ASSERT_EQ(again.status, 0) << again.json.dump();
  std::ifstream in(record);
  ASSERT_TRUE(in.good()) << "no " << record;
  const nlohmann::json stored = nlohmann::json::parse(in);
  EXPECT_EQ(stored["format"], "mato.plan");
  EXPECT_EQ(stored["status"], "done");
  EXPECT_EQ(stored["robot"], "mini_cheetah");
  EXPECT_EQ(stored["iterations"].size(), 1u);
  EXPECT_EQ(stored["residuals"], again.json["residuals"]);
  std::filesystem::remove_all(store);
}

}  // namespace
}  // namespace mato::test::planner
