#pragma once
// One centroidal solve (Formulation 1 on Ipopt). Never throws for an infeasible or
// contradictory spec: the status and reason of the result say what happened. Throws
// mato::Error only for malformed inputs (a reference or warm start of the wrong size).
#include "mato/centroidal/options.hpp"
#include "mato/centroidal/problem.hpp"
#include "mato/centroidal/reference.hpp"
#include "mato/centroidal/solution.hpp"

namespace mato::centroidal {

struct SolveInputs {
  // The whole-body reference: Psi_cen, and I_crb for l = I omega (ellipsoid off) or for the
  // inertia tracking and rho (ellipsoid on). Null in the first alternating iteration.
  const WholeBodyReference* reference = nullptr;
  // A previous result to start from (its primal-dual point when the NLP has the same shape,
  // else its trajectory). Without it the reference, else the spec, gives the starting point.
  const CentroidalResult* warm_start = nullptr;
};

CentroidalResult solve(const CentroidalProblem& problem, const CentroidalOptions& options = {},
                       const SolveInputs& inputs = {});

}  // namespace mato::centroidal
