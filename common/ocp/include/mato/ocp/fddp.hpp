#pragma once
// Feasibility-driven differential dynamic programming (FDDP; Mastalli et al., "Crocoddyl: an
// efficient and versatile framework for multi-contact optimal control", ICRA 2020), generic
// over action models.
//
// Each iteration:
//  1. derivatives of every node at the current (xs, us) (on the executor: nodes are independent);
//  2. a backward Riccati pass on the gap-aware linear-quadratic model: the value gradient is
//     carried across each defect f_{t+1} = f_t(x_t, u_t) (-) x_{t+1} (V'x + V'xx f), giving the
//     policy du = alpha k + K dx; Levenberg-Marquardt regularization mu is added to Quu and Vxx;
//  3. a nonlinear forward pass that may keep a fraction (1 - alpha) of every gap, so an
//     infeasible guess becomes feasible after the first full step;
//  4. a backtracking line search on the expected change of the cost predicted by the same LQ
//     model, rolled out linearly with the gaps closing at rate alpha (dx_0 = alpha f_0,
//     dx_{t+1} = Fx dx + Fu du + alpha f_{t+1}): cost(alpha) ~ cost + alpha g + alpha^2 H / 2.
//     A step whose model predicts a decrease is accepted if it achieves `armijo` of it; one whose
//     model predicts an increase (closing gaps can cost) if the cost rises at most
//     `increase_tolerance` times the predicted rise.
// Regularization falls after long steps and rises after short or failed ones. The solve stops
// when the trajectory is feasible and the expected decrease -g is below `stop_tolerance`
// (Converged), or, when enabled, feasible with a cost that no longer falls (Acceptable).
//
// Bad numbers never crash the solve nor loop forever: a trial point whose evaluation throws
// or is not finite is rejected like a poor step; a failed line search raises mu; past
// `max_regularization`, or on non-finite derivatives, the solve stops with a status saying why
// and returns the last accepted iterate. At the iteration limit an iterate with gaps left is
// replaced by the rollout of its own feedback policy when that costs little more
// (`close_gaps_cost`): a trajectory of the dynamics rather than one with defects.
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Cholesky>

#include "mato/ocp/executor.hpp"
#include "mato/ocp/shooting_problem.hpp"

namespace mato::ocp {

struct IterationLog;

struct FddpOptions {
  int max_iterations = 100;
  double stop_tolerance = 1e-9;  // on the expected decrease -g of a full step
  double gap_tolerance = 1e-9;   // feasible when the sum of gap norms is below this
  double initial_regularization = 1e-9;
  double min_regularization = 1e-9;
  double max_regularization = 1e9;
  double regularization_factor = 10.0;
  double step_decrease_regularization = 0.5;   // accepted step >= this: mu /= factor
  double step_increase_regularization = 0.01;  // accepted step <= this: mu *= factor
  double line_search_factor = 0.5;             // alpha = 1, f, f^2, ...
  double min_step = 1.0 / 1024.0;
  double armijo = 0.1;              // accept if decrease >= armijo * predicted decrease
  double increase_tolerance = 2.0;  // accept if increase <= this * predicted increase
  double max_cost = 1e15;           // trial points costing more are rejected (blow-up)
  // Acceptable stop (like Ipopt's acceptable level): feasible, the last acceptable_iterations
  // accepted steps lowered the cost by less than acceptable_decrease * |cost| together, and the
  // expected decrease of a full step is below acceptable_expected_decrease * |cost|. Off when
  // acceptable_iterations is 0. For ill-conditioned problems whose expected decrease creeps
  // towards stop_tolerance over hundreds of iterations that no longer change the trajectory.
  int acceptable_iterations = 0;
  double acceptable_decrease = 1e-3;
  double acceptable_expected_decrease = 1e-2;
  // At the iteration limit with gaps left, the iterate is replaced by the rollout of its own
  // feedback policy (a trajectory of the dynamics) when that costs at most this much more
  // (relative). Negative: never.
  double close_gaps_cost = 0.05;
  // Called after every iteration with its log entry; returning false stops the solve at once
  // (status Cancelled, the iterate of that iteration). Empty: never called. A cancel flag set
  // from another thread takes effect within one iteration this way.
  std::function<bool(const IterationLog&)> on_iteration;
};

enum class SolveStatus {
  Converged,            // feasible and expected decrease below stop_tolerance
  Acceptable,           // feasible and the cost stalled (acceptable_iterations, _decrease)
  MaxIterations,        // iteration budget used up (the last iterate is the best so far)
  NoDescent,            // line search failed with regularization at its maximum
  NumericalFailure,     // derivatives not finite (or threw) at the current iterate
  InvalidInitialGuess,  // the initial guess cannot be evaluated (throws or not finite)
  Cancelled             // on_iteration asked to stop
};
const char* to_string(SolveStatus status);

struct IterationLog {
  int iteration = 0;
  double cost = 0.0;             // after the iteration
  double gap_norm = 0.0;         // sum over nodes of |f_t| after the iteration
  double expected_decrease = 0;  // -g of the LQ model before the step
  double step = 0.0;             // accepted alpha, 0 if the line search failed
  double regularization = 0.0;   // mu used in this iteration's backward pass
  double seconds = 0.0;          // wall time of the iteration
  bool accepted = false;
};

struct SolveTimes {
  // calc_diff of every node; with an executor of several tasks the first Riccati pass of the
  // iteration runs pipelined behind the derivatives and is counted here.
  double derivatives = 0.0;
  double backward = 0.0;  // Riccati passes (including the expected-improvement rollout)
  double forward = 0.0;   // nonlinear trial rollouts of the line search
  double total = 0.0;
};

struct SolveResult {
  SolveStatus status = SolveStatus::MaxIterations;
  std::string message;  // why it stopped, in words
  int iterations = 0;
  double cost = 0.0;
  double gap_norm = 0.0;
  double expected_decrease = 0.0;
  std::vector<VecX> xs, us;  // the last accepted iterate (or its gap-closing rollout)
  std::vector<IterationLog> log;
  SolveTimes times;
  bool converged() const { return status == SolveStatus::Converged; }
  // Converged or stopped at an acceptable (feasible, stalled) iterate.
  bool solved() const { return converged() || status == SolveStatus::Acceptable; }
};

// The solver holds the workspaces for one problem (node data, value function, gains); it reads
// the problem, which must outlive it. Not thread-safe; solve calls may be repeated.
class FddpSolver {
 public:
  explicit FddpSolver(const ShootingProblem& problem, FddpOptions options = {});

