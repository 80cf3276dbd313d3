// A plan's iterations through PlanStatus (services/common/plan_iterations.hpp): what mato-cen
// writes and `mato plan` reads back means the same iterations, and the same final residuals.
#include <vector>

#include <gtest/gtest.h>

#include "mato/consensus/plan_result.hpp"
#include "plan_iterations.hpp"

namespace mato::service {
namespace {

std::vector<consensus::IterationRecord> through_status(
    const std::vector<consensus::IterationRecord>& records) {
  std::vector<consensus::IterationRecord> back;
  for (const consensus::IterationRecord& r : records) back.push_back(from_summary(to_summary(r)));
  return back;
}

// Iteration 2 was cancelled during its WBD solve: the solve took time (0.4 s) but returned
// nothing, so its zero residuals compared nothing. Read back from PlanStatus, the plan still
// ends with iteration 1's residuals, as the planner's own result does; the time a solve took
// does not say whether it returned.
TEST(PlanIterations, AWholeBodySolveThatTookTimeButDidNotReturnComparedNothing) {
  consensus::IterationRecord first, second;
  first.iteration = 1, first.cen_s = 1.0, first.wbd_s = 0.5, first.wbd_ran = true;
  first.residuals = {0.1, 0.2, 0.3, 0.4, 0.5};
  second.iteration = 2, second.cen_s = 1.0, second.wbd_s = 0.4, second.wbd_ran = false;
  const std::vector<consensus::IterationRecord> records = {first, second};

  const mato_msg_IterationSummary summary = to_summary(second);
  EXPECT_EQ(summary.iteration, 2u);
  EXPECT_EQ(summary.wbd_solve_time_s, 0.4);
  EXPECT_FALSE(summary.wbd_ran);

  const std::vector<consensus::IterationRecord> back = through_status(records);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(back[0].wbd_ran);
  EXPECT_FALSE(back[1].wbd_ran);
  EXPECT_EQ(back[1].wbd_s, 0.4);
  const motion::ConsensusResiduals mine = consensus::final_residuals(records);
  const motion::ConsensusResiduals theirs = consensus::final_residuals(back);
  EXPECT_EQ(theirs.com, 0.1);
  EXPECT_EQ(theirs.ee, 0.2);
  EXPECT_EQ(theirs.am, 0.3);
  EXPECT_EQ(theirs.orientation, mine.orientation);
  EXPECT_EQ(theirs.inertia, 0.5);
}

// A WBD solve that returned within the clock's resolution (0 s) still compared the two levels.
TEST(PlanIterations, AWholeBodySolveThatReturnedCountsWhateverItsTime) {
  consensus::IterationRecord only;
  only.iteration = 1, only.cen_s = 0.2, only.wbd_s = 0.0, only.wbd_ran = true;
  only.residuals = {0.5, 0.6, 0.7, 0.8};
  const std::vector<consensus::IterationRecord> back = through_status({only});
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(back[0].wbd_ran);
  EXPECT_EQ(consensus::final_residuals(back).ee, 0.6);
  EXPECT_EQ(back[0].cen_s, 0.2);
  EXPECT_EQ(back[0].iteration, 1);
}

}  // namespace
}  // namespace mato::service
