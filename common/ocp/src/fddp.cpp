#include "mato/ocp/fddp.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include <spdlog/spdlog.h>

#include "mato/core/error.hpp"

namespace mato::ocp {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// One pass: a sum is finite only if every entry is (a NaN or an infinity propagates).
template <typename M> bool finite(const M& m) { return std::isfinite(m.sum()); }

bool derivatives_finite(const ActionData& d) {
  return finite(d.Fx) && finite(d.Fu) && finite(d.Lx) && finite(d.Lu) && finite(d.Lxx) &&
         finite(d.Luu) && finite(d.Lxu);
}

}  // namespace

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::Converged: return "converged";
    case SolveStatus::Acceptable: return "acceptable";
    case SolveStatus::MaxIterations: return "max_iterations";
    case SolveStatus::NoDescent: return "no_descent";
    case SolveStatus::NumericalFailure: return "numerical_failure";
    case SolveStatus::InvalidInitialGuess: return "invalid_initial_guess";
    case SolveStatus::Cancelled: return "cancelled";
  }
  return "unknown";
}

FddpSolver::FddpSolver(const ShootingProblem& problem, FddpOptions options)
    : problem_(problem), options_(options), data_(problem) {
  ensure(options_.max_iterations >= 0, "FddpOptions: max_iterations must be >= 0");
  ensure(options_.regularization_factor > 1.0, "FddpOptions: regularization_factor must be > 1");
  ensure(options_.line_search_factor > 0.0 && options_.line_search_factor < 1.0,
         "FddpOptions: line_search_factor must be in (0, 1)");
  ensure(options_.min_step > 0.0 && options_.min_step <= 1.0,
         "FddpOptions: min_step must be in (0, 1]");
  ensure(options_.acceptable_iterations >= 0 && options_.acceptable_decrease >= 0.0 &&
             options_.acceptable_expected_decrease >= 0.0,
         "FddpOptions: acceptable_iterations, acceptable_decrease and acceptable_expected_decrease "
         "must be >= 0");
  ensure(options_.min_regularization >= 0.0 &&
             options_.max_regularization >= options_.min_regularization,
         "FddpOptions: need 0 <= min_regularization <= max_regularization");
  const int T = problem.horizon();
  const int ndx = problem.state().ndx();
  const std::size_t n = static_cast<std::size_t>(T);
  fs_.assign(n + 1, VecX::Zero(ndx));
  Vx_.assign(n + 1, VecX::Zero(ndx));
  Vxx_.assign(n + 1, MatX::Zero(ndx, ndx));
  k_.resize(n);
  K_.resize(n);
  Qu_.resize(n);
  Quu_llt_.reserve(n);
  for (int t = 0; t < T; ++t) {
    const int nu = problem.running(t).nu();
    k_[t] = VecX::Zero(nu);
    K_[t] = MatX::Zero(nu, ndx);
    Qu_[t] = VecX::Zero(nu);
    Quu_llt_.emplace_back(nu);
  }
  ready_ = std::make_unique<std::atomic<int>[]>(n + 1);
  vx_next_ = VecX::Zero(ndx);
  Qx_ = VecX::Zero(ndx);
  FxTV_ = MatX::Zero(ndx, ndx);
  Qxx_ = MatX::Zero(ndx, ndx);
  dx_ = VecX::Zero(ndx);
  xi_ = VecX::Zero(ndx);
  xi_next_ = VecX::Zero(ndx);
}

double FddpSolver::evaluate_gaps(const std::vector<VecX>& xs) {
  const int T = problem_.horizon();
  problem_.state().difference(xs[0], problem_.x0(), fs_[0]);
  double norm = fs_[0].norm();
  for (int t = 0; t < T; ++t) {
    problem_.running(t).state().difference(xs[t + 1], data_.running[t]->xnext, fs_[t + 1]);
    norm += fs_[t + 1].norm();
  }
  return norm;
}