  // Solves from the guess (empty vectors: xs = x0 everywhere, us = 0). The guess may be
  // infeasible (gaps between nodes, xs[0] != x0). Sizes are checked (mato::Error); evaluation
  // problems give a status, not an exception. The executor runs the per-node derivatives.
  SolveResult solve(std::vector<VecX> xs_init = {}, std::vector<VecX> us_init = {});
  SolveResult solve(std::vector<VecX> xs_init, std::vector<VecX> us_init, Executor& executor);

  const FddpOptions& options() const { return options_; }
  // Feedback gains of the last backward pass, us = us* + K (x (-) xs*) near the solution.
  const std::vector<MatX>& feedback_gains() const { return K_; }
  const std::vector<VecX>& feedforward() const { return k_; }
  // Node data at the last evaluated point (after a converged solve: the solution).
  const ProblemData& data() const { return data_; }

 private:
  // What one solve carries from step to step (defined in fddp.cpp).
  struct Progress;
  // Why the solve stops here, or nullopt to go on.
  struct Stop {
    SolveStatus status;
    std::string message;
  };
  // The solve's steps, in the order of an iteration (fddp.cpp says why each is separate).
  std::optional<Stop> evaluate_guess(Progress& p);
  std::optional<Stop> differentiate(Progress& p);
  std::optional<Stop> compute_direction(Progress& p);
  std::optional<Stop> converged(const Progress& p) const;
  IterationLog try_step(Progress& p, int iteration);
  std::optional<Stop> decide_stop(Progress& p, const IterationLog& entry);
  void close_gaps_at_limit(Progress& p);
  SolveResult finish(Progress& p, Stop stop);
  bool close_gaps(double& cost);
  // The relative cost drop over the acceptable window when the solve may stop there.
  std::optional<double> stalled(const std::vector<IterationLog>& log, double gap,
                                double expected_decrease) const;
  void log_initial_gaps(double cost, double gap) const;
  double evaluate_gaps(const std::vector<VecX>& xs);
  bool backward_terminal(double mu);
  bool backward_step(int t, double mu);
  bool backward_pass(double mu);
  // Derivatives of every node with the Riccati recursion pipelined behind them (several tasks).
  bool derivatives_and_backward(double mu, Executor& executor);
  void expected_change(double& g, double& h) const;
  // Where a trial rollout goes: its states, controls, node data and scratch.
  struct Trial {
    ProblemData& data;
    std::vector<VecX>& xs;
    std::vector<VecX>& us;
    VecX& dx;
  };
  // A second trial's own buffers, for two step lengths evaluated at once on two tasks.
  struct SecondTrial {
    explicit SecondTrial(const ShootingProblem& problem);
    Trial view() { return {data, xs, us, dx}; }
    ProblemData data;
    std::vector<VecX> xs, us;
    VecX dx;
  };
  Trial first_trial() { return {data_, xs_try_, us_try_, dx_}; }
  // Nonlinear rollout of the policy us + feedforward k + K dx, keeping (1 - alpha) of each gap;
  // the line search uses feedforward = alpha, close_gaps 0 with alpha = 1.
  bool forward_pass(double alpha, double feedforward, double& cost_try) {
    return forward_pass(alpha, feedforward, cost_try, first_trial());
  }
  bool forward_pass(double alpha, double feedforward, double& cost_try, Trial trial) const;
  // Backtracking from alpha = 1: the largest tried step that the Armijo / increase test accepts
  // (0 when none down to min_step is). With several tasks two step lengths are rolled out at
  // once, with the same result as one after the other; an accepted second trial is swapped into
  // xs_try_, us_try_ and data_.
  double line_search(double cost, double g, double h, double& cost_try, Executor& executor);

  const ShootingProblem& problem_;
  FddpOptions options_;
  ProblemData data_;
  std::vector<VecX> xs_, us_, xs_try_, us_try_;
  std::vector<VecX> fs_;  // defects f_t, t = 0..T (f_0 = x0 (-) xs[0])
  std::vector<VecX> Vx_;
  std::vector<MatX> Vxx_;
  std::vector<VecX> k_;
  std::vector<MatX> K_;
  std::vector<VecX> Qu_;
  std::vector<Eigen::LLT<MatX>> Quu_llt_;
  // Backward-pass scratch.
  VecX vx_next_, Qx_;
  MatX FxTV_, VFu_, Qxx_, Qxu_, Quu_, W_;
  VecX dx_, xi_, xi_next_, zeta_;
  std::unique_ptr<SecondTrial> second_;        // made on the first solve with several tasks
  std::unique_ptr<std::atomic<int>[]> ready_;  // per node: 0 pending, 1 differentiated, 2 failed
};

}  // namespace mato::ocp
