#pragma once
// A constrained solve: an augmented-Lagrangian outer loop around FDDP (as ALTRO and Crocoddyl's
// constrained solvers do), for any ConstrainedProblem (constrained_problem.hpp).
//
// Each outer iteration solves the problem with every node's constraint rows in its cost as the
// Powell-Hestenes-Rockafellar term of their current multipliers and penalty
// (node_constraints.hpp), warm-started from the last iterate. Between solves:
//   * the proximal rows' anchors move to where the new iterate puts them
//     (ConstrainedProblem::hold_anchors);
//   * the multipliers take the first-order update lambda <- lambda + rho g (projected on
//     lambda >= 0 for inequalities);
//   * the penalty rho grows by `penalty_factor` when the largest violation did not fall below
//     `required_decrease` of the previous one.
// It stops when the largest normalised violation is below `tolerance`, the anchors moved less
// than `anchor_tolerance` and the last FDDP solve was feasible, or when the outer or the FDDP
// iteration budget is spent. It returns the best feasible iterate (one whose rows hold beats one
// whose rows do not; then the least of violation and anchor offset, each relative to its
// tolerance), with the anchors and multipliers it was solved with.
#include <string>
#include <vector>

#include "mato/ocp/constrained_problem.hpp"
#include "mato/ocp/executor.hpp"
#include "mato/ocp/fddp.hpp"
#include "mato/ocp/initial_guess.hpp"

namespace mato::ocp {

struct AugmentedLagrangianOptions {
  int max_outer_iterations = 12;
  // On the largest violation, in the rows' own (normalised) unit.
  double tolerance = 2e-3;
  // On the anchors' move, in the anchors' own unit.
  double anchor_tolerance = 2e-3;
  // The fixed penalty of proximal rows, moderate so that anchors can still move between solves.
  double proximal_penalty = 1000.0;
  double initial_penalty = 1000.0;
  double penalty_factor = 10.0;
  double max_penalty = 1e6;
  double required_decrease = 0.25;
  int inner_iterations = 60;  // FDDP budget of every outer iteration after the first
};

// The worst violation of one constraint group over the whole horizon.
struct GroupViolation {
  std::string name;
  double worst = 0.0;  // normalised
  int node = -1;       // where (running node index; the horizon = terminal)
  ConstraintKind kind = ConstraintKind::Inequality;
};

struct OuterIterationLog {
  int fddp_iterations = 0;
  double cost = 0.0;
  double violation = 0.0;     // largest normalised violation after the solve
  double penalty = 0.0;       // rho used in the solve
  double anchor_moved = 0.0;  // how far the anchors moved after it
};

struct ConstraintReport {
  std::vector<GroupViolation> groups;  // every group present, in first-seen order
  std::vector<OuterIterationLog> log;
  double violation = 0.0;     // largest normalised violation of the returned iterate
  double anchor_moved = 0.0;  // the anchors' distance from where the returned iterate puts them
  bool satisfied = false;     // violation <= tolerance and anchor_moved <= anchor_tolerance
  // The multipliers (per node, running then terminal; empty for nodes without constraints) and
  // the penalty the returned iterate was solved with: a later solve of the same problem starts
  // from them (InitialGuess).
  std::vector<VecX> multipliers;
  double penalty = 0.0;
};

// The violations of every constraint group at (xs, us) (evaluates the problem's nodes).
ConstraintReport constraint_violations(const ConstrainedProblem& problem,
                                       const std::vector<VecX>& xs, const std::vector<VecX>& us);

// Solves `problem` from `start` with its constraints. `fddp`: the FDDP options; its
// max_iterations bounds the iterations summed over all outer iterations, and every solve after
// the first takes at most options.inner_iterations of them. The returned SolveResult is the last
// FDDP solve's with the iterations summed; `report` gets the constraint figures. Multipliers of
// `start` whose layout matches the problem's are taken over with their penalty (at least
// options.initial_penalty); otherwise every multiplier starts at zero. Anchors are first moved
// to (start.xs, start.us) when it has one state per node and one control per running node.
SolveResult solve_augmented_lagrangian(ConstrainedProblem& problem, InitialGuess start,
                                       const FddpOptions& fddp,
                                       const AugmentedLagrangianOptions& options,
                                       Executor& executor, ConstraintReport* report = nullptr);

}  // namespace mato::ocp