std::optional<double> FddpSolver::stalled(const std::vector<IterationLog>& log, double gap,
                                          double expected_decrease) const {
  // The last `acceptable_iterations` accepted steps (rejected ones do not move the cost), all
  // from feasible iterates, lowered the cost by less than acceptable_decrease, and the LQ model
  // promises little more (like Ipopt's acceptable level, which also asks for a small KKT error).
  const auto window = static_cast<std::size_t>(options_.acceptable_iterations);
  if (window == 0 || gap > options_.gap_tolerance) return std::nullopt;
  const double now = log.back().cost;
  if (!(expected_decrease <= options_.acceptable_expected_decrease * std::abs(now)))
    return std::nullopt;
  std::size_t steps = 0;
  for (auto it = log.rbegin(); it != log.rend(); ++it) {
    if (!it->accepted) continue;
    if (it->gap_norm > options_.gap_tolerance) return std::nullopt;
    if (steps++ == window) {
      const double before = it->cost;
      if (before - now <= options_.acceptable_decrease * std::abs(before))
        return (before - now) / std::abs(before);
      return std::nullopt;
    }
  }
  return std::nullopt;
}

void FddpSolver::log_initial_gaps(double cost, double gap) const {
  // Where an infeasible guess is infeasible: the nodes with the largest defects.
  std::vector<int> order(fs_.size());
  for (std::size_t t = 0; t < order.size(); ++t) order[t] = static_cast<int>(t);
  const std::size_t shown = std::min<std::size_t>(5, order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(shown), order.end(),
                    [&](int a, int b) { return fs_[a].norm() > fs_[b].norm(); });
  std::string worst;
  for (std::size_t i = 0; i < shown; ++i) {
    const int t = order[i];
    const std::string name = t == 0 ? std::string("x0") : problem_.running(t - 1).name();
    worst += fmt::format("{}{} ({}) {:.3g}", i ? ", " : "", t, name, fs_[t].norm());
  }
  spdlog::debug("fddp: initial guess cost {:.6e}, gaps {:.3e}; largest defects at nodes {}", cost,
                gap, worst);
}

bool FddpSolver::backward_terminal(double mu) {
  const int T = problem_.horizon();
  const ActionData& terminal = *data_.terminal;
  Vx_[T] = terminal.Lx;
  Vxx_[T] = terminal.Lxx;
  Vxx_[T].diagonal().array() += mu;
  return finite(Vx_[T]) && finite(Vxx_[T]);
}

bool FddpSolver::backward_step(int t, double mu) {
  const ActionData& d = *data_.running[t];
  const int nu = problem_.running(t).nu();
  const MatX& V = Vxx_[t + 1];
  // Value gradient at the far side of the defect.
  vx_next_ = Vx_[t + 1];
  vx_next_.noalias() += V * fs_[t + 1];
  Qx_ = d.Lx;
  Qx_.noalias() += d.Fx.transpose() * vx_next_;
  // Qxx = Lxx + Fx^T V Fx: symmetric, so only its lower triangle is formed.
  FxTV_.noalias() = d.Fx.transpose() * V;
  Qxx_ = d.Lxx;
  Qxx_.triangularView<Eigen::Lower>() += FxTV_ * d.Fx;
  if (nu > 0) {
    VecX& Qu = Qu_[t];
    Qu = d.Lu;
    Qu.noalias() += d.Fu.transpose() * vx_next_;
    VFu_.noalias() = V * d.Fu;
    Qxu_ = d.Lxu;
    Qxu_.noalias() += d.Fx.transpose() * VFu_;
    Quu_ = d.Luu;
    Quu_.noalias() += d.Fu.transpose() * VFu_;
    Quu_.diagonal().array() += mu;
    Eigen::LLT<MatX>& llt = Quu_llt_[t];
    llt.compute(Quu_);
    if (llt.info() != Eigen::Success) return false;
    k_[t] = -Qu;
    llt.solveInPlace(k_[t]);
    K_[t] = -Qxu_.transpose();
    llt.solveInPlace(K_[t]);
    Vx_[t] = Qx_;
    Vx_[t].noalias() += Qxu_ * k_[t];
    // Vxx = Qxx - Qxu Quu^-1 Qxu^T = Qxx - W^T W with W = L^-1 Qxu^T (lower triangle).
    W_ = Qxu_.transpose();
    llt.matrixL().solveInPlace(W_);
    Qxx_.selfadjointView<Eigen::Lower>().rankUpdate(W_.transpose(), -1.0);
  } else {
    Vx_[t] = Qx_;
  }
  Vxx_[t] = Qxx_.selfadjointView<Eigen::Lower>();
  Vxx_[t].diagonal().array() += mu;
  return finite(Vx_[t]) && finite(Vxx_[t]) && finite(k_[t]);
}

