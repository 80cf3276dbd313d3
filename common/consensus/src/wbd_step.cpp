#include "mato/consensus/wbd_step.hpp"

#include <fmt/format.h>

#include "mato/consensus/exchange.hpp"
#include "mato/core/error.hpp"
#include "stopwatch.hpp"

namespace mato::consensus {

namespace {
// A last iterate whose gaps are this small is a dynamically consistent trajectory.
constexpr double kFeasibleGaps = 1e-6;
// The solve's constraint rows were left violated: its augmented-Lagrangian loop ran out of
// FDDP iterations before they held (the kept iterate then breaks a limit by more than the
// margin the rows are planned with).
bool rows_left_violated(const WbdStep& step, const wholebody::WholeBodyOptions& options) {
  return options.problem.constraints &&
         step.solution.constraints.violation > options.augmented_lagrangian.tolerance;
}
}  // namespace

bool WbdStep::usable() const {
  const ocp::SolveResult& s = solution.solver;
  if (solution.knots.empty() || trajectory.empty()) return false;
  if (s.solved()) return true;
  const bool stopped_early =
      s.status == ocp::SolveStatus::MaxIterations || s.status == ocp::SolveStatus::NoDescent;
  return stopped_early && s.gap_norm <= kFeasibleGaps;
}

std::string WbdStep::failure(int iteration) const {
  const ocp::SolveResult& s = solution.solver;
  return fmt::format("iteration {}: the whole-body solve ended {} (gaps {:.2e}): {}", iteration,
                     ocp::to_string(s.status), s.gap_norm, s.message);
}

WbdStep wbd_step(const model::Robot& robot, const motion::MotionSpec& spec,
                 const wholebody::CentroidalReference& reference,
                 const wholebody::WholeBodyOptions& options,
                 const wholebody::WholeBodySolution* previous, ocp::Executor* executor) {
  ensure(spec.robot == robot.config.robot,
         "motion '{}' is for robot '{}', the whole-body model is '{}'", spec.name, spec.robot,
         robot.config.robot);
  const Stopwatch clock;
  WbdStep step;
  std::optional<ocp::InitialGuess> guess;
  if (previous && !previous->solver.xs.empty())
    guess = ocp::InitialGuess{previous->solver.xs, previous->solver.us,
                              previous->constraints.multipliers, previous->constraints.penalty};
  step.solution =
      wholebody::solve_wholebody(robot, spec, reference, options, guess, executor, &step.report);
  if (step.solution.solver.status != ocp::SolveStatus::InvalidInitialGuess)
    step.trajectory = wholebody::to_trajectory(step.solution, robot.config.robot, spec.name);
  if (step.usable()) step.feedback = centroidal_feedback(step.trajectory, robot, spec);
  step.seconds = clock.seconds();
  return step;
}

WbdStep wbd_iteration(const model::Robot& robot, const motion::MotionSpec& spec,
                      const wholebody::CentroidalReference& reference,
                      const ConsensusOptions& options, const WholeBodyTask& task,
                      const wholebody::WholeBodySolution* previous, ocp::Executor* executor) {
  motion::MotionSpec tracked = spec;
  tracked.options.wholebody_tracking = tracking_for(spec, options.weights, task.iteration);
  WbdStep step = wbd_step(robot, tracked, reference, wholebody_options_for(options, task.continued),
                          previous, executor);
  if (step.solution.solver.xs.empty() || step.solution.solver.status == ocp::SolveStatus::Cancelled)
    return step;
  if (task.continued ? step.usable() : !rows_left_violated(step, options.wholebody)) return step;
  WbdStep resumed =
      wbd_step(robot, tracked, reference, options.wholebody, &step.solution, executor);
  resumed.seconds += step.seconds;
  resumed.solution.solver.iterations += step.solution.solver.iterations;
  // A final solve is resumed for its rows; the resumed one is kept only if it is better there.
  if (!task.continued && step.usable() &&
      !(resumed.usable() &&
        resumed.solution.constraints.violation < step.solution.constraints.violation)) {
    step.seconds = resumed.seconds;
    return step;
  }
  return resumed;
}

}  // namespace mato::consensus
