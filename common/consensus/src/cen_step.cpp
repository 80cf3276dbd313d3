#include "mato/consensus/cen_step.hpp"

#include <optional>

#include "mato/centroidal/solve.hpp"
#include "mato/centroidal/to_trajectory.hpp"
#include "mato/consensus/exchange.hpp"
#include "stopwatch.hpp"

namespace mato::consensus {

CenStep cen_step(const centroidal::CentroidalProblem& problem,
                 const centroidal::CentroidalOptions& options,
                 const centroidal::WholeBodyReference* feedback,
                 const centroidal::CentroidalResult* previous) {
  const Stopwatch clock;
  CenStep step;
  // Knot 0 is the spec's initial configuration q0, which CEN fixes with its own I_crb(q0); the
  // WBD's I_crb at knot 0 is of the same configuration but may differ by round-off (its q0 comes
  // from its own initial-state fit), and rho of (3b) is taken from it. Use CEN's own value so that
  // the fixed knot stays exactly consistent.
  std::optional<centroidal::WholeBodyReference> aligned;
  if (feedback && !feedback->knots.empty()) {
    aligned = *feedback;
    aligned->knots.front().inertia = problem.initial_inertia;
  }
  centroidal::SolveInputs inputs;
  inputs.reference = aligned ? &*aligned : nullptr;
  inputs.warm_start = previous;
  step.result = centroidal::solve(problem, options, inputs);
  if (!step.result.trajectory.knots.empty())
    step.trajectory = centroidal::to_motion_trajectory(step.result.trajectory, problem);
  if (step.usable()) step.reference = wholebody_reference(step.result.trajectory, problem);
  step.seconds = clock.seconds();
  return step;
}

}  // namespace mato::consensus