bool FddpSolver::backward_pass(double mu) {
  if (!backward_terminal(mu)) return false;
  for (int t = problem_.horizon() - 1; t >= 0; --t) {
    if (!backward_step(t, mu)) return false;
  }
  return true;
}

bool FddpSolver::derivatives_and_backward(double mu, Executor& executor) {
  // Nodes are differentiated from the end of the horizon, by every task; task 0 also runs the
  // Riccati recursion, one node behind the derivatives, and helps with them while it waits.
  const int T = problem_.horizon();
  for (int t = 0; t <= T; ++t) ready_[t].store(0, std::memory_order_relaxed);
  std::atomic<int> next{T};
  std::mutex error_lock;
  std::exception_ptr error;
  auto differentiate = [&](int t) {
    try {
      if (t < T) {
        problem_.running(t).calc_diff(*data_.running[t], xs_[t], us_[t]);
      } else {
        problem_.terminal().calc_diff(*data_.terminal, xs_[T], VecX());
      }
      ready_[t].store(1, std::memory_order_release);
    } catch (...) {
      {
        std::lock_guard guard(error_lock);
        if (!error) error = std::current_exception();
      }
      ready_[t].store(2, std::memory_order_release);  // failed: the recursion stops there
    }
  };
  bool backward_ok = true;
  executor.parallel_for(executor.concurrency(), [&](int task) {
    if (task != 0) {
      for (int t = next.fetch_sub(1); t >= 0; t = next.fetch_sub(1)) differentiate(t);
      return;
    }
    for (int b = T; b >= 0;) {
      const int state = ready_[b].load(std::memory_order_acquire);
      if (state != 0) {
        if (state == 2) backward_ok = false;
        if (backward_ok) backward_ok = b == T ? backward_terminal(mu) : backward_step(b, mu);
        --b;
        continue;
      }
      const int t = next.fetch_sub(1);
      if (t >= 0) {
        differentiate(t);
      } else {
        std::this_thread::yield();  // the last nodes are being differentiated elsewhere
      }
    }
  });
  if (error) std::rethrow_exception(error);
  return backward_ok;
}

void FddpSolver::expected_change(double& g, double& h) const {
  // Linear rollout of the LQ model under the new policy with the gaps closing at rate 1; the
  // model is exactly linear in alpha, so cost(alpha) - cost = alpha g + alpha^2 h / 2.
  const int T = problem_.horizon();
  VecX xi = fs_[0];
  VecX xi_next(xi.size());
  VecX zeta;
  g = 0.0;
  h = 0.0;
  for (int t = 0; t < T; ++t) {
    const ActionData& d = *data_.running[t];
    zeta = k_[t];
    zeta.noalias() += K_[t] * xi;
    g += d.Lx.dot(xi) + d.Lu.dot(zeta);
    h += xi.dot(d.Lxx * xi) + 2.0 * xi.dot(d.Lxu * zeta) + zeta.dot(d.Luu * zeta);
    xi_next = fs_[t + 1];
    xi_next.noalias() += d.Fx * xi;
    xi_next.noalias() += d.Fu * zeta;
    std::swap(xi, xi_next);
  }
  g += data_.terminal->Lx.dot(xi);
  h += xi.dot(data_.terminal->Lxx * xi);
}

FddpSolver::SecondTrial::SecondTrial(const ShootingProblem& problem)
    : data(problem), xs(problem.constant_states()), us(problem.zero_controls()),
      dx(VecX::Zero(problem.state().ndx())) {}

