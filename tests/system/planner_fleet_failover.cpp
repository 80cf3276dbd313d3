// A mato-cen SIGKILLed in the middle of a plan (the twisting jump), with two more queued
// (docs/planning.md, "Planner fleet"): the other mato-cen notices the silence after
// planner_timeout, claims all three in the next attempt, restarts them from iteration 1 and
// finishes them; PlanStatus names the new planner, the attempt and why the plan moved. The
// first moved plan ends within planner_timeout + claim_window + its own planning time (plus
// slack for a loaded machine). A planner stopped with SIGTERM hands its plan over at once.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <thread>

#include <gmock/gmock.h>

#include "planner_test_support.hpp"

namespace mato::test::planner {
namespace {

using ::testing::HasSubstr;

// 3 s (mato-cen's default), not shorter: in a CI run with a build beside it, a planner busy in
// Ipopt missed its 0.25 s heartbeats for over 1.5 s, the other took it for dead and both ended
// up owning plan 301's first attempt (a known split-view case: docs/planning.md, limits).
constexpr double kPlannerTimeout = 3.0;
constexpr double kClaimWindow = 0.3;  // mato-cen's default

TEST(PlannerFleetFailover, AKilledPlannersPlansFinishOnTheOther) {
  const std::string timeout = std::to_string(kPlannerTimeout);
  Observer observer;
  auto doomed = start_cen({"--planner", "cen-doomed", "--planner-timeout", timeout});
  auto wbd_1 = start_wbd("wbd-1");
  auto wbd_2 = start_wbd("wbd-2");

  // Alone on the domain, the doomed planner claims all three: the twisting jump runs (seconds
  // per iteration: long enough to be killed in), two quick stands wait.
  const motion::MotionSpec jump = load(kDeploy + "/motions/twisting_jump.yaml");
  const motion::MotionSpec stand = load(write_stand_motion("planner_fleet_failover_stand", 3));
  const std::vector<std::uint64_t> ids{301, 302, 303};
  observer.request(jump, 301);
  observer.request(stand, 302);
  observer.request(stand, 303);
  const auto by_doomed = [](const mato_msg_PlanStatus& s) {
    return dds::text_of(s.planner) == "cen-doomed";
  };
  for (std::uint64_t id : ids)
    ASSERT_TRUE(observer.wait(id, by_doomed, 60)) << "cen-doomed did not claim " << id;

  auto survivor = start_cen({"--planner", "cen-survivor", "--planner-timeout", timeout});
  ASSERT_TRUE(wait_for_planner("cen-survivor", 30));
  std::this_thread::sleep_for(
      std::chrono::milliseconds(1000));  // it listens, then watches the claims
  const auto before = observer.wait(
      301, [](const mato_msg_PlanStatus&) { return true; }, 1);
  ASSERT_TRUE(before);
  ASSERT_EQ(before->state, mato_msg_PLAN_RUNNING)
      << "plan 301 ended before the kill; the test needs it running";
  std::printf("killing cen-doomed during plan 301 iteration %u\n", before->iteration);
  doomed->send_signal(SIGKILL);
  const Nanoseconds killed = monotonic_ns();

  for (std::uint64_t id : ids) {
    const auto done = observer.wait(
        id,
        [](const mato_msg_PlanStatus& s) { return Observer::terminal(s.state) && s.attempt > 0; },
        120);
    ASSERT_TRUE(done && Observer::terminal(done->state))
        << "plan " << id << " did not finish after the move";
    const double since_kill = to_seconds(monotonic_ns() - killed);
    EXPECT_EQ(done->state, mato_msg_PLAN_NOT_CONVERGED) << id << ": " << Observer::error(*done);
    EXPECT_STREQ(done->planner, "cen-survivor");
    EXPECT_EQ(done->attempt, 1u);
    EXPECT_EQ(done->iteration, 3u);
    EXPECT_THAT(std::string(done->note),
                HasSubstr("moved from mato-cen 'cen-doomed' (went silent"));
    EXPECT_THAT(std::string(done->note), HasSubstr("restarted from iteration 1"));
    // Both planners wrote this plan's status, one after the other.
    EXPECT_EQ(observer.writers(id).size(), 2u);
    std::printf(
        "plan %llu done on the survivor %.2f s after the kill (its run there: %.2f s): %s\n",
        static_cast<unsigned long long>(id), since_kill, done->elapsed_s, done->note);
    if (id == ids.front()) {
      // The bound of the issue: the silence, the claim, one plan's time; 10 s of slack for
      // a machine shared with builds.
      EXPECT_LT(since_kill, kPlannerTimeout + kClaimWindow + done->elapsed_s + 10.0);
    }
  }
}

// SIGTERM with another planner alive: the running plan is handed over at once (STOPPING), not
// cancelled and not after planner_timeout (10 s here, so waiting for the silence would show).
TEST(PlannerFleetFailover, AStoppedPlannerHandsItsPlanOverAtOnce) {
  constexpr double kLongTimeout = 10.0;
  const std::string timeout = std::to_string(kLongTimeout);
  Observer observer;
  auto stopping = start_cen({"--planner", "cen-stopping", "--planner-timeout", timeout});
  auto wbd = start_wbd("wbd-1");
  observer.request(load(kDeploy + "/motions/twisting_jump.yaml"), 401);
  const auto by_stopping = [](const mato_msg_PlanStatus& s) {
    return dds::text_of(s.planner) == "cen-stopping";
  };
  ASSERT_TRUE(observer.wait(401, by_stopping, 60)) << "cen-stopping did not claim the plan";
  auto taker = start_cen({"--planner", "cen-taker", "--planner-timeout", timeout});
  ASSERT_TRUE(wait_for_planner("cen-taker", 30));
  // cen-taker listens; cen-stopping must hear it too before the stop (or it would cancel).
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  const auto before = observer.wait(
      401, [](const mato_msg_PlanStatus&) { return true; }, 1);
  ASSERT_TRUE(before);
  ASSERT_EQ(before->state, mato_msg_PLAN_RUNNING)
      << "plan 401 ended before the stop; the test needs it running";
  stopping->send_signal(SIGTERM);
  const Nanoseconds stopped = monotonic_ns();
  EXPECT_EQ(stopping->wait_exit(10 * kSecond), 0);

  const auto moved = observer.wait(
      401, [](const mato_msg_PlanStatus& s) { return s.attempt > 0; }, kLongTimeout);
  ASSERT_TRUE(moved && moved->attempt > 0) << "the plan did not move before the planner timeout";
  const double move_s = to_seconds(monotonic_ns() - stopped);
  EXPECT_STREQ(moved->planner, "cen-taker");
  EXPECT_THAT(std::string(moved->note), HasSubstr("moved from mato-cen 'cen-stopping' (stopped)"));
  const auto done = observer.wait_terminal(401, 90);
  ASSERT_TRUE(done && Observer::terminal(done->state));
  EXPECT_EQ(done->state, mato_msg_PLAN_NOT_CONVERGED) << Observer::error(*done);
  EXPECT_EQ(done->attempt, 1u);
  EXPECT_STREQ(done->planner, "cen-taker");
  std::printf("moved %.2f s after SIGTERM, done %.2f s after it (timeout %.0f s)\n", move_s,
              to_seconds(monotonic_ns() - stopped), kLongTimeout);
}

}  // namespace
}  // namespace mato::test::planner
