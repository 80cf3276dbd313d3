#pragma once
// Where a solve of a shooting problem starts: states and controls (one per node), and for a
// constrained solve the multipliers and penalty of a previous solve of the same problem.
#include <vector>

#include "mato/core/types.hpp"

namespace mato::ocp {

struct InitialGuess {
  std::vector<VecX> xs, us;  // horizon + 1 states, horizon controls (empty: the solver's default)
  // Multipliers per node (running nodes, then the terminal one; empty for nodes without rows)
  // and the penalty they were solved with (augmented_lagrangian.hpp); empty: start from zero.
  std::vector<VecX> multipliers;
  double penalty = 0.0;
};

}  // namespace mato::ocp
