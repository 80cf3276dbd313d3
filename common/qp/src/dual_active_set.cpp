#include "dual_active_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#ifdef MATO_QP_CHECK_INVARIANTS
#include <cstdio>
#endif

#include "active_factorization.hpp"
#include "reduction.hpp"

namespace mato::qp::detail {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// ws.state values besides the orientation sign (+1 / -1) of an active inequality.
constexpr std::int8_t kInactive = 0;
constexpr std::int8_t kEqualityActive = 2;
constexpr std::int8_t kIgnored = 3;
// Entries of the dual step below this fraction of its largest entry are rounding noise: they
// must not block a step (which would drop a constraint for no reason).
constexpr double kDualStepNoise = 1e-12;

}  // namespace

#ifdef MATO_QP_CHECK_INVARIANTS
// Debugging aid: verifies L^-1 N = Q R, Q'Q = I and the metadata against the problem.
void DualActiveSet::check_invariants(const char* where) const {
  const int nf = ws_.num_free, q = ws_.num_active;
  MatX n_matrix = MatX::Zero(nf, q);
  for (int k = 0; k < q; ++k) {
    const int id = ws_.active_id[k], sign = ws_.active_sign[k];
    if (is_row(id)) {
      for (int r = 0; r < nf; ++r) n_matrix(r, k) = sign * problem_.C(id, ws_.free_vars[r]);
    } else {
      n_matrix(ws_.reduced_of[id - ws_.m], k) = sign;
    }
  }
  const MatX transformed =
      ws_.L.topLeftCorner(nf, nf).triangularView<Eigen::Lower>().solve(n_matrix);
  const MatX qr =
      ws_.Q.topLeftCorner(nf, q) * ws_.R.topLeftCorner(q, q).triangularView<Eigen::Upper>();
  const double factor_error = (transformed - qr).norm();
  const double orthogonality =
      (ws_.Q.topLeftCorner(nf, q).transpose() * ws_.Q.topLeftCorner(nf, q) - MatX::Identity(q, q))
          .norm();
  if (factor_error > 1e-8 * (1.0 + transformed.norm()) || orthogonality > 1e-10)
    std::fprintf(stderr,
                 "qp invariant broken at %s: |L^-1 N - Q R| = %g, |Q'Q - I| = %g (q = %d)\n", where,
                 factor_error, orthogonality, q);
}
#else
void DualActiveSet::check_invariants(const char*) const {}
#endif

DualActiveSet::DualActiveSet(const Problem& problem, const Settings& settings, Workspace& ws)
    : problem_(problem), settings_(settings), ws_(ws) {}

void DualActiveSet::reset() {
  ws_.num_active = 0;
  for (int i = 0; i < ws_.m; ++i) ws_.state[i] = ws_.row_norm[i] == 0.0 ? kIgnored : kInactive;
  for (int j = 0; j < ws_.n; ++j)
    ws_.state[ws_.m + j] = ws_.reduced_of[j] < 0 ? kIgnored : kInactive;
  ws_.x_reduced.setZero();
}

int DualActiveSet::violated_constant_row() const {
  const double tol = settings_.feasibility_tolerance;
  for (int i = 0; i < ws_.m; ++i) {
    if (ws_.state[i] != kIgnored) continue;
    const double value = ws_.row_offset[i];
    const double l = problem_.l[i], u = problem_.u[i];
    if (value < l - tol * std::max(1.0, std::abs(l)) ||
        value > u + tol * std::max(1.0, std::abs(u)))
      return i;
  }
  return -1;
}

bool DualActiveSet::is_equality(int id) const {
  if (is_row(id)) return problem_.l[id] == problem_.u[id];
  const int j = id - ws_.m;
  return problem_.x_min[j] == problem_.x_max[j];
}

double DualActiveSet::oriented_bound(int id, int sign) const {
  if (is_row(id)) return sign > 0 ? problem_.l[id] : -problem_.u[id];
  const int j = id - ws_.m;
  return sign > 0 ? problem_.x_min[j] : -problem_.x_max[j];
}