bool FddpSolver::forward_pass(double alpha, double feedforward, double& cost_try,
                              Trial trial) const {
  const int T = problem_.horizon();
  std::vector<VecX>& xs_try = trial.xs;
  std::vector<VecX>& us_try = trial.us;
  try {
    const State& state0 = problem_.state();
    state0.integrate(xs_[0], alpha * fs_[0], xs_try[0]);
    double cost = 0.0;
    for (int t = 0; t < T; ++t) {
      const ActionModel& model = problem_.running(t);
      ActionData& d = *trial.data.running[t];
      model.state().difference(xs_[t], xs_try[t], trial.dx);
      us_try[t] = us_[t];
      if (feedforward != 0.0) us_try[t].noalias() += feedforward * k_[t];
      us_try[t].noalias() += K_[t] * trial.dx;
      model.calc(d, xs_try[t], us_try[t]);
      if (!std::isfinite(d.cost) || !d.xnext.allFinite()) return false;
      cost += d.cost;
      if (!(cost <= options_.max_cost)) return false;
      if (alpha == 1.0) {
        xs_try[t + 1] = d.xnext;
      } else {
        model.state().integrate(d.xnext, (alpha - 1.0) * fs_[t + 1], xs_try[t + 1]);
      }
    }
    problem_.terminal().calc(*trial.data.terminal, xs_try[T], VecX());
    cost += trial.data.terminal->cost;
    cost_try = cost;
    return std::isfinite(cost) && cost <= options_.max_cost;
  } catch (const std::exception& e) {
    spdlog::debug("fddp: trial step {} rejected: {}", alpha, e.what());
    return false;
  }
}

double FddpSolver::line_search(double cost, double g, double h, double& cost_try,
                               Executor& executor) {
  const auto acceptable = [&](double alpha, double trial_cost) {
    const double predicted = -(alpha * g + 0.5 * alpha * alpha * h);
    const double actual = cost - trial_cost;
    return predicted > 0.0 ? actual >= options_.armijo * predicted
                           : actual >= options_.increase_tolerance * predicted;
  };
  const double f = options_.line_search_factor;
  if (executor.concurrency() < 2) {
    for (double alpha = 1.0; alpha >= options_.min_step; alpha *= f)
      if (forward_pass(alpha, alpha, cost_try) && acceptable(alpha, cost_try)) return alpha;
    return 0.0;
  }
  if (!second_) second_ = std::make_unique<SecondTrial>(problem_);
  double alpha = 1.0;  // the serial sequence 1, f, f^2, ..., two at a time
  while (alpha >= options_.min_step) {
    double alphas[2] = {alpha, 0.0};
    int n = 1;
    alpha *= f;
    if (alpha >= options_.min_step) {
      alphas[n++] = alpha;
      alpha *= f;
    }
    double costs[2] = {0.0, 0.0};
    bool rolled[2] = {false, false};
    executor.parallel_for(n, [&](int i) {
      rolled[i] =
          forward_pass(alphas[i], alphas[i], costs[i], i == 0 ? first_trial() : second_->view());
    });
    // The larger step first: the same step as the serial search.
    if (rolled[0] && acceptable(alphas[0], costs[0])) {
      cost_try = costs[0];
      return alphas[0];
    }
    if (n == 2 && rolled[1] && acceptable(alphas[1], costs[1])) {
      std::swap(xs_try_, second_->xs);
      std::swap(us_try_, second_->us);
      std::swap(data_, second_->data);
      cost_try = costs[1];
      return alphas[1];
    }
  }
  return 0.0;
}

bool FddpSolver::close_gaps(double& cost) {
  // The iterate's own feedback (the last backward pass ran at it) tracks it from x0 through the
  // nonlinear dynamics: us = us* + K (x (-) xs*), no feedforward step. The result is a trajectory
  // of the dynamics; it replaces the iterate if its cost is at most `close_gaps_cost` higher.
  // A full step (the gaps closed) without the feedforward term.
  double total = 0.0;
  if (!forward_pass(1.0, 0.0, total)) return false;
  if (total > cost + options_.close_gaps_cost * std::abs(cost)) return false;
  std::swap(xs_, xs_try_);
  std::swap(us_, us_try_);
  cost = total;
  return true;
}

