#include "mato/consensus/wbd_only.hpp"

#include <fmt/format.h>

#include <optional>

#include "mato/centroidal/initial_guess.hpp"
#include "mato/centroidal/to_trajectory.hpp"
#include "mato/consensus/exchange.hpp"
#include "mato/consensus/residuals.hpp"
#include "mato/motion/residuals.hpp"
#include "stopwatch.hpp"

namespace mato::consensus {

PlanResult wbd_only(const centroidal::CentroidalProblem& problem, const model::Robot& robot,
                    const centroidal::CentroidalOptions& centroidal, WholeBodyLevel& wholebody,
                    const ProgressCallback& progress, const std::atomic<bool>* cancel) {
  const Stopwatch clock;
  PlanResult result;
  result.planner = PlannerKind::WbdOnly;
  result.ellipsoid = false;  // no CEN solve, no ellipsoid variables
  IterationRecord record;
  record.iteration = 1;
  const auto report = [&](Progress::Stage stage) {
    if (!progress) return;
    progress(Progress{stage, 1, clock.seconds(), record});
  };
  const auto stop = [&](PlanStatus status, std::string reason) {
    result.status = status;
    result.reason = std::move(reason);
    result.iterations.push_back(record);
    return result;
  };
  report(Progress::Stage::Starting);
  const centroidal::CentroidalOptions cen_options =
      centroidal::with_motion_limits(centroidal, problem.spec.options);
  const bool ellipsoid = centroidal.ellipsoid.value_or(problem.ellipsoid_default());
  const Stopwatch seed_clock;
  // The seed stands where a CEN solution would: what the level sends on and compares with.
  CenStep seed;
  seed.result.trajectory =
      centroidal::guess_from_spec(problem, ellipsoid, cen_options.constraints.box_half_extent);
  seed.result.stats.status = centroidal::SolveStatus::Success;
  seed.result.stats.reason = "no CEN solve: the spec's seed (centroidal::guess_from_spec)";
  seed.trajectory = centroidal::to_motion_trajectory(seed.result.trajectory, problem);
  seed.reference = wholebody_reference(seed.result.trajectory, problem);
  seed.seconds = seed_clock.seconds();
  result.centroidal_trajectory = seed.trajectory;
  record.cen_s = seed.seconds;
  record.cen_status = seed.result.stats.status;
  record.cen_message = seed.result.stats.reason;
  record.cen_solver_iterations = 0;
  report(Progress::Stage::Centroidal);
  if (cancel && cancel->load())
    return stop(PlanStatus::Cancelled, "cancelled before the whole-body solve");

  std::optional<WholeBodyOutcome> wbd;
  try {
    wbd = wholebody.solve(WholeBodyTask{1, false}, seed);
  } catch (const std::exception& e) {
    return stop(PlanStatus::Failed,
                fmt::format("iteration 1: the whole-body solve threw: {}", e.what()));
  }
  record_wholebody_stats(*wbd, record);
  if (!wbd->returned) {
    if (wbd->cancelled)
      return stop(PlanStatus::Cancelled, "cancelled during the whole-body solve of iteration 1");
    return stop(PlanStatus::Failed, wbd->reason);
  }
  record.wbd_ran = true;
  if (!wbd->trajectory.empty()) {
    try {
      record.residuals = iteration_residuals(seed, wbd->trajectory, robot);
    } catch (const std::exception& e) {  // e.g. an answer on another time grid
      return stop(PlanStatus::Failed,
                  fmt::format("iteration 1: the whole-body trajectory cannot be compared with "
                              "the seed: {}",
                              e.what()));
    }
    result.trajectory = std::move(wbd->trajectory);
  }
  result.iterations.push_back(record);
  report(Progress::Stage::WholeBody);
  if (!wbd->usable) {
    result.status = PlanStatus::Failed;
    result.reason = wbd->reason;
  } else {
    result.status = PlanStatus::Done;
  }
  return result;
}

}  // namespace mato::consensus
