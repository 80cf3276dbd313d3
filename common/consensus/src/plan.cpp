#include "mato/consensus/plan.hpp"

#include <atomic>
#include <optional>

#include <fmt/format.h>

#include "mato/centroidal/initial_guess.hpp"
#include "mato/centroidal/options.hpp"
#include "mato/centroidal/problem.hpp"
#include "mato/centroidal/to_trajectory.hpp"
#include "mato/consensus/alternation.hpp"
#include "mato/consensus/exchange.hpp"
#include "mato/consensus/srbm_ik.hpp"
#include "mato/consensus/wbd_step.hpp"
#include "mato/core/error.hpp"
#include "stopwatch.hpp"

namespace mato::consensus {

namespace {

// The whole-body half in this process: a Formulation 2 solve warm-started from the previous
// iteration's solution, or the IK fit of the SRBM+IK baseline.
class LocalWholeBody final : public WholeBodyLevel {
 public:
  LocalWholeBody(const model::Robot& robot, const motion::MotionSpec& spec,
                 const ConsensusOptions& options, ocp::Executor* executor,
                 const std::atomic<bool>* cancel)
      : robot_(robot), spec_(spec), options_(options), executor_(executor) {
    // A cancel stops the whole-body solve within one FDDP iteration, not only between solves.
    if (cancel)
      options_.wholebody.fddp.on_iteration = [cancel](const ocp::IterationLog&) {
        return !cancel->load();
      };
  }

  WholeBodyOutcome solve(const WholeBodyTask& task, const CenStep& cen) override {
    const bool ik = options_.planner == PlannerKind::SrbmIk;
    WbdStep step =
        ik ? ik_step(robot_, spec_, cen.reference, options_.wholebody)
           : wbd_iteration(robot_, spec_, cen.reference, options_, task,
                           options_.warm_start_wholebody && previous_ ? &*previous_ : nullptr,
                           executor_);
    const ocp::SolveResult& s = step.solution.solver;
    WholeBodyOutcome out;
    if (s.status == ocp::SolveStatus::Cancelled) {
      out.cancelled = true;
      out.reason = fmt::format("iteration {}: {}", task.iteration, s.message);
      out.seconds = step.seconds;
      out.status = s.status;
      out.message = s.message;
      return out;
    }
    out.returned = true;
    out.usable = ik ? !step.trajectory.empty() : step.usable();  // the IK fit is the plan itself
    if (!out.usable) out.reason = step.failure(task.iteration);
    out.seconds = step.seconds;
    out.status = s.status;
    out.message = s.message;
    out.solver_iterations = s.iterations;
    out.trajectory = std::move(step.trajectory);
    out.feedback = std::move(step.feedback);
    previous_ = std::move(step.solution);
    return out;
  }