SolveResult FddpSolver::solve(std::vector<VecX> xs_init, std::vector<VecX> us_init) {
  SerialExecutor serial;
  return solve(std::move(xs_init), std::move(us_init), serial);
}

struct FddpSolver::Progress {
  explicit Progress(Executor& on) : start(Clock::now()), executor(on) {}
  Clock::time_point start;
  Executor& executor;
  SolveResult result;
  double cost = 0.0;
  double gap = 0.0;
  double mu = 0.0;
  double g = 0.0;                // this iteration's LQ model: cost(alpha) - cost = alpha g + ...
  double h = 0.0;                // ... + alpha^2 h / 2
  bool need_derivatives = true;  // the iterate moved since the last derivatives
  bool data_at_iterate = true;   // data_ holds calc at (xs_, us_)
  bool backward_tried = false;   // this iteration's derivatives ran the Riccati pass along
  bool backward_ok = false;      // ... and it succeeded
  Clock::time_point iteration_start;
};

// Every exit goes through here, so the node data, the iterate and the total time always agree
// with the status.
SolveResult FddpSolver::finish(Progress& p, Stop stop) {
  // data() at the returned iterate, also after a failed line search.
  if (!p.data_at_iterate) problem_.calc(data_, xs_, us_, p.executor);
  SolveResult& result = p.result;
  result.status = stop.status;
  result.message = std::move(stop.message);
  result.xs = xs_;
  result.us = us_;
  result.times.total = seconds_since(p.start);
  spdlog::debug("fddp: {} after {} iterations: {}", to_string(stop.status), result.iterations,
                result.message);
  return std::move(result);
}

// An infeasible guess is fine, an unevaluable one is not: it is said where it breaks before any
// derivative is taken.
std::optional<FddpSolver::Stop> FddpSolver::evaluate_guess(Progress& p) {
  const int T = problem_.horizon();
  try {
    p.cost = problem_.calc(data_, xs_, us_, p.executor);
    p.gap = evaluate_gaps(xs_);
  } catch (const std::exception& e) {
    return Stop{SolveStatus::InvalidInitialGuess,
                std::string("evaluating the initial guess failed: ") + e.what()};
  }
  for (int t = 0; t < T; ++t) {
    const ActionData& d = *data_.running[t];
    if (!std::isfinite(d.cost) || !d.xnext.allFinite()) {
      return Stop{SolveStatus::InvalidInitialGuess,
                  fmt::format("the initial guess evaluates to non-finite values at node {} ('{}')",
                              t, problem_.running(t).name())};
    }
  }
  if (!std::isfinite(data_.terminal->cost) || !std::isfinite(p.cost) || !std::isfinite(p.gap)) {
    return Stop{SolveStatus::InvalidInitialGuess,
                "the initial guess has a non-finite terminal cost, total cost or gap"};
  }
  p.result.cost = p.cost;
  p.result.gap_norm = p.gap;
  if (spdlog::should_log(spdlog::level::debug)) log_initial_gaps(p.cost, p.gap);
  return std::nullopt;
}

// Derivatives only when the iterate moved (a rejected step keeps them); with several tasks the
// first Riccati pass runs pipelined behind them, so its outcome is handed on in `p`.
std::optional<FddpSolver::Stop> FddpSolver::differentiate(Progress& p) {
  const int T = problem_.horizon();
  p.backward_ok = false;
  p.backward_tried = false;
  if (!p.need_derivatives) return std::nullopt;
  const auto t0 = Clock::now();
  try {
    if (p.executor.concurrency() > 1) {
      p.backward_ok = derivatives_and_backward(p.mu, p.executor);
      p.backward_tried = true;
    } else {
      problem_.calc_diff(data_, xs_, us_, p.executor);
    }
  } catch (const std::exception& e) {
    p.result.times.derivatives += seconds_since(t0);
    return Stop{SolveStatus::NumericalFailure, std::string("derivatives failed: ") + e.what()};
  }
  p.result.times.derivatives += seconds_since(t0);
  for (int t = 0; t <= T; ++t) {
    const ActionData& d = t < T ? *data_.running[t] : *data_.terminal;
    if (!derivatives_finite(d)) {
      return Stop{SolveStatus::NumericalFailure,
                  fmt::format("non-finite derivatives at node {} ('{}')", t,
                              t < T ? problem_.running(t).name() : problem_.terminal().name())};
    }
  }
  p.need_derivatives = false;
  return std::nullopt;
}