double DualActiveSet::oriented_value(int id, int sign) const {
  const double value = is_row(id) ? row_times(problem_, ws_, id, ws_.x) : ws_.x[id - ws_.m];
  return sign * value;
}

double DualActiveSet::reduced_rhs(int id, int sign) const {
  const double offset = is_row(id) ? ws_.row_offset[id] : 0.0;
  return oriented_bound(id, sign) - sign * offset;
}

double DualActiveSet::transform_normal(int id, int sign) {
  const int nf = ws_.num_free;
  VecX& t = ws_.transformed;
  // L^-1 n vanishes above the first nonzero of n, so only the trailing block of L from there
  // is involved: a bound's normal is a unit vector, and MPC rows touch one foot's forces.
  int first = nf;
  if (is_row(id)) {
    t.head(nf).setZero();
    for (int j = ws_.row_first[id]; j <= ws_.row_last[id]; ++j) {
      const int k = ws_.reduced_of[j];
      if (k < 0 || problem_.C(id, j) == 0.0) continue;
      t[k] = sign * problem_.C(id, j);
      first = std::min(first, k);
    }
  } else {
    first = ws_.reduced_of[id - ws_.m];
    t.head(nf).setZero();
    t[first] = sign;
  }
  if (first == nf) return 0.0;
  const int tail = nf - first;
  ws_.L.block(first, first, tail, tail)
      .triangularView<Eigen::Lower>()
      .solveInPlace(t.segment(first, tail));
  return t.segment(first, tail).norm();
}

bool DualActiveSet::add_to_factorization(int id, int sign, bool equality) {
  const double length = transform_normal(id, sign);
  if (length == 0.0 || ws_.num_active >= ws_.num_free) return false;
  const double rho = project_out_active(ws_, ws_.transformed, ws_.coefficients, ws_.projected);
  if (rho <= settings_.dependency_tolerance * length) return false;
  append_active(ws_, rho, id, sign, equality, reduced_rhs(id, sign), 0.0);
  ws_.state[id] = equality ? kEqualityActive : static_cast<std::int8_t>(sign);
  check_invariants("add_to_factorization");
  return true;
}

void DualActiveSet::add_equalities() {
  for (int i = 0; i < ws_.m; ++i)
    if (ws_.state[i] == kInactive && problem_.l[i] == problem_.u[i])
      add_to_factorization(i, +1, true);
}

int DualActiveSet::add_guess(const ActiveSet& guess) {
  int accepted = 0;
  const auto try_add = [&](int id, Side side, double lower, double upper) {
    if (ws_.state[id] != kInactive || lower == upper) return;
    if (side == Side::Lower && std::isfinite(lower))
      accepted += add_to_factorization(id, +1, false);
    if (side == Side::Upper && std::isfinite(upper))
      accepted += add_to_factorization(id, -1, false);
  };
  // Bounds first: their transformed normals are the cheapest to compute.
  for (int j = 0; j < ws_.n; ++j)
    try_add(ws_.m + j, guess.vars[j], problem_.x_min[j], problem_.x_max[j]);
  for (int i = 0; i < ws_.m; ++i) try_add(i, guess.rows[i], problem_.l[i], problem_.u[i]);
  return accepted;
}

void DualActiveSet::drop(int k) {
  ws_.state[ws_.active_id[k]] = kInactive;
  remove_active(ws_, k);
  check_invariants("drop");
}