 private:
  const model::Robot& robot_;
  const motion::MotionSpec& spec_;
  ConsensusOptions options_;  // a copy: its FDDP options carry the cancel check
  ocp::Executor* executor_;
  std::optional<wholebody::WholeBodySolution> previous_;  // the last WBD solution (warm start)
};

// Fig. 4's WBD-only plan: one whole-body solve (Ceres warm start, then FDDP) tracking the spec's
// seed, no CEN solve. The record's CEN half is the seed (0 Ipopt iterations).
PlanResult plan_wbd_only(const model::Robot& robot, const motion::MotionSpec& spec,
                         const centroidal::CentroidalProblem& problem,
                         const ConsensusOptions& options, const ProgressCallback& progress,
                         const std::atomic<bool>* cancel, ocp::Executor* executor) {
  const Stopwatch clock;
  PlanResult result;
  result.planner = PlannerKind::WbdOnly;
  IterationRecord record;
  record.iteration = 1;
  const auto report = [&](Progress::Stage stage) {
    if (!progress) return;
    progress(Progress{stage, 1, clock.seconds(), record});
  };
  report(Progress::Stage::Starting);
  const centroidal::CentroidalOptions cen_options =
      centroidal::with_motion_limits(options.centroidal, spec.options);
  const bool ellipsoid = options.centroidal.ellipsoid.value_or(problem.ellipsoid_default());
  const Stopwatch seed_clock;
  // The seed is no CEN solution: result.centroidal (and so the semi-axes) stays empty.
  const centroidal::CentroidalTrajectory seed =
      centroidal::guess_from_spec(problem, ellipsoid, cen_options.constraints.box_half_extent);
  result.centroidal_trajectory = centroidal::to_motion_trajectory(seed, problem);
  const wholebody::CentroidalReference reference = wholebody_reference(seed, problem);
  record.cen_s = seed_clock.seconds();
  record.cen_status = centroidal::SolveStatus::Success;
  record.cen_message = "no CEN solve: the spec's seed (centroidal::guess_from_spec)";
  record.cen_solver_iterations = 0;
  report(Progress::Stage::Centroidal);
  if (cancel && cancel->load()) {
    result.status = PlanStatus::Cancelled;
    result.reason = "cancelled before the whole-body solve";
    result.iterations.push_back(record);
    return result;
  }
  ConsensusOptions solve_options = options;
  if (cancel)
    solve_options.wholebody.fddp.on_iteration = [cancel](const ocp::IterationLog&) {
      return !cancel->load();
    };
  WbdStep step;
  try {
    step = wbd_iteration(robot, spec, reference, solve_options, {1, false}, nullptr, executor);
  } catch (const std::exception& e) {
    result.status = PlanStatus::Failed;
    result.reason = fmt::format("iteration 1: the whole-body solve threw: {}", e.what());
    result.iterations.push_back(record);
    return result;
  }
  const ocp::SolveResult& s = step.solution.solver;
  record.wbd_s = step.seconds;
  record.wbd_status = s.status;
  record.wbd_message = s.message;
  record.wbd_solver_iterations = s.iterations;
  record.wbd_ran = s.status != ocp::SolveStatus::Cancelled;
  const bool usable = step.usable();
  if (!step.trajectory.empty()) {
    record.residuals = motion::consensus_residuals(result.centroidal_trajectory, step.trajectory);
    result.trajectory = std::move(step.trajectory);
  }
  result.iterations.push_back(record);
  report(Progress::Stage::WholeBody);
  if (s.status == ocp::SolveStatus::Cancelled) {
    result.status = PlanStatus::Cancelled;
    result.reason = "cancelled during the whole-body solve of iteration 1";
  } else if (!usable) {
    result.status = PlanStatus::Failed;
    result.reason = step.failure(1);
  } else {
    result.status = PlanStatus::Done;
  }
  return result;
}

}  // namespace

PlanResult plan(const model::Robot& robot, const motion::MotionSpec& spec,
                const ConsensusOptions& options, const ProgressCallback& progress,
                const std::atomic<bool>* cancel, ocp::Executor* executor) {
  check_policy(options.policy);
  wholebody_options_for(options, true);  // a bad intermediate budget fails before any solve
  ensure(spec.robot == robot.config.robot,
         "motion '{}' is for robot '{}', the planner was given robot '{}'", spec.name, spec.robot,
         robot.config.robot);
  const centroidal::CentroidalProblem problem = centroidal::make_problem(spec, robot);
  if (options.planner == PlannerKind::WbdOnly) {
    PlanResult result = plan_wbd_only(robot, spec, problem, options, progress, cancel, executor);
    result.ellipsoid = false;  // no CEN solve, no ellipsoid variables
    return result;
  }
  const AlternationSettings settings = alternation_settings(options);
  LocalWholeBody wholebody(robot, spec, options, executor, cancel);
  PlanResult result = alternate(problem, settings, wholebody, progress, cancel);
  result.planner = options.planner;
  result.ellipsoid = settings.centroidal.ellipsoid.value_or(problem.ellipsoid_default());
  return result;
}

}  // namespace mato::consensus