// The search direction: the Riccati pass, with mu raised until every Quu is positive definite,
// and the change of the cost its LQ model predicts (g, h), which both the stop test and the line
// search read.
std::optional<FddpSolver::Stop> FddpSolver::compute_direction(Progress& p) {
  const auto t_back = Clock::now();
  auto raise_regularization = [&] {
    p.mu *= options_.regularization_factor;
    return p.mu <= options_.max_regularization;
  };
  bool regularization_left = true;
  if (p.backward_tried && !p.backward_ok) regularization_left = raise_regularization();
  while (regularization_left && !p.backward_ok) {
    p.backward_ok = backward_pass(p.mu);
    if (!p.backward_ok) regularization_left = raise_regularization();
  }
  if (!p.backward_ok) {
    p.result.times.backward += seconds_since(t_back);
    return Stop{SolveStatus::NoDescent,
                fmt::format("the backward pass found no positive-definite Quu even with "
                            "regularization {:g}",
                            options_.max_regularization)};
  }
  expected_change(p.g, p.h);
  p.result.times.backward += seconds_since(t_back);
  p.result.expected_decrease = -p.g;
  return std::nullopt;
}

// Converged is decided on the fresh direction, before a step that would only cost time.
std::optional<FddpSolver::Stop> FddpSolver::converged(const Progress& p) const {
  if (p.gap <= options_.gap_tolerance && -p.g <= options_.stop_tolerance) {
    return Stop{SolveStatus::Converged,
                fmt::format("feasible (gaps {:.3g}) and expected decrease {:.3g} <= {:g}", p.gap,
                            -p.g, options_.stop_tolerance)};
  }
  return std::nullopt;
}

// One step along the direction: the line search, then the iterate and mu move by its outcome;
// the iteration's log entry records both.
IterationLog FddpSolver::try_step(Progress& p, int iteration) {
  const auto t_fwd = Clock::now();
  double cost_try = 0.0;
  p.data_at_iterate = false;  // the trials overwrite the node data
  const double alpha = line_search(p.cost, p.g, p.h, cost_try, p.executor);
  const bool accepted = alpha > 0.0;
  p.result.times.forward += seconds_since(t_fwd);
  p.result.iterations = iteration;

  IterationLog entry;
  entry.iteration = iteration;
  entry.expected_decrease = -p.g;
  entry.regularization = p.mu;
  if (accepted) {
    std::swap(xs_, xs_try_);
    std::swap(us_, us_try_);
    p.data_at_iterate = true;
    p.cost = cost_try;
    p.gap = evaluate_gaps(xs_);
    p.need_derivatives = true;
    if (alpha >= options_.step_decrease_regularization) {
      p.mu = std::max(p.mu / options_.regularization_factor, options_.min_regularization);
    } else if (alpha <= options_.step_increase_regularization) {
      p.mu *= options_.regularization_factor;
    }
    entry.step = alpha;
    entry.accepted = true;
  } else {
    p.mu *= options_.regularization_factor;
  }
  entry.cost = p.cost;
  entry.gap_norm = p.gap;
  entry.seconds = seconds_since(p.iteration_start);
  p.result.log.push_back(entry);
  p.result.cost = p.cost;
  p.result.gap_norm = p.gap;
  spdlog::debug("fddp: iter {:3d} cost {:.6e} gaps {:.3e} expected {:.3e} step {:.4f} mu {:.1e}",
                iteration, p.cost, p.gap, -p.g, entry.step, entry.regularization);
  return entry;
}