void DualActiveSet::restart() {
  const int nf = ws_.num_free;
  // Equality-constrained minimizer, with g = L^-1 c and t = R^-T b + Q' g:
  //   multipliers u = R^-1 t,   x = L^-T (Q t - g).
  VecX& g = ws_.normal;
  VecX& t = ws_.coefficients;
  VecX& multipliers = ws_.dual_step;
  g.head(nf) = ws_.c.head(nf);
  solve_l(ws_, g);
  for (;;) {
    const int q = ws_.num_active;
    t.head(q) = ws_.active_rhs.head(q);
    solve_r_transposed(ws_, t);
    t.head(q).noalias() += ws_.Q.topLeftCorner(nf, q).transpose() * g.head(nf);
    multipliers.head(q) = t.head(q);
    solve_r(ws_, multipliers);
    int worst = -1;
    for (int j = 0; j < q; ++j) {
      if (ws_.active_equality[j] || multipliers[j] >= 0.0) continue;
      if (worst < 0 || multipliers[j] < multipliers[worst]) worst = j;
    }
    if (worst < 0) break;
    drop(worst);
  }
  const int q = ws_.num_active;
  ws_.active_mult.head(q) = multipliers.head(q);
  ws_.x_reduced.head(nf).noalias() = ws_.Q.topLeftCorner(nf, q) * t.head(q);
  ws_.x_reduced.head(nf) -= g.head(nf);
  solve_l_transposed(ws_, ws_.x_reduced);
  scatter_reduced_x();
}

void DualActiveSet::refine() {
  const int nf = ws_.num_free, q = ws_.num_active;
  // Residuals from the problem data: stationarity s = (H + delta I) x + c - N u, with H x read
  // off the full gradient P x + q = H x + c_base at the free variables, and activity b - N' x.
  VecX& s = ws_.normal;
  VecX& activity = ws_.coefficients;
  ws_.gradient.noalias() = problem_.P * ws_.x;
  ws_.gradient += problem_.q;
  for (int k = 0; k < nf; ++k)
    s[k] = ws_.gradient[ws_.free_vars[k]] - ws_.c_base[k] + ws_.c[k] + ws_.delta * ws_.x_reduced[k];
  for (int j = 0; j < q; ++j) {
    const int id = ws_.active_id[j], sign = ws_.active_sign[j];
    const double u = ws_.active_mult[j];
    if (is_row(id)) {
      for (int col = ws_.row_first[id]; col <= ws_.row_last[id]; ++col)
        if (const int k = ws_.reduced_of[col]; k >= 0) s[k] -= sign * u * problem_.C(id, col);
    } else {
      s[ws_.reduced_of[id - ws_.m]] -= sign * u;
    }
    activity[j] = ws_.active_rhs[j] -
                  (oriented_value(id, sign) - (is_row(id) ? sign * ws_.row_offset[id] : 0.0));
  }
  // The correction solves the same equality-constrained problem with linear term s and
  // right-hand side b - N' x: g = L^-1 s, t = R^-T (b - N'x) + Q' g, du = R^-1 t,
  // dx = L^-T (Q t - g).
  solve_l(ws_, s);
  solve_r_transposed(ws_, activity);
  activity.head(q).noalias() += ws_.Q.topLeftCorner(nf, q).transpose() * s.head(nf);
  ws_.primal_step.head(nf).noalias() = ws_.Q.topLeftCorner(nf, q) * activity.head(q);
  ws_.primal_step.head(nf) -= s.head(nf);
  solve_l_transposed(ws_, ws_.primal_step);
  solve_r(ws_, activity);
  ws_.x_reduced.head(nf) += ws_.primal_step.head(nf);
  ws_.active_mult.head(q) += activity.head(q);
  scatter_reduced_x();
}

void DualActiveSet::scatter_reduced_x() {
  for (int k = 0; k < ws_.num_free; ++k) ws_.x[ws_.free_vars[k]] = ws_.x_reduced[k];
}

void DualActiveSet::refresh_row_values() { compute_row_values(problem_, ws_); }

