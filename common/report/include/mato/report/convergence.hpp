#pragma once
// How many alternating iterations the convergence stop needs (consensus::ConsensusPolicy::
// converged, `mato plan --until-settled`), read off a plan's residuals per iteration.
#include <optional>
#include <vector>

#include "mato/report/plan_record.hpp"

namespace mato::report {

// What `mato report --compute` plans the settled runs with (variants settled, paper_settled):
// every residual within 5 % of the iteration before, at most 8 iterations.
inline constexpr double kSettleRelativeChange = 0.05;
inline constexpr int kSettleBudget = 8;

// The iteration after which the convergence stop with `relative_change` ends the alternation:
// the first iteration, from the second whose WBD ran on, whose CoM, EE and AM residuals each
// moved from those of the previous such iteration by at most `relative_change` of the larger
// of the two (consensus::settled: the same test the planner stops on); nullopt when no
// iteration did.
std::optional<int> settled_after(const std::vector<IterationTimes>& iterations,
                                 double relative_change);

}  // namespace mato::report
