#pragma once
// Dense convex QP solver for the MPC: Goldfarb-Idnani dual active-set method with an
// orthogonal (Q R) factorization of the active constraints that is updated, never recomputed,
// as constraints enter and leave. See docs/qp.md.
//
//   qp::Problem problem(n, m);   qp::Workspace ws(n, m);   qp::Result result(n, m);
//   ... fill problem ...
//   qp::solve(problem, settings, ws, result);                  // cold start
//   ... next tick: update problem in place ...
//   qp::solve(problem, settings, result.active, ws, result);   // warm start
//
// After the workspace and result are sized, neither call allocates.
#include "mato/qp/problem.hpp"
#include "mato/qp/result.hpp"
#include "mato/qp/settings.hpp"
#include "mato/qp/workspace.hpp"

namespace mato::qp {

// Cold start: from the unconstrained minimizer (equalities first).
Status solve(const Problem& problem, const Settings& settings, Workspace& workspace,
             Result& result);

// Warm start from a guess of the active set, typically the previous solve's result.active (it
// may alias result.active). Guessed constraints that are linearly dependent or whose
// multipliers come out with the wrong sign are dropped, so any guess is safe.
Status solve(const Problem& problem, const Settings& settings, const ActiveSet& guess,
             Workspace& workspace, Result& result);

// The active-set guess implied by a primal point: every row or bound within `tolerance`
// (absolute, after dividing a row by its norm) of a finite bound. `out` must be sized.
void active_set_at(const Problem& problem, const VecX& x, double tolerance, ActiveSet& out);

}  // namespace mato::qp
