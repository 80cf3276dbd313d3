#include "mato/consensus/plan.hpp"

#include <atomic>
#include <optional>

#include <fmt/format.h>

#include "mato/centroidal/options.hpp"
#include "mato/centroidal/problem.hpp"
#include "mato/consensus/alternation.hpp"
#include "mato/consensus/srbm_ik.hpp"
#include "mato/consensus/wbd_only.hpp"
#include "mato/consensus/wbd_step.hpp"
#include "mato/core/error.hpp"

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
  LocalWholeBody wholebody(robot, spec, options, executor, cancel);
  if (options.planner == PlannerKind::WbdOnly)
    return wbd_only(problem, robot, options.centroidal, wholebody, progress, cancel);
  const AlternationSettings settings = alternation_settings(options);
  PlanResult result = alternate(problem, robot, settings, wholebody, progress, cancel);
  result.planner = options.planner;
  result.ellipsoid = settings.centroidal.ellipsoid.value_or(problem.ellipsoid_default());
  return result;
}

}  // namespace mato::consensus
