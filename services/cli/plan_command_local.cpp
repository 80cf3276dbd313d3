// `mato plan --local`: the same alternation as mato-cen + mato-wbd (consensus::plan, default
// options, the spec's iteration count), in this process, without DDS; or, with --planner, the
// SRBM+IK or WBD-only baseline, and with --weights paper the paper-like weight policy.
#include <filesystem>

#include "mato/consensus/plan.hpp"
#include "mato/core/clock.hpp"
#include "mato/model/urdf_loader.hpp"
#include "plan_command.hpp"

namespace mato::cli::plan {

Outcome plan_local(const motion::MotionSpec& spec, const std::string& robots_dir, bool quiet,
                   const LocalPlan& how) {
  const model::Robot robot =
      model::load_robot((std::filesystem::path(robots_dir) / (spec.robot + ".yaml")).string());
  consensus::ConsensusOptions options;
  options.policy = how.settle ? consensus::ConsensusPolicy::converged(
                                    *how.settle, spec.options.consensus_iterations)
                              : consensus::ConsensusPolicy::from_spec(spec);
  options.weights = how.weights;
  options.planner = how.planner;
  ProgressLine line;
  const auto progress = [&](const consensus::Progress& p) {
    if (quiet || p.stage == consensus::Progress::Stage::Starting) return;
    const bool wbd = p.stage == consensus::Progress::Stage::WholeBody;
    line.show(progress_text(p.record.iteration, p.max_iterations, wbd ? "WBD done" : "CEN done",
                            wbd ? &p.record.residuals : nullptr, p.elapsed_s),
              true);
  };
  const Nanoseconds start = monotonic_ns();
  const consensus::PlanResult result = consensus::plan(robot, spec, options, progress);
  line.finish();
  Outcome o;
  o.elapsed_s = to_seconds(monotonic_ns() - start);
  o.status = result.status == consensus::PlanStatus::Done        ? "done"
             : result.status == consensus::PlanStatus::Cancelled ? "cancelled"
                                                                 : "failed";
  o.reason = result.reason;
  for (const consensus::IterationRecord& r : result.iterations)
    o.iterations.push_back({r.iteration, r.cen_s, r.wbd_s, r.residuals, r.wbd_message, r.wbd_ran});
  if (result.done()) o.trajectory = result.trajectory;
  o.record = report::record_of(result, "");
  o.planner_ended = true;
  o.planner = result.planner;
  return o;
}

}  // namespace mato::cli::plan
