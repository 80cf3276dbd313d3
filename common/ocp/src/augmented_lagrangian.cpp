#include "mato/ocp/augmented_lagrangian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "mato/core/error.hpp"

namespace mato::ocp {

namespace {

ActionData& node_data(const ShootingProblem& problem, ProblemData& data, int t) {
  return t < problem.horizon() ? *data.running[static_cast<std::size_t>(t)] : *data.terminal;
}

// Calls f(constraints, the node's data, node index) for every node with constraints, after
// problem.calc at (xs, us) filled `data`.
template <typename F>
void for_each_constrained(const ConstrainedProblem& cp, ProblemData& data, F&& f) {
  const ShootingProblem& problem = cp.problem();
  for (int t = 0; t <= problem.horizon(); ++t) {
    const NodeConstraints* c = cp.constraints(t);
    if (!c) continue;
    f(*c, node_data(problem, data, t), t);
  }
}

// Takes over the multipliers of a previous solve when they fit the problem's rows.
bool adopt_multipliers(const ConstrainedProblem& cp, const std::vector<VecX>& multipliers) {
  const int T = cp.problem().horizon();
  if (multipliers.size() != static_cast<std::size_t>(T + 1)) return false;
  for (int t = 0; t <= T; ++t) {
    const NodeConstraints* c = cp.constraints(t);
    if ((c ? c->size() : 0) != multipliers[static_cast<std::size_t>(t)].size()) return false;
  }
  for (int t = 0; t <= T; ++t) {
    if (const NodeConstraints* c = cp.constraints(t)) {
      c->multipliers().lambda = multipliers[static_cast<std::size_t>(t)];
    }
  }
  return true;
}

std::vector<VecX> multipliers_of(const ConstrainedProblem& cp) {
  const int T = cp.problem().horizon();
  std::vector<VecX> out(static_cast<std::size_t>(T + 1));
  for (int t = 0; t <= T; ++t) {
    if (const NodeConstraints* c = cp.constraints(t)) {
      out[static_cast<std::size_t>(t)] = c->multipliers().lambda;
    }
  }
  return out;
}

void set_penalty(const ConstrainedProblem& cp, double penalty, double proximal_penalty) {
  for (int t = 0; t <= cp.problem().horizon(); ++t) {
    if (const NodeConstraints* c = cp.constraints(t)) {
      c->multipliers().penalty = penalty;
      c->multipliers().proximal_penalty = proximal_penalty;
    }
  }
}

ConstraintReport violations_at(const ConstrainedProblem& cp, ProblemData& data) {
  ConstraintReport report;
  for_each_constrained(cp, data, [&](const NodeConstraints& c, const ActionData& d, int t) {
    const std::vector<double> v = c.violations(d);
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string& name = c.groups()[i].name;
      auto it = std::find_if(report.groups.begin(), report.groups.end(),
                             [&](const GroupViolation& g) { return g.name == name; });
      if (it == report.groups.end()) {
        report.groups.push_back({name, 0.0, -1, c.groups()[i].kind});
        it = report.groups.end() - 1;
      }
      if (v[i] > it->worst || it->node < 0) {
        if (v[i] > it->worst) it->worst = v[i];
        if (it->node < 0 || v[i] >= it->worst) it->node = t;
      }
      // A proximal row's agreement is the anchors' move, judged on its own.
      if (c.groups()[i].kind != ConstraintKind::Proximal) {
        report.violation = std::max(report.violation, v[i]);
      }
    }
  });
  return report;
}

}  // namespace

ConstraintReport constraint_violations(const ConstrainedProblem& problem,
                                       const std::vector<VecX>& xs, const std::vector<VecX>& us) {
  ProblemData data(problem.problem());
  SerialExecutor serial;
  problem.problem().calc(data, xs, us, serial);
  return violations_at(problem, data);
}

