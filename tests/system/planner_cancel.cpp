// A PlanCancel that arrives while mato-wbd solves the whole-body half of a long motion (the
// parkour, 2.4 s of motion, with its full FDDP budget) stops that solve after the FDDP iteration
// in progress: mato-cen publishes CANCELLED and mato-wbd answers the iteration as cancelled, both
// within 0.5 s of the cancel, and the worker is free for the next plan at once instead of at the
// end of its solve.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <gmock/gmock.h>

#include "mato/dds/convert_consensus.hpp"
#include "planner_test_support.hpp"

namespace mato::test::planner {
namespace {

using ::testing::HasSubstr;

constexpr const char* kWorker = "cancel-wbd";

class PlannerCancel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cen_ = start_cen();
    // The full FDDP budget (400) also for the first of the parkour's iterations (else 100): its
    // solve then lasts well past the moment of the cancel, however fast the machine.
    const std::string config = std::string(MATO_BINARY_DIR) + "/planner_cancel_wbd.yaml";
    std::ofstream(config) << "solver:\n  intermediate_fddp_iterations: 0\n";
    wbd_ = std::make_unique<ChildProcess>(
        MATO_WBD_EXECUTABLE,
        std::vector<std::string>{"--config", config, "--robots", kRobots, "--worker", kWorker});
  }
  static void TearDownTestSuite() {
    wbd_.reset();
    cen_.reset();
  }
  static std::unique_ptr<ChildProcess> cen_, wbd_;
};
std::unique_ptr<ChildProcess> PlannerCancel::cen_, PlannerCancel::wbd_;

// mato-wbd's answers to plan `id`, as a client of the worker sees them.
class Answers {
 public:
  explicit Answers(std::uint64_t id) : id_(id) {}
  // The first answer to iteration `iteration` within `timeout_s` (nullopt: none).
  std::optional<dds::WholeBodyAnswer> wait(std::uint32_t iteration, double timeout_s) {
    const Nanoseconds end = monotonic_ns() + to_nanoseconds(timeout_s);
    for (;;) {
      for (auto& r : reader_.take_valid(16)) {
        if (!r.meta.instance_alive || r.data->plan_id != id_ || r.data->iteration != iteration)
          continue;
        return dds::from_msg(r.data.get());
      }
      if (monotonic_ns() >= end) return std::nullopt;
      reader_.wait_for_data(10'000'000);
    }
  }

 private:
  std::uint64_t id_;
  dds::Participant participant_{dds::DomainConfig::from_environment()};
  dds::Reader<mato_msg_WholeBodyReference> reader_{participant_, dds::topics::wholebody_reference};
};

TEST_F(PlannerCancel, CancelDuringTheWholeBodySolveEndsItWithinHalfASecond) {
  constexpr std::uint64_t kId = 4101;
  Observer observer;
  Answers answers(kId);
  observer.request(load(kDeploy + "/motions/parkour.yaml"), kId);
  const auto wholebody = observer.wait(
      kId,
      [](const mato_msg_PlanStatus& s) {
        return s.state == mato_msg_PLAN_RUNNING && s.phase == mato_msg_PLAN_PHASE_WHOLEBODY &&
               std::string(dds::text_of(s.worker)) == kWorker;
      },
      180);
  ASSERT_TRUE(wholebody && wholebody->phase == mato_msg_PLAN_PHASE_WHOLEBODY)
      << "the WBD solve never started";
  // Past the warm start (a Ceres fit of about 2 s here, not interruptible) into the FDDP
  // iterations (tens of ms each): the cancel arrives mid-solve.
  ASSERT_FALSE(answers.wait(1, 4.0))
      << "iteration 1's WBD solve ended before the cancel; it is too short to test";

  const Nanoseconds cancelled_at = monotonic_ns();
  observer.cancel(kId, "test: cancelled mid-WBD");
  const auto status = observer.wait_terminal(kId, 10);
  const double status_s = to_seconds(monotonic_ns() - cancelled_at);
  const auto answer = answers.wait(1, 10);
  const double answer_s = to_seconds(monotonic_ns() - cancelled_at);
  ASSERT_TRUE(status);
  EXPECT_EQ(status->state, mato_msg_PLAN_CANCELLED) << Observer::error(*status);
  EXPECT_EQ(Observer::error(*status), "test: cancelled mid-WBD");
  // The terminal status lists iteration 1 as it ended: its WBD solve returned nothing
  // (wbd_ran false), so a reader's final residuals are not its zeros.
  const std::vector<mato_msg_IterationSummary>& listed = observer.iterations(kId);
  ASSERT_EQ(listed.size(), 1u);
  EXPECT_FALSE(listed[0].wbd_ran);
  ASSERT_TRUE(answer) << "mato-wbd never answered the cancelled iteration";
  EXPECT_FALSE(answer->usable);
  EXPECT_THAT(answer->reason, HasSubstr("test: cancelled mid-WBD"));
  EXPECT_THAT(answer->stats.message, HasSubstr("cancelled after"));
  EXPECT_GT(answer->stats.solver_iterations, 0);
  std::printf(
      "cancel -> CANCELLED status %.3f s, -> cancelled WBD answer %.3f s (%d FDDP iterations, '%s')\n",
      status_s, answer_s, answer->stats.solver_iterations, answer->stats.message.c_str());
  EXPECT_LT(status_s, 0.5);
  EXPECT_LT(answer_s, 0.5);

  // The worker is free: the next plan is served by it.
  observer.request(load(write_stand_motion("planner_cancel_stand", 1)), kId + 1);
  const auto next = observer.wait_terminal(kId + 1, 120);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->state, mato_msg_PLAN_NOT_CONVERGED) << Observer::error(*next);
}

}  // namespace
}  // namespace mato::test::planner
