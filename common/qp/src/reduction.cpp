#include "reduction.hpp"

#include <algorithm>
#include <cmath>

#include "cholesky.hpp"

namespace mato::qp::detail {

namespace {

// Rows narrower than this fraction of n on average are multiplied span by span.
constexpr double kNarrowRowFraction = 0.25;

void find_row_spans(const Problem& problem, Workspace& ws) {
  const int m = ws.m, n = ws.n;
  std::fill(ws.row_first.begin(), ws.row_first.end(), n);
  std::fill(ws.row_last.begin(), ws.row_last.end(), -1);
  int* first = ws.row_first.data();
  int* last = ws.row_last.data();
  for (int j = 0; j < n; ++j) {
    const double* column = problem.C.col(j).data();
    for (int i = 0; i < m; ++i) {  // branch-free so that it vectorizes
      const bool nonzero = column[i] != 0.0;
      first[i] = std::min(first[i], nonzero ? j : n);
      last[i] = nonzero ? j : last[i];
    }
  }
  long long covered = 0;
  for (int i = 0; i < m; ++i) covered += std::max(0, ws.row_last[i] - ws.row_first[i] + 1);
  ws.narrow_rows = static_cast<double>(covered) < kNarrowRowFraction * m * static_cast<double>(n);
}

}  // namespace

void compute_row_values(const Problem& problem, Workspace& ws) {
  if (ws.m == 0) return;
  if (!ws.narrow_rows) {
    ws.row_value.noalias() = problem.C * ws.x;
    return;
  }
  for (int i = 0; i < ws.m; ++i) ws.row_value[i] = row_times(problem, ws, i, ws.x);
}

void eliminate_fixed_variables(const Problem& problem, Workspace& ws) {
  const int n = ws.n;
  int nf = 0;
  ws.x.setZero();
  for (int j = 0; j < n; ++j) {
    if (problem.x_min[j] == problem.x_max[j]) {
      ws.reduced_of[j] = -1;
      ws.x[j] = problem.x_min[j];
    } else {
      ws.reduced_of[j] = nf;
      ws.free_vars[nf++] = j;
    }
  }
  ws.num_free = nf;

  // The fixed variables' share of the rows and of the reduced linear term, from the columns
  // of the nonzero fixed values only (the MPC's swing-foot forces are fixed at zero).
  ws.gradient = problem.q;
  if (ws.m > 0) ws.row_offset.setZero();
  for (int j = 0; j < n; ++j) {
    if (ws.reduced_of[j] >= 0 || ws.x[j] == 0.0) continue;
    ws.gradient += ws.x[j] * problem.P.col(j);
    if (ws.m > 0) ws.row_offset += ws.x[j] * problem.C.col(j);
  }
  for (int k = 0; k < nf; ++k) ws.c_base[k] = ws.gradient[ws.free_vars[k]];

  if (ws.m > 0) {
    ws.row_norm.setZero();
    for (int k = 0; k < nf; ++k) ws.row_norm += problem.C.col(ws.free_vars[k]).cwiseAbs2();
    ws.row_norm = ws.row_norm.cwiseSqrt();
    find_row_spans(problem, ws);
  }
}

namespace {

// Lower triangle of P_ff + delta I into ws.L; returns max diag(P_ff).
double gather_hessian(const Problem& problem, double delta, Workspace& ws) {
  const int nf = ws.num_free;
  double max_diagonal = 0.0;
  for (int b = 0; b < nf; ++b) {
    const int jb = ws.free_vars[b];
    for (int a = b; a < nf; ++a) ws.L(a, b) = problem.P(ws.free_vars[a], jb);
    max_diagonal = std::max(max_diagonal, ws.L(b, b));
    ws.L(b, b) += delta;
  }
  return max_diagonal;
}

}  // namespace

HessianFactorization factorize_reduced_hessian(const Problem& problem, const Settings& settings,
                                               Workspace& ws) {
  const int nf = ws.num_free;
  ws.delta = 0.0;
  const double max_diagonal = gather_hessian(problem, 0.0, ws);
  for (int b = 0; b < nf; ++b)
    if (ws.L(b, b) < 0.0) return {HessianOutcome::NotConvex, ws.free_vars[b]};

  auto factor = ws.L.topLeftCorner(nf, nf);
  if (cholesky_in_place(factor, settings.pivot_tolerance * max_diagonal) < 0) return {};

  // Semidefinite (or nearly so): every pivot of P + delta I is at least delta when P is PSD,
  // so a pivot below delta / 2 proves an eigenvalue of P below about -delta / 2.
  ws.delta = settings.regularization * std::max(max_diagonal, 1.0);
  gather_hessian(problem, ws.delta, ws);
  const int failed = cholesky_in_place(factor, 0.5 * ws.delta);
  if (failed >= 0) return {HessianOutcome::NotConvex, ws.free_vars[failed]};
  return {HessianOutcome::Regularized, -1};
}

}  // namespace mato::qp::detail
