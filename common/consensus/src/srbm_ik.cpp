#include "mato/consensus/srbm_ik.hpp"

#include "mato/core/error.hpp"
#include "mato/wholebody/warm_start.hpp"
#include "mato/wholebody/wholebody_problem.hpp"
#include "stopwatch.hpp"

namespace mato::consensus {

WbdStep ik_step(const model::Robot& robot, const motion::MotionSpec& spec,
                const wholebody::CentroidalReference& reference,
                const wholebody::WholeBodyOptions& options) {
  ensure(spec.robot == robot.config.robot,
         "motion '{}' is for robot '{}', the whole-body model is '{}'", spec.name, spec.robot,
         robot.config.robot);
  const Stopwatch clock;
  const wholebody::WholeBodyProblem problem(robot, spec, reference,
                                            wholebody::initial_state(robot, spec), options.problem);
  WbdStep step;
  ocp::InitialGuess fit =
      wholebody::warm_start(problem, options.warm_start, &step.report.warm_start);
  step.report.guess_seconds = step.report.warm_start.seconds;
  ocp::SolveResult result;
  result.status = ocp::SolveStatus::MaxIterations;  // no DDP iteration at all
  result.iterations = 0;
  result.message = "inverse kinematics only (Ceres fit: " + step.report.warm_start.message + ")";
  result.xs = std::move(fit.xs);
  result.us = std::move(fit.us);
  step.solution = wholebody::extract_solution(problem, std::move(result));
  step.trajectory = wholebody::to_trajectory(step.solution, robot.config.robot, spec.name);
  step.seconds = clock.seconds();
  return step;
}

}  // namespace mato::consensus
