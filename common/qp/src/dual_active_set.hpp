#pragma once
// The Goldfarb-Idnani dual active-set iteration (Goldfarb & Idnani, Math. Programming 27,
// 1983) on the reduced problem prepared by reduction.hpp.
//
// Invariant: x minimizes 1/2 x'Hx + c'x subject to the active constraints held as equalities,
// with non-negative multipliers for the active inequalities. Each iteration picks the most
// violated constraint and moves x and the multipliers along the directions of
// active_factorization.hpp until either it becomes active (full step) or an active
// inequality's multiplier reaches zero (partial step: that constraint leaves). The dual
// objective rises monotonically; a violated constraint that no step can reach proves the
// problem infeasible.
//
// Constraint ids: row i of C is i, the bound of variable j is m + j. A constraint enters with
// an orientation sign: +1 for its lower side (n = +a, b = lower), -1 for its upper side
// (n = -a, b = -upper), so that it always reads n' x >= b.
#include "mato/qp/problem.hpp"
#include "mato/qp/result.hpp"
#include "mato/qp/settings.hpp"
#include "mato/qp/workspace.hpp"

namespace mato::qp::detail {

enum class IterationOutcome { Optimal, Infeasible, IterationLimit };

class DualActiveSet {
 public:
  DualActiveSet(const Problem& problem, const Settings& settings, Workspace& ws);

  // Empties the active set; marks rows without free coefficients and fixed variables ignored.
  void reset();
  // A row without free coefficients whose constant value lies outside [l, u], or -1.
  int violated_constant_row() const;
  // Puts every independent equality row into the factorization.
  void add_equalities();
  // Puts the guessed inequalities into the factorization (dependent ones skipped); returns
  // how many were taken.
  int add_guess(const ActiveSet& guess);
  // x := minimizer on the current active set for the linear term ws.c, dropping active
  // inequalities with negative multipliers until all are non-negative.
  void restart();
  // One step of iterative refinement of x and the multipliers on the current active set,
  // from residuals computed with the original data.
  void refine();
  // Runs the dual iteration from the current state.
  IterationOutcome iterate(int& iterations, int max_iterations);

  // Outputs (full-size, the problem's multiplier convention; see result.hpp).
  void write_solution(Result& result) const;
  void write_infeasibility_certificate(Result& result) const;
  void write_constant_row_certificate(int row, Result& result) const;

 private:
  struct Candidate {
    int id = -1;
    int sign = 0;
  };
  bool is_row(int id) const { return id < ws_.m; }
  bool is_equality(int id) const;
  double oriented_bound(int id, int sign) const;
  double oriented_value(int id, int sign) const;  // n' x in the full space, computed from x
  double reduced_rhs(int id, int sign) const;
  // ws.transformed := L^-1 n for the oriented normal of (id, sign); returns its norm.
  double transform_normal(int id, int sign);
  // Adds (id, sign) to the factorization without moving x; false if dependent.
  bool add_to_factorization(int id, int sign, bool equality);
  void refresh_row_values();
  Candidate most_violated() const;
  // Steps until p is active (Optimal), the problem is proven infeasible, or the limit is hit.
  IterationOutcome enter(Candidate p, int& iterations, int max_iterations);
  void drop(int k);
  void move(double step);  // x += step * primal_step, active multipliers -= step * dual_step
  void scatter_reduced_x();
  void full_multipliers(Result& result) const;
  void check_invariants(const char* where) const;  // only with MATO_QP_CHECK_INVARIANTS
  void close_fixed_stationarity(bool with_objective, const VecX& y, VecX& z) const;

  const Problem& problem_;
  const Settings& settings_;
  Workspace& ws_;
  Candidate blocked_;  // the constraint that proved infeasibility (its r is in ws.dual_step)
};

}  // namespace mato::qp::detail