DualActiveSet::Candidate DualActiveSet::most_violated() const {
  const double tol = settings_.feasibility_tolerance;
  Candidate best;
  double best_score = 0.0;
  for (int i = 0; i < ws_.m; ++i) {
    if (ws_.state[i] != kInactive) continue;
    const double value = ws_.row_value[i];
    const double below = problem_.l[i] - value, above = value - problem_.u[i];
    const double violation = std::max(below, above);
    const double bound = below > above ? problem_.l[i] : problem_.u[i];
    // Distance to the hyperplane, relative to the bound's own distance from the origin.
    if (!(violation > tol * std::max(ws_.row_norm[i], std::abs(bound)))) continue;
    const double score = violation / ws_.row_norm[i];
    if (score > best_score) {
      best_score = score;
      best = {i, below > above ? +1 : -1};
    }
  }
  for (int k = 0; k < ws_.num_free; ++k) {
    const int j = ws_.free_vars[k];
    if (ws_.state[ws_.m + j] != kInactive) continue;
    const double below = problem_.x_min[j] - ws_.x[j], above = ws_.x[j] - problem_.x_max[j];
    const double violation = std::max(below, above);
    const double bound = below > above ? problem_.x_min[j] : problem_.x_max[j];
    if (!(violation > tol * std::max(1.0, std::abs(bound)))) continue;
    if (violation > best_score) {
      best_score = violation;
      best = {ws_.m + j, below > above ? +1 : -1};
    }
  }
  return best;
}

void DualActiveSet::move(double step) {
  const int q = ws_.num_active;
  ws_.x_reduced.head(ws_.num_free) += step * ws_.primal_step.head(ws_.num_free);
  ws_.active_mult.head(q) -= step * ws_.dual_step.head(q);
  scatter_reduced_x();
}

IterationOutcome DualActiveSet::enter(Candidate p, int& iterations, int max_iterations) {
  const int nf = ws_.num_free;
  const bool equality = is_equality(p.id);
  const double length = transform_normal(p.id, p.sign);
  double multiplier = 0.0;  // of the entering constraint, grows with every step
  for (;;) {
    if (iterations >= max_iterations) return IterationOutcome::IterationLimit;
    ++iterations;
    const int q = ws_.num_active;
    const double rho = project_out_active(ws_, ws_.transformed, ws_.coefficients, ws_.projected);
    const bool dependent = q >= nf || rho <= settings_.dependency_tolerance * length;
    ws_.dual_step.head(q) = ws_.coefficients.head(q);
    solve_r(ws_, ws_.dual_step);

    // Dual step limit: the first active inequality whose multiplier reaches zero.
    const double noise = q > 0 ? kDualStepNoise * ws_.dual_step.head(q).cwiseAbs().maxCoeff() : 0.0;
    double dual_limit = kInfinity;
    int blocking = -1;
    for (int j = 0; j < q; ++j) {
      if (ws_.active_equality[j] || !(ws_.dual_step[j] > noise)) continue;
      const double ratio = ws_.active_mult[j] / ws_.dual_step[j];
      if (ratio < dual_limit) {
        dual_limit = ratio;
        blocking = j;
      }
    }

    if (dependent) {
      // The primal cannot move along the active constraints toward p.
      if (blocking < 0) {
        blocked_ = p;
        return IterationOutcome::Infeasible;
      }
      ws_.active_mult.head(q) -= dual_limit * ws_.dual_step.head(q);
      multiplier += dual_limit;
      drop(blocking);
      continue;
    }

    // Full step: the length that makes p active (n_p' z = rho^2).
    const double slack = oriented_value(p.id, p.sign) - oriented_bound(p.id, p.sign);
    const double primal_limit = std::max(0.0, -slack) / (rho * rho);
    ws_.primal_step.head(nf) = ws_.projected.head(nf);
    solve_l_transposed(ws_, ws_.primal_step);
    if (primal_limit <= dual_limit) {
      move(primal_limit);
      multiplier += primal_limit;
      append_active(ws_, rho, p.id, p.sign, equality, reduced_rhs(p.id, p.sign), multiplier);
      ws_.state[p.id] = equality ? kEqualityActive : static_cast<std::int8_t>(p.sign);
      check_invariants("enter");
      return IterationOutcome::Optimal;
    }
    move(dual_limit);
    multiplier += dual_limit;
    drop(blocking);
  }
}

IterationOutcome DualActiveSet::iterate(int& iterations, int max_iterations) {
  for (;;) {
    refresh_row_values();
    const Candidate p = most_violated();
    if (p.id < 0) return IterationOutcome::Optimal;
    const IterationOutcome outcome = enter(p, iterations, max_iterations);
    if (outcome != IterationOutcome::Optimal) return outcome;
  }
}