// After a step: a stalled feasible cost, the caller's callback or regularization past its
// maximum end the solve; checked in that order, so a cancel never hides an acceptable stop.
std::optional<FddpSolver::Stop> FddpSolver::decide_stop(Progress& p, const IterationLog& entry) {
  if (entry.accepted) {
    if (const auto drop = stalled(p.result.log, p.gap, -p.g)) {
      return Stop{
          SolveStatus::Acceptable,
          fmt::format(
              "feasible (gaps {:.3g}), the cost fell only {:.3g} (relative) over the last {} steps, "
              "to {:.6g}; expected decrease {:.3g}",
              p.gap, *drop, options_.acceptable_iterations, p.cost, -p.g)};
    }
  }
  if (options_.on_iteration && !options_.on_iteration(entry)) {
    return Stop{SolveStatus::Cancelled,
                fmt::format("cancelled after {} iterations (cost {:.6g}, gaps {:.3g})",
                            entry.iteration, p.cost, p.gap)};
  }
  if (!entry.accepted && p.mu > options_.max_regularization) {
    return Stop{SolveStatus::NoDescent,
                fmt::format("no step length down to {:g} decreased the cost, with "
                            "regularization at its maximum {:g}",
                            options_.min_step, options_.max_regularization)};
  }
  if (entry.accepted && p.mu > options_.max_regularization) p.mu = options_.max_regularization;
  return std::nullopt;
}

// At the iteration limit a trajectory of the dynamics is worth more than one with defects, if it
// costs little more (close_gaps).
void FddpSolver::close_gaps_at_limit(Progress& p) {
  if (!(p.gap > options_.gap_tolerance && options_.close_gaps_cost >= 0.0)) return;
  p.data_at_iterate = false;  // the rollout overwrites the node data, kept or not
  const auto t_close = Clock::now();
  const bool closed = close_gaps(p.cost);
  p.result.times.forward += seconds_since(t_close);
  if (!closed) return;
  p.data_at_iterate = true;
  spdlog::debug(
      "fddp: gaps {:.3g} left at the iteration limit closed by a feedback rollout (cost {:.6g} -> {:.6g})",
      p.gap, p.result.cost, p.cost);
  p.gap = evaluate_gaps(xs_);
  p.result.cost = p.cost;
  p.result.gap_norm = p.gap;
}

SolveResult FddpSolver::solve(std::vector<VecX> xs_init, std::vector<VecX> us_init,
                              Executor& executor) {
  Progress p(executor);
  if (xs_init.empty()) xs_init = problem_.constant_states();
  if (us_init.empty()) us_init = problem_.zero_controls();
  problem_.check_sizes(xs_init, us_init);
  xs_ = std::move(xs_init);
  us_ = std::move(us_init);
  xs_try_ = xs_;
  us_try_ = us_;

  if (auto stop = evaluate_guess(p)) return finish(p, std::move(*stop));
  p.mu = options_.initial_regularization;
  // One iteration more than the budget: its direction can still show the last step converged.
  for (int iteration = 1; iteration <= options_.max_iterations + 1; ++iteration) {
    p.iteration_start = Clock::now();
    if (auto stop = differentiate(p)) return finish(p, std::move(*stop));
    if (auto stop = compute_direction(p)) return finish(p, std::move(*stop));
    if (auto stop = converged(p)) return finish(p, std::move(*stop));
    if (iteration > options_.max_iterations) break;
    const IterationLog entry = try_step(p, iteration);
    if (auto stop = decide_stop(p, entry)) return finish(p, std::move(*stop));
  }
  close_gaps_at_limit(p);
  return finish(
      p, {SolveStatus::MaxIterations,
          fmt::format("reached {} iterations (cost {:.6g}, gaps {:.3g}, expected decrease {:.3g})",
                      options_.max_iterations, p.cost, p.gap, p.result.expected_decrease)});
}

}  // namespace mato::ocp
