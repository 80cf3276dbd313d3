#include "mato/wholebody/wholebody_solver.hpp"

#include <chrono>

#include <fmt/format.h>

#include "mato/wholebody/constrained_wholebody_problem.hpp"

namespace mato::wholebody {

WholeBodySolution solve_wholebody(const model::Robot& robot, const motion::MotionSpec& spec,
                                  const CentroidalReference& reference,
                                  const WholeBodyOptions& options,
                                  const std::optional<ocp::InitialGuess>& guess,
                                  ocp::Executor* executor, WholeBodyReport* report) {
  using Clock = std::chrono::steady_clock;
  WholeBodyProblem problem(robot, spec, reference, initial_state(robot, spec), options.problem);
  const auto t0 = Clock::now();
  WholeBodyReport local;
  ocp::InitialGuess start;
  if (guess) {
    start = *guess;
  } else if (options.guess == GuessKind::WarmStart) {
    start = warm_start(problem, options.warm_start, &local.warm_start);
  } else {
    start = standing_guess(problem);
  }
  const auto t1 = Clock::now();
  ocp::SerialExecutor serial;
  ocp::Executor& exec = executor ? *executor : serial;
  ocp::SolveResult result;
  ocp::ConstraintReport constraints;
  if (options.problem.constraints) {
    ConstrainedWholeBodyProblem constrained(problem);
    result = ocp::solve_augmented_lagrangian(constrained, std::move(start), options.fddp,
                                             options.augmented_lagrangian, exec, &constraints);
    // The constraint figures travel with the solver's words (also through mato-wbd).
    const ocp::GroupViolation* worst = nullptr;
    for (const ocp::GroupViolation& g : constraints.groups) {
      // The foothold's proximal rows are judged by the anchors' move, printed on its own.
      if (g.kind == ocp::ConstraintKind::Proximal) continue;
      if (!worst || g.worst > worst->worst) worst = &g;
    }
    if (constraints.log.empty()) {
      // The first FDDP solve ended (cancelled, failed) before its rows were ever evaluated.
      result.message += "; constraints not evaluated (no outer iteration finished)";
    } else {
      result.message += fmt::format(
          "; constraints {} after {} outer iterations: worst {} {:.2e} at node {}, "
          "anchors {:.1e} (m; forces in body weights)",
          constraints.satisfied ? "hold" : "VIOLATED", constraints.log.size(),
          worst ? worst->name : "-", worst ? worst->worst : 0.0, worst ? worst->node : -1,
          constraints.anchor_moved);
    }
  } else {
    ocp::FddpSolver solver(problem.problem(), options.fddp);
    result = solver.solve(std::move(start.xs), std::move(start.us), exec);
  }
  local.guess_seconds = std::chrono::duration<double>(t1 - t0).count();
  local.solve_seconds = std::chrono::duration<double>(Clock::now() - t1).count();
  if (report) *report = local;
  WholeBodySolution solution = extract_solution(problem, std::move(result));
  solution.constraints = std::move(constraints);
  return solution;
}

}  // namespace mato::wholebody
