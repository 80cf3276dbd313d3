#pragma once
// The CEN half of one alternating iteration, usable on its own (e.g. in the mato-cen process):
// one Formulation 1 solve tracking the latest WBD feedback, and what it sends to WBD.
#include "mato/centroidal/options.hpp"
#include "mato/centroidal/problem.hpp"
#include "mato/centroidal/reference.hpp"
#include "mato/centroidal/solution.hpp"
#include "mato/motion/trajectory.hpp"
#include "mato/wholebody/centroidal_reference.hpp"

namespace mato::consensus {

struct CenStep {
  centroidal::CentroidalResult result;       // trajectory, Ipopt statistics, warm start
  wholebody::CentroidalReference reference;  // for WBD; empty when the result is not usable
  motion::Trajectory trajectory;             // CEN as a motion::Trajectory (residuals, plots)
  double seconds = 0.0;                      // wall clock of the whole step

  // Ipopt converged (Success or Acceptable): only then is the reference sent on.
  bool usable() const { return result.success(); }
};

// `feedback`: the WBD reference of the previous iteration (nullptr in iteration 1: constant
// inertia I_crb(q0), no tracking cost). `previous`: the previous CEN result to warm-start from
// (nullptr: cold start). Never throws for an unsolvable spec (see result.stats); throws
// mato::Error for a feedback of the wrong size or with bad numbers.
CenStep cen_step(const centroidal::CentroidalProblem& problem,
                 const centroidal::CentroidalOptions& options,
                 const centroidal::WholeBodyReference* feedback = nullptr,
                 const centroidal::CentroidalResult* previous = nullptr);

}  // namespace mato::consensus