void DualActiveSet::close_fixed_stationarity(bool with_objective, const VecX& y, VecX& z) const {
  if (ws_.num_free == ws_.n) return;
  // Fixed variables are equalities whose multipliers close stationarity:
  // z_x = -(P x + q + C' y)_x for a solution, z_x = -(C' y)_x for a Farkas certificate.
  if (with_objective) {
    ws_.gradient.noalias() = problem_.P * ws_.x;
    ws_.gradient += problem_.q;
  } else {
    ws_.gradient.setZero();
  }
  if (ws_.m > 0) ws_.gradient.noalias() += problem_.C.transpose() * y;
  for (int j = 0; j < ws_.n; ++j)
    if (ws_.reduced_of[j] < 0) z[j] = -ws_.gradient[j];
}

void DualActiveSet::full_multipliers(Result& result) const {
  result.y.setZero();
  result.z.setZero();
  for (int k = 0; k < ws_.num_active; ++k) {
    const int id = ws_.active_id[k];
    const double value = -ws_.active_sign[k] * ws_.active_mult[k];
    if (is_row(id)) result.y[id] = value;
    else result.z[id - ws_.m] = value;
  }
  for (int i = 0; i < ws_.m; ++i) {
    const std::int8_t s = ws_.state[i];
    result.active.rows[i] = problem_.l[i] == problem_.u[i] ? Side::Equality
                            : s == 1                       ? Side::Lower
                            : s == -1                      ? Side::Upper
                                                           : Side::Inactive;
  }
  for (int j = 0; j < ws_.n; ++j) {
    const std::int8_t s = ws_.state[ws_.m + j];
    result.active.vars[j] = ws_.reduced_of[j] < 0 ? Side::Equality
                            : s == 1              ? Side::Lower
                            : s == -1             ? Side::Upper
                                                  : Side::Inactive;
  }
}

void DualActiveSet::write_solution(Result& result) const {
  result.x = ws_.x;
  full_multipliers(result);
  close_fixed_stationarity(true, result.y, result.z);
  ws_.gradient.noalias() = problem_.P * ws_.x;  // into the workspace: no temporary
  result.objective = 0.5 * ws_.x.dot(ws_.gradient) + problem_.q.dot(ws_.x);
}

void DualActiveSet::write_infeasibility_certificate(Result& result) const {
  // With n_p = N r (p dependent on the active normals) and no active inequality with r_j > 0,
  // the weights w_p = 1, w_j = -r_j combine the constraints n' x >= b into 0 >= sum w b > 0.
  result.x = ws_.x;
  full_multipliers(result);
  result.y.setZero();
  result.z.setZero();
  const auto put = [&](int id, double value) {
    if (is_row(id)) result.y[id] = value;
    else result.z[id - ws_.m] = value;
  };
  put(blocked_.id, -blocked_.sign);
  for (int k = 0; k < ws_.num_active; ++k) {
    // An inequality's weight -r_k must be >= 0; positive r_k here are below the noise level
    // that would have let them block, so they are rounding and are dropped.
    const double r = ws_.active_equality[k] ? ws_.dual_step[k] : std::min(ws_.dual_step[k], 0.0);
    put(ws_.active_id[k], ws_.active_sign[k] * r);
  }
  close_fixed_stationarity(false, result.y, result.z);
  result.objective = std::numeric_limits<double>::quiet_NaN();
}

void DualActiveSet::write_constant_row_certificate(int row, Result& result) const {
  // A row without free coefficients is the constant row_offset; if that lies below l (above
  // u), y = -e_row (+e_row) with the fixed variables' multipliers is a certificate.
  result.x = ws_.x;
  full_multipliers(result);
  result.y.setZero();
  result.z.setZero();
  result.y[row] = ws_.row_offset[row] < problem_.l[row] ? -1.0 : 1.0;
  close_fixed_stationarity(false, result.y, result.z);
  result.objective = std::numeric_limits<double>::quiet_NaN();
}

}  // namespace mato::qp::detail