SolveResult solve_augmented_lagrangian(ConstrainedProblem& cp, InitialGuess start,
                                       const FddpOptions& fddp,
                                       const AugmentedLagrangianOptions& options,
                                       Executor& executor, ConstraintReport* report) {
  const ShootingProblem& problem = cp.problem();
  double penalty = options.initial_penalty;
  if (adopt_multipliers(cp, start.multipliers)) {
    penalty = std::clamp(start.penalty, options.initial_penalty, options.max_penalty);
  }
  set_penalty(cp, penalty, options.proximal_penalty);
  std::vector<VecX> xs = std::move(start.xs), us = std::move(start.us);
  if (xs.size() == static_cast<std::size_t>(problem.horizon() + 1)) {
    // A guess the problem cannot evaluate is FDDP's to report (InvalidInitialGuess, naming what
    // is wrong); the anchors then stay where they were.
    try {
      if (us.size() == static_cast<std::size_t>(problem.horizon())) problem.check_sizes(xs, us);
      cp.hold_anchors(xs, us);
    } catch (const Error&) {
    }
  }

  ConstraintReport out;
  SolveResult result;
  int total_iterations = 0;
  double previous = std::numeric_limits<double>::infinity();
  ProblemData data(problem);
  SerialExecutor serial;
  // The iterate returned: the feasible one of least violation (a later solve at a higher penalty
  // can be worse, e.g. when the anchors' fixed point moves), with the anchors and multipliers it
  // was solved with.
  struct Kept {
    SolveResult result;
    ConstraintReport report;
    std::vector<VecX> anchors;
    std::vector<VecX> multipliers;
    double penalty = 0.0;
  };
  std::optional<Kept> kept;
  for (int outer = 0; outer < std::max(1, options.max_outer_iterations); ++outer) {
    // fddp.max_iterations bounds the FDDP iterations of the whole constrained solve.
    const int remaining = fddp.max_iterations - total_iterations;
    if (outer > 0 && remaining <= 0) break;
    FddpOptions inner = fddp;
    inner.max_iterations = outer == 0 ? remaining : std::min(remaining, options.inner_iterations);
    FddpSolver solver(problem, inner);
    result = solver.solve(std::move(xs), std::move(us), executor);
    total_iterations += result.iterations;
    xs = result.xs;
    us = result.us;
    if (result.status == SolveStatus::NumericalFailure ||
        result.status == SolveStatus::InvalidInitialGuess ||
        result.status == SolveStatus::Cancelled) {
      break;
    }
    problem.calc(data, xs, us, serial);
    ConstraintReport now = violations_at(cp, data);
    const double moved = cp.anchor_offset(xs, us);
    out.log.push_back({result.iterations, result.cost, now.violation, penalty, moved});
    now.anchor_moved = moved;
    const bool feasible = result.gap_norm <= std::max(fddp.gap_tolerance, 1e-6);
    // Rows that hold (their margin then keeps the true bounds) beat rows that do not, whatever
    // the anchors; then violations and anchor moves count relative to their tolerances.
    const auto rank = [&](double violation, double anchor_moved) {
      return std::pair(
          violation > options.tolerance,
          std::max(violation / options.tolerance, anchor_moved / options.anchor_tolerance));
    };
    if (feasible && (!kept || rank(now.violation, moved) <
                                  rank(kept->report.violation, kept->report.anchor_moved))) {
      kept = Kept{result, now, cp.anchors(), multipliers_of(cp), penalty};
    }
    if (now.violation <= options.tolerance && moved <= options.anchor_tolerance && feasible) break;
    if (outer + 1 == options.max_outer_iterations) break;
    cp.hold_anchors(xs, us);
    for_each_constrained(cp, data, [](const NodeConstraints& c, const ActionData& d, int) {
      c.update_multipliers(d);
    });
    if (now.violation > options.required_decrease * previous) {
      penalty = std::min(options.max_penalty, penalty * options.penalty_factor);
      set_penalty(cp, penalty, options.proximal_penalty);
    }
    previous = now.violation;
  }
  const bool cancelled = result.status == SolveStatus::Cancelled;
  std::string cancel_message = result.message;
  if (kept) {
    result = std::move(kept->result);
    out.groups = std::move(kept->report.groups);
    out.violation = kept->report.violation;
    out.anchor_moved = kept->report.anchor_moved;
    cp.restore_anchors(kept->anchors);
    adopt_multipliers(cp, kept->multipliers);
    penalty = kept->penalty;
    set_penalty(cp, penalty, options.proximal_penalty);
  } else if (!out.log.empty()) {
    ConstraintReport last = violations_at(cp, data);
    out.groups = std::move(last.groups);
    out.violation = last.violation;
    out.anchor_moved = out.log.back().anchor_moved;
  }
  out.satisfied =
      out.violation <= options.tolerance && out.anchor_moved <= options.anchor_tolerance;
  out.multipliers = multipliers_of(cp);
  out.penalty = penalty;
  result.iterations = total_iterations;
  if (cancelled) {
    // The best iterate so far is returned, but the solve did not end on its own.
    result.status = SolveStatus::Cancelled;
    result.message = std::move(cancel_message);
  }
  if (report) *report = std::move(out);
  return result;
}

}  // namespace mato::ocp
