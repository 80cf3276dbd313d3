#pragma once
// Tolerances and limits of the dual active-set solver; docs/qp.md explains each choice.
namespace mato::qp {

struct Settings {
  // Active-set changes (constraint additions plus removals) before giving up;
  // 0 = automatic, 10 (n + m) + 100.
  int max_iterations = 0;
  // A row counts as satisfied when its violation, divided by the Euclidean norm of its
  // coefficients (i.e. the distance to the constraint's hyperplane), is at most
  // feasibility_tolerance * max(1, |bound| / norm).
  double feasibility_tolerance = 1e-9;
  // A new constraint normal is treated as linearly dependent on the active ones when the part
  // of it outside their span (in the P^-1 metric) is below this fraction of its length.
  double dependency_tolerance = 1e-10;
  // |P(i,j) - P(j,i)| may be at most this times max diag(P) before P is rejected as asymmetric.
  double symmetry_tolerance = 1e-10;
  // A Cholesky pivot of P (not of P + delta I) below this times max diag(P) marks P as
  // (numerically) semidefinite.
  double pivot_tolerance = 1e-12;
  // For a semidefinite P the solver factorizes P + delta I with
  // delta = regularization * max(diag(P), 1) and removes the bias by proximal-point iterations.
  double regularization = 1e-9;
  int max_proximal_iterations = 200;
  // Proximal iterations stop when max |x_k - x_{k-1}| <= proximal_tolerance * max(1, max |x_k|).
  double proximal_tolerance = 1e-11;
  // Relative tolerance of the recession-direction test that reports a dual-infeasible
  // (unbounded) problem; only used for semidefinite P.
  double unboundedness_tolerance = 1e-7;
};

}  // namespace mato::qp
