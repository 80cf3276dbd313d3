// A mato-wbd killed in the middle of a whole-body solve: mato-cen fails that plan, naming the
// worker and the silence, within its worker timeout (plus the poll), and serves the next request
// as soon as another worker appears (the request waits for one meanwhile).
#include <gtest/gtest.h>

#include <csignal>
#include <thread>

#include <gmock/gmock.h>

#include "planner_test_support.hpp"

namespace mato::test::planner {
namespace {

using ::testing::HasSubstr;

TEST(PlannerWorkerFailure, ADeadWorkerFailsItsPlanAndANewWorkerServesTheNext) {
  auto cen = start_cen({"--worker-timeout", "1.5", "--worker-wait", "60"});
  auto first_worker = start_wbd("doomed-wbd");
  Observer observer;

  // The trot's whole-body solve takes seconds: long enough to die in.
  observer.request(load(kDeploy + "/motions/trot.yaml"), 1);
  const auto solving = observer.wait(
      1,
      [](const mato_msg_PlanStatus& s) {
        return s.phase == mato_msg_PLAN_PHASE_WHOLEBODY && s.worker[0] != '\0';
      },
      120);
  ASSERT_TRUE(solving && solving->phase == mato_msg_PLAN_PHASE_WHOLEBODY)
      << "the plan never reached its WBD solve";
  EXPECT_STREQ(solving->worker, "doomed-wbd");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  first_worker->send_signal(SIGKILL);
  const Nanoseconds killed = monotonic_ns();

  // Bounded: 1.5 s of silence, then the poll; 20 s leaves room for a loaded machine.
  const auto failed = observer.wait_terminal(1, 20);
  ASSERT_TRUE(failed && Observer::terminal(failed->state)) << "no verdict after the worker died";
  EXPECT_EQ(failed->state, mato_msg_PLAN_FAILED);
  EXPECT_THAT(Observer::error(*failed),
              HasSubstr("iteration 1: mato-wbd worker 'doomed-wbd' went silent"));
  EXPECT_THAT(Observer::error(*failed), HasSubstr("during the whole-body solve"));
  std::printf("failed %.2f s after the kill: %s\n", to_seconds(monotonic_ns() - killed),
              failed->error);

  // The next request waits for a worker; one arrives; the plan completes on it.
  observer.request(load(write_stand_motion("planner_worker_failure_stand", 1)), 2);
  const auto waiting = observer.wait(
      2, [](const mato_msg_PlanStatus& s) { return s.phase == mato_msg_PLAN_PHASE_WHOLEBODY; }, 60);
  ASSERT_TRUE(waiting);
  EXPECT_EQ(waiting->state, mato_msg_PLAN_RUNNING);
  EXPECT_STREQ(waiting->worker, "");  // nobody to give it to yet
  auto second_worker = start_wbd("fresh-wbd");
  const auto done = observer.wait_terminal(2, 120);
  ASSERT_TRUE(done);
  EXPECT_EQ(done->state, mato_msg_PLAN_NOT_CONVERGED) << Observer::error(*done);
  EXPECT_STREQ(done->worker, "fresh-wbd");
  EXPECT_EQ(done->iteration, 1u);
  EXPECT_GT(done->residuals.com, 0.0);  // a real WBD answer was compared with CEN
}

}  // namespace
}  // namespace mato::test::planner
