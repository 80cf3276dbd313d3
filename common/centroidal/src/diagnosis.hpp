#pragma once
// Turning a failed solve into one sentence a person can act on: which constraints are violated
// at the point Ipopt stopped, and what in a motion spec usually causes that.
#include <string>

#include "mato/centroidal/nlp.hpp"

namespace mato::centroidal::detail {

// `what` is the solver outcome ("Ipopt converged to a point of local infeasibility").
std::string explain_failure(const CentroidalNlp& nlp, const double* x, const std::string& what,
                            const CentroidalOptions& options);

// Likely cause of violated constraints of this kind.
std::string likely_cause(ConstraintKind kind, const CentroidalOptions& options);

}  // namespace mato::centroidal::detail
