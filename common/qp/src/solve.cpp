#include "mato/qp/solve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dual_active_set.hpp"
#include "reduction.hpp"
#include "validate.hpp"

namespace mato::qp {
namespace {

using detail::DualActiveSet;
using detail::HessianOutcome;
using detail::IterationOutcome;

Status invalid(Result& result, InputIssue issue) {
  result.status = Status::InvalidInput;
  result.issue = issue;
  result.objective = std::numeric_limits<double>::quiet_NaN();
  return result.status;
}

// For semidefinite P: is d = x_k - x_{k-1} (reduced) a direction along which the objective
// decreases without bound while every constraint stays satisfied? Checks, with relative
// tolerance eps: P d ~ 0, q' d < 0, and d in the recession cone of the feasible set.
bool is_unbounded_direction(const Problem& problem, const Settings& settings, Workspace& ws,
                            VecX& direction) {
  const double eps = settings.unboundedness_tolerance;
  const double scale = direction.lpNorm<Eigen::Infinity>();
  if (!(scale > 0.0) || !std::isfinite(scale)) return false;
  direction /= scale;
  if (!(problem.q.dot(direction) < -eps * std::max(1.0, problem.q.lpNorm<Eigen::Infinity>())))
    return false;
  ws.gradient.noalias() = problem.P * direction;
  if (ws.gradient.lpNorm<Eigen::Infinity>() >
      eps * std::max(1.0, problem.P.lpNorm<Eigen::Infinity>()))
    return false;
  for (int j = 0; j < ws.n; ++j) {
    if (std::isfinite(problem.x_max[j]) && direction[j] > eps) return false;
    if (std::isfinite(problem.x_min[j]) && direction[j] < -eps) return false;
  }
  for (int i = 0; i < ws.m; ++i) {
    const double along = problem.C.row(i).dot(direction);
    const double tolerance = eps * std::max(1.0, ws.row_norm[i]);
    if (std::isfinite(problem.u[i]) && along > tolerance) return false;
    if (std::isfinite(problem.l[i]) && along < -tolerance) return false;
  }
  return true;
}

Status finish(DualActiveSet& engine, IterationOutcome outcome, Result& result) {
  switch (outcome) {
    case IterationOutcome::Optimal:
      engine.write_solution(result);
      result.status = Status::Solved;
      break;
    case IterationOutcome::Infeasible:
      engine.write_infeasibility_certificate(result);
      result.status = Status::PrimalInfeasible;
      break;
    case IterationOutcome::IterationLimit:
      engine.write_solution(result);
      result.objective = std::numeric_limits<double>::quiet_NaN();
      result.status = Status::IterationLimit;
      break;
  }
  return result.status;
}

// Proximal-point iterations for semidefinite P: each subproblem
//   min 1/2 x'(P + delta I)x + (c - delta x_prev)'x  over the same constraints
// reuses the factorization and the active set of the previous one.
Status solve_proximal(const Problem& problem, const Settings& settings, Workspace& ws,
                      DualActiveSet& engine, int max_iterations, Result& result) {
  const int nf = ws.num_free;
  ws.x_previous.head(nf).setZero();
  for (int k = 1; k <= settings.max_proximal_iterations; ++k) {
    result.proximal_iterations = k;
    ws.c.head(nf) = ws.c_base.head(nf) - ws.delta * ws.x_previous.head(nf);
    engine.restart();
    IterationOutcome outcome = engine.iterate(result.iterations, max_iterations);
    if (outcome == IterationOutcome::Optimal) {
      // With H + delta I nearly singular, x = L^-T (Q t - g) cancels large terms (g ~ c /
      // sqrt(delta)); refinement recovers the digits so that the proximal steps can converge.
      engine.refine();
      outcome = engine.iterate(result.iterations, max_iterations);
    }
    if (outcome != IterationOutcome::Optimal) return finish(engine, outcome, result);
    ws.scratch.head(nf) = ws.x_reduced.head(nf) - ws.x_previous.head(nf);
    const double change = ws.scratch.head(nf).lpNorm<Eigen::Infinity>();
    const double size = nf > 0 ? ws.x_reduced.head(nf).lpNorm<Eigen::Infinity>() : 0.0;
    if (change <= settings.proximal_tolerance * std::max(1.0, size))
      return finish(engine, outcome, result);
    // The full-length step (zero on fixed variables) as a candidate ray.
    ws.primal_step.setZero();
    for (int r = 0; r < nf; ++r) ws.primal_step[ws.free_vars[r]] = ws.scratch[r];
    if (is_unbounded_direction(problem, settings, ws, ws.primal_step)) {
      result.x = ws.primal_step;
      result.y.setZero();
      result.z.setZero();
      result.objective = -std::numeric_limits<double>::infinity();
      result.status = Status::DualInfeasible;
      return result.status;
    }
    ws.x_previous.head(nf) = ws.x_reduced.head(nf);
  }
  engine.write_solution(result);
  result.objective = std::numeric_limits<double>::quiet_NaN();
  result.status = Status::IterationLimit;
  return result.status;
}

Status solve_impl(const Problem& problem, const Settings& settings, const ActiveSet* guess,
                  Workspace& ws, Result& result) {
  if (result.x.size() != ws.n || result.y.size() != ws.m) result.resize(ws.n, ws.m);
  result.iterations = 0;
  result.warm_start_accepted = 0;
  result.proximal_iterations = 0;
  result.regularization = 0.0;
  result.issue = {};

  if (InputIssue issue = detail::validate(problem, settings, ws.n, ws.m);
      issue.kind != InputIssue::Kind::None)
    return invalid(result, issue);
  if (guess != nullptr) {
    if (static_cast<int>(guess->rows.size()) != ws.m ||
        static_cast<int>(guess->vars.size()) != ws.n)
      return invalid(result, {InputIssue::Kind::Size, "guess", -1, -1});
    // Copied first: the caller may pass result.active, which the solve overwrites.
    std::copy(guess->rows.begin(), guess->rows.end(), ws.guess.rows.begin());
    std::copy(guess->vars.begin(), guess->vars.end(), ws.guess.vars.begin());
  }
  const int max_iterations =
      settings.max_iterations > 0 ? settings.max_iterations : 10 * (ws.n + ws.m) + 100;

  detail::eliminate_fixed_variables(problem, ws);
  const detail::HessianFactorization hessian =
      detail::factorize_reduced_hessian(problem, settings, ws);
  if (hessian.outcome == HessianOutcome::NotConvex)
    return invalid(result, {InputIssue::Kind::NotConvex, "P", hessian.variable, -1});
  result.regularization = ws.delta;

  DualActiveSet engine(problem, settings, ws);
  engine.reset();
  if (const int row = engine.violated_constant_row(); row >= 0) {
    engine.write_constant_row_certificate(row, result);
    result.status = Status::PrimalInfeasible;
    return result.status;
  }
  engine.add_equalities();
  if (guess != nullptr) result.warm_start_accepted = engine.add_guess(ws.guess);

  if (hessian.outcome == HessianOutcome::Regularized)
    return solve_proximal(problem, settings, ws, engine, max_iterations, result);
  ws.c.head(ws.num_free) = ws.c_base.head(ws.num_free);
  engine.restart();
  IterationOutcome outcome = engine.iterate(result.iterations, max_iterations);
  if (outcome == IterationOutcome::Optimal) {
    // The steps accumulate rounding in x and the multipliers; one step of iterative
    // refinement against the original data removes it (should that expose a violation, the
    // iteration resumes from there).
    engine.refine();
    outcome = engine.iterate(result.iterations, max_iterations);
  }
  return finish(engine, outcome, result);
}

}  // namespace

Status solve(const Problem& problem, const Settings& settings, Workspace& workspace,
             Result& result) {
  return solve_impl(problem, settings, nullptr, workspace, result);
}

Status solve(const Problem& problem, const Settings& settings, const ActiveSet& guess,
             Workspace& workspace, Result& result) {
  return solve_impl(problem, settings, &guess, workspace, result);
}

}  // namespace mato::qp
