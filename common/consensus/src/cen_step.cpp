#include "mato/consensus/cen_step.hpp"

#include "mato/centroidal/solve.hpp"
#include "mato/centroidal/to_trajectory.hpp"
#include "mato/consensus/exchange.hpp"
#include "stopwatch.hpp"

namespace mato::consensus {

CenStep cen_step(const centroidal::CentroidalProblem& problem, const centroidal::CentroidalOptions& options,
                 const centroidal::WholeBodyReference* feedback, const centroidal::CentroidalResult* previous) {
  const Stopwatch clock;
  CenStep step;
  centroidal::SolveInputs inputs;
  inputs.reference = feedback;
  inputs.warm_start = previous;
  step.result = centroidal::solve(problem, options, inputs);
  if (!step.result.trajectory.knots.empty())
    step.trajectory = centroidal::to_motion_trajectory(step.result.trajectory, problem);
  if (step.usable()) step.reference = wholebody_reference(step.result.trajectory, problem);
  step.seconds = clock.seconds();
  return step;
}

}  // namespace mato::consensus
