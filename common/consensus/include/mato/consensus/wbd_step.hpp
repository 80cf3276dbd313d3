#pragma once
// The WBD half of one alternating iteration, usable on its own (e.g. in the mato-wbd process):
// one Formulation 2 solve tracking the CEN reference, and what it sends back to CEN.
#include <string>

#include "mato/centroidal/reference.hpp"
#include "mato/consensus/options.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/motion/trajectory.hpp"
#include "mato/ocp/executor.hpp"
#include "mato/wholebody/centroidal_reference.hpp"
#include "mato/wholebody/solution.hpp"
#include "mato/wholebody/wholebody_solver.hpp"

namespace mato::consensus {

// Which WBD solve the alternation asks for.
struct WholeBodyTask {
  int iteration = 1;  // 1-based; iteration 1 tracks with MotionOptions::first_iteration_tracking
  // A later iteration continues from this solve (a fixed-count policy, not its last iteration):
  // it may stop early (ConsensusOptions::intermediate_fddp_iterations), as the iteration's CEN
  // solve did (ConsensusOptions::intermediate_centroidal).
  bool continued = false;
};

struct WbdStep {
  wholebody::WholeBodySolution solution;    // knots, FDDP result (status, xs, us)
  wholebody::WholeBodyReport report;        // warm-start and FDDP times
  centroidal::WholeBodyReference feedback;  // for CEN; empty when the solution is not usable
  motion::Trajectory trajectory;            // the whole-body trajectory
  double seconds = 0.0;                     // wall clock of the whole step

  // The solution can be used: FDDP converged, or stopped on its iteration budget or without
  // further descent with a dynamically feasible last iterate (gaps closed).
  bool usable() const;
  // Why the solution of `iteration` is not usable, as a plan's failure reason.
  std::string failure(int iteration) const;
};

// One WBD solve with the spec's wholebody_tracking as given (first_iteration_tracking is the
// alternation's business: wbd_iteration applies it).
// `previous`: the previous iteration's WBD solution, whose xs / us become the initial guess
// (nullptr: options.guess decides). The executor runs the per-knot derivatives (nullptr:
// serial). Never throws for an unsolvable reference (see solution.solver); throws mato::Error
// for a reference that does not fit the spec or a robot the spec is not for.
WbdStep wbd_step(const model::Robot& robot, const motion::MotionSpec& spec,
                 const wholebody::CentroidalReference& reference,
                 const wholebody::WholeBodyOptions& options,
                 const wholebody::WholeBodySolution* previous = nullptr,
                 ocp::Executor* executor = nullptr);

// The WBD solve of one alternating iteration as plan() and mato-wbd run it: with the consensus
// WBD options and the motion's tracking weights of that iteration
// (MotionOptions::tracking_in_iteration), and, when task.continued (a later iteration continues
// from it), stopped at options.intermediate_fddp_iterations; a continued solve that stops there
// unusable (gaps left) goes on from its last iterate with the full budget, so the cap never
// fails a plan. A final solve (not continued) whose constraint rows are left violated when its
// budget runs out goes on once more from its iterate, multipliers and penalty with a fresh
// budget, and the better of the two (rows) is returned.
WbdStep wbd_iteration(const model::Robot& robot, const motion::MotionSpec& spec,
                      const wholebody::CentroidalReference& reference,
                      const ConsensusOptions& options, const WholeBodyTask& task,
                      const wholebody::WholeBodySolution* previous = nullptr,
                      ocp::Executor* executor = nullptr);

}  // namespace mato::consensus
