// FDDP on problems whose answer is known independently: an LQ problem (dense KKT solve), and
// nonlinear problems checked by first-order optimality (finite differences of the rollout cost).
#include <atomic>
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "mato/core/error.hpp"
#include "mato/ocp/fddp.hpp"
#include "toy_models.hpp"

namespace mato::ocp {
namespace {

using test::FaultyModel;
using test::LinearQuadraticModel;
using test::PendulumModel;
using test::UnicycleModel;

struct LqProblem {
  std::vector<std::shared_ptr<const LinearQuadraticModel>> nodes;
  std::shared_ptr<const LinearQuadraticModel> terminal;
  std::unique_ptr<ShootingProblem> problem;
};

LqProblem make_lq(int T, int nx, int nu) {
  LqProblem lq;
  std::vector<ModelPtr> running;
  for (int t = 0; t < T; ++t) {
    lq.nodes.push_back(std::make_shared<LinearQuadraticModel>(nx, nu, 100 + t));
    running.push_back(lq.nodes.back());
  }
  lq.terminal = std::make_shared<LinearQuadraticModel>(nx, nu, 7, true);
  VecX x0 = VecX::LinSpaced(nx, -1.0, 1.0);
  lq.problem = std::make_unique<ShootingProblem>(x0, running, lq.terminal);
  return lq;
}

// The optimum of the LQ problem from the dense KKT system of all states and controls.
void solve_kkt(const LqProblem& lq, std::vector<VecX>& xs, std::vector<VecX>& us) {
  const int T = lq.problem->horizon();
  const int nx = lq.problem->state().nx();
  const int nu = lq.nodes[0]->nu();
  const int nz = (T + 1) * nx + T * nu;
  const int nc = (T + 1) * nx;
  auto xi = [&](int t) { return t * nx; };
  auto ui = [&](int t) { return (T + 1) * nx + t * nu; };
  MatX H = MatX::Zero(nz, nz);
  VecX h = VecX::Zero(nz);
  MatX C = MatX::Zero(nc, nz);
  VecX d = VecX::Zero(nc);
  for (int t = 0; t < T; ++t) {
    const auto& m = *lq.nodes[t];
    H.block(xi(t), xi(t), nx, nx) += m.Q;
    H.block(ui(t), ui(t), nu, nu) += m.R;
    H.block(xi(t), ui(t), nx, nu) += m.N;
    H.block(ui(t), xi(t), nu, nx) += m.N.transpose();
    h.segment(xi(t), nx) += m.q;
    h.segment(ui(t), nu) += m.r;
    // x_{t+1} - A x_t - B u_t = c
    C.block((t + 1) * nx, xi(t + 1), nx, nx) = MatX::Identity(nx, nx);
    C.block((t + 1) * nx, xi(t), nx, nx) = -m.A;
    C.block((t + 1) * nx, ui(t), nx, nu) = -m.B;
    d.segment((t + 1) * nx, nx) = m.c;
  }
  H.block(xi(T), xi(T), nx, nx) += lq.terminal->Q;
  h.segment(xi(T), nx) += lq.terminal->q;
  C.block(0, 0, nx, nx) = MatX::Identity(nx, nx);
  d.head(nx) = lq.problem->x0();
  MatX K = MatX::Zero(nz + nc, nz + nc);
  K.topLeftCorner(nz, nz) = H;
  K.topRightCorner(nz, nc) = C.transpose();
  K.bottomLeftCorner(nc, nz) = C;
  VecX rhs(nz + nc);
  rhs << -h, d;
  const VecX sol = K.fullPivLu().solve(rhs);
  xs.assign(T + 1, VecX());
  us.assign(T, VecX());
  for (int t = 0; t <= T; ++t) xs[t] = sol.segment(xi(t), nx);
  for (int t = 0; t < T; ++t) us[t] = sol.segment(ui(t), nu);
}

double max_difference(const std::vector<VecX>& a, const std::vector<VecX>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    m = std::max(m, (a[i] - b[i]).lpNorm<Eigen::Infinity>());
  return m;
}

TEST(Fddp, LqProblemEqualsTheRiccatiSolutionInOneIteration) {
  const LqProblem lq = make_lq(15, 4, 2);
  std::vector<VecX> xs_ref, us_ref;
  solve_kkt(lq, xs_ref, us_ref);

  FddpOptions one;
  one.max_iterations = 1;
  FddpSolver solver(*lq.problem, one);
  const SolveResult r1 = solver.solve();
  ASSERT_EQ(r1.iterations, 1);
  EXPECT_EQ(r1.log.front().step, 1.0);
  EXPECT_LT(max_difference(r1.xs, xs_ref), 1e-7);
  EXPECT_LT(max_difference(r1.us, us_ref), 1e-7);
  EXPECT_LT(r1.gap_norm, 1e-12);

  // A full solve stops right after that step: nothing is left to gain.
  FddpSolver full(*lq.problem);
  const SolveResult r = full.solve();
  EXPECT_EQ(r.status, SolveStatus::Converged) << r.message;
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LT(max_difference(r.us, us_ref), 1e-7);
}

TEST(Fddp, LqProblemFromAnInfeasibleGuessIsSolvedInOneStep) {
  const LqProblem lq = make_lq(12, 3, 2);
  std::vector<VecX> xs_ref, us_ref;
  solve_kkt(lq, xs_ref, us_ref);
  std::vector<VecX> xs_guess = lq.problem->constant_states();
  for (std::size_t t = 0; t < xs_guess.size(); ++t) xs_guess[t] = VecX::Constant(3, 0.3 * t);
  std::vector<VecX> us_guess(12, VecX::Constant(2, 5.0));
  FddpOptions one;
  one.max_iterations = 1;
  FddpSolver solver(*lq.problem, one);
  const SolveResult r = solver.solve(xs_guess, us_guess);
  EXPECT_LT(max_difference(r.xs, xs_ref), 1e-7);
  EXPECT_LT(max_difference(r.us, us_ref), 1e-7);
  EXPECT_LT(r.gap_norm, 1e-12);
}

struct NonlinearProblem {
  std::unique_ptr<ShootingProblem> problem;
};

template <typename Model>
std::unique_ptr<ShootingProblem> make_problem(int T, VecX x0, std::shared_ptr<Model> running,
                                              std::shared_ptr<Model> terminal) {
  std::vector<ModelPtr> nodes(static_cast<std::size_t>(T), running);
  return std::make_unique<ShootingProblem>(std::move(x0), nodes, terminal);
}

// Gradient of the total cost of the rollout from x0 with respect to every control entry, by
// central differences: independent of the solver's Riccati recursion.
VecX rollout_gradient(const ShootingProblem& problem, const std::vector<VecX>& us, double step) {
  ProblemData data(problem);
  std::vector<VecX> xs;
  int n = 0;
  for (const auto& u : us) n += static_cast<int>(u.size());
  VecX grad(n);
  int k = 0;
  std::vector<VecX> pert = us;
  for (std::size_t t = 0; t < us.size(); ++t) {
    for (int i = 0; i < us[t].size(); ++i) {
      pert[t][i] = us[t][i] + step;
      const double up = problem.rollout(data, pert, xs);
      pert[t][i] = us[t][i] - step;
      const double down = problem.rollout(data, pert, xs);
      pert[t][i] = us[t][i];
      grad[k++] = (up - down) / (2.0 * step);
    }
  }
  return grad;
}

TEST(Fddp, UnicycleSolutionSatisfiesFirstOrderOptimality) {
  auto running = std::make_shared<UnicycleModel>(false, 1.0);
  auto terminal = std::make_shared<UnicycleModel>(true, 100.0);
  auto problem = make_problem(30, Eigen::Vector3d(1.0, 1.0, 0.5), running, terminal);
  // The zero-control guess is far from optimal: its gradient is large.
  const VecX g0 = rollout_gradient(*problem, problem->zero_controls(), 1e-6);
  EXPECT_GT(g0.lpNorm<Eigen::Infinity>(), 1.0);

  FddpOptions options;
  options.stop_tolerance = 1e-14;
  FddpSolver solver(*problem, options);
  const SolveResult r = solver.solve();
  ASSERT_EQ(r.status, SolveStatus::Converged) << r.message;
  EXPECT_LT(r.gap_norm, 1e-9);
  const VecX g = rollout_gradient(*problem, r.us, 1e-6);
  EXPECT_LT(g.lpNorm<Eigen::Infinity>(), 1e-6);
  // The cost decreased monotonically (feasible start: every accepted step is a descent step).
  for (std::size_t i = 1; i < r.log.size(); ++i)
    EXPECT_LE(r.log[i].cost, r.log[i - 1].cost + 1e-12);
}

// The iteration callback sees every iteration and stops the solve when it says so; the iterate
// returned is that iteration's (the same as a solve capped at that many iterations).
TEST(Fddp, IterationCallbackCancelsTheSolve) {
  auto running = std::make_shared<UnicycleModel>(false, 1.0);
  auto terminal = std::make_shared<UnicycleModel>(true, 100.0);
  auto problem = make_problem(30, Eigen::Vector3d(1.0, 1.0, 0.5), running, terminal);
  FddpOptions options;
  options.stop_tolerance = 1e-14;
  std::vector<int> seen;
  options.on_iteration = [&](const IterationLog& log) {
    seen.push_back(log.iteration);
    return log.iteration < 3;
  };
  const SolveResult cancelled = FddpSolver(*problem, options).solve();
  EXPECT_EQ(cancelled.status, SolveStatus::Cancelled) << cancelled.message;
  EXPECT_EQ(cancelled.iterations, 3);
  EXPECT_EQ(cancelled.message.rfind("cancelled after 3 iterations", 0), 0u) << cancelled.message;
  EXPECT_EQ(seen, (std::vector{1, 2, 3}));
  options.on_iteration = nullptr;
  options.max_iterations = 3;
  options.close_gaps_cost = -1.0;
  const SolveResult capped = FddpSolver(*problem, options).solve();
  EXPECT_EQ(capped.status, SolveStatus::MaxIterations);
  EXPECT_NEAR(cancelled.cost, capped.cost, 1e-12 * (1.0 + std::abs(capped.cost)));
}

// The pendulum swung up from rest in T knots, with an infeasible guess: the angle interpolated
// straight up at constant rate, zero torque (gaps everywhere).
struct SwingUp {
  std::unique_ptr<ShootingProblem> problem;
  std::vector<VecX> xs;
};

SwingUp pendulum_swing_up(int T) {
  auto running = std::make_shared<PendulumModel>(false);
  auto terminal = std::make_shared<PendulumModel>(true);
  SwingUp s{make_problem(T, Eigen::Vector2d(0.0, 0.0), running, terminal),
            std::vector<VecX>(T + 1)};
  for (int t = 0; t <= T; ++t) s.xs[t] = Eigen::Vector2d(M_PI * t / T, M_PI / (T * running->dt));
  return s;
}

TEST(Fddp, ClosesTheGapsOfAnInfeasibleWarmStart) {
  const int T = 60;
  auto [problem, xs] = pendulum_swing_up(T);
  FddpOptions options;
  options.stop_tolerance = 1e-12;
  options.max_iterations = 300;
  FddpSolver solver(*problem, options);
  ProblemData data(*problem);
  problem->calc(data, xs, problem->zero_controls(), *std::make_unique<SerialExecutor>());
  double initial_gap = 0.0;
  for (int t = 0; t < T; ++t) initial_gap += (data.running[t]->xnext - xs[t + 1]).norm();
  ASSERT_GT(initial_gap, 1.0);

  const SolveResult r = solver.solve(xs, problem->zero_controls());
  ASSERT_EQ(r.status, SolveStatus::Converged) << r.message;
  EXPECT_LT(r.gap_norm, 1e-9);
  // Once a full step is taken the trajectory is feasible and stays feasible.
  bool feasible = false;
  for (const auto& e : r.log) {
    if (feasible) {
      EXPECT_LT(e.gap_norm, 1e-9);
    }
    if (e.step == 1.0) feasible = true;
  }
  EXPECT_TRUE(feasible);
  EXPECT_NEAR(r.xs.back()[0], M_PI, 0.05);
  // The result is a real trajectory of the dynamics: the rollout of its controls reproduces it.
  std::vector<VecX> xs_roll;
  problem->rollout(data, r.us, xs_roll);
  EXPECT_LT(max_difference(xs_roll, r.xs), 1e-8);
  const VecX g = rollout_gradient(*problem, r.us, 1e-6);
  EXPECT_LT(g.lpNorm<Eigen::Infinity>(), 1e-5);
}

TEST(Fddp, AcceptableStopIsFeasibleStalledAndNearTheOptimum) {
  const int T = 60;
  auto [problem, xs] = pendulum_swing_up(T);
  FddpOptions exact;
  exact.stop_tolerance = 1e-12;
  exact.max_iterations = 300;
  const SolveResult optimum = FddpSolver(*problem, exact).solve(xs, problem->zero_controls());
  ASSERT_EQ(optimum.status, SolveStatus::Converged) << optimum.message;

  FddpOptions options = exact;
  options.stop_tolerance = 0.0;  // never "converged": only the stall test can end the solve
  options.acceptable_iterations = 5;
  options.acceptable_decrease = 1e-4;
  const SolveResult r = FddpSolver(*problem, options).solve(xs, problem->zero_controls());
  ASSERT_EQ(r.status, SolveStatus::Acceptable) << r.message;
  EXPECT_TRUE(r.solved());
  EXPECT_FALSE(r.converged());
  EXPECT_LT(r.gap_norm, options.gap_tolerance);
  // The rule, read off the log: the last 5 accepted steps from feasible iterates lowered the
  // cost by less than 1e-4 together; one accepted step earlier the window had not stalled yet.
  std::vector<IterationLog> accepted;
  for (const IterationLog& e : r.log)
    if (e.accepted) accepted.push_back(e);
  ASSERT_GT(accepted.size(), 6u);
  const IterationLog& first = accepted[accepted.size() - 6];
  EXPECT_LT(first.gap_norm, options.gap_tolerance);
  EXPECT_LE(first.cost - accepted.back().cost, 1e-4 * first.cost);
  const IterationLog& earlier = accepted[accepted.size() - 7];
  const IterationLog& before_last = accepted[accepted.size() - 2];
  EXPECT_TRUE(earlier.gap_norm > options.gap_tolerance ||
              earlier.cost - before_last.cost > 1e-4 * earlier.cost ||
              r.log[r.log.size() - 2].expected_decrease > 1e-2 * before_last.cost);
  EXPECT_LE(r.expected_decrease, 1e-2 * r.cost);
  // A stalled cost is near the optimum of the exact solve, never below it.
  EXPECT_GE(r.cost, optimum.cost - 1e-9);
  EXPECT_LE(r.cost - optimum.cost, 1e-3 * optimum.cost);
  EXPECT_LE(r.iterations, optimum.iterations + 5);
}

TEST(Fddp, GapsLeftAtTheIterationLimitAreClosedByTheFeedbackRollout) {
  const int T = 60;
  auto [problem, xs] = pendulum_swing_up(T);
  FddpOptions options;
  options.max_iterations = 0;  // one backward pass at the infeasible guess, no step: gaps open
  options.close_gaps_cost = -1.0;
  const SolveResult open = FddpSolver(*problem, options).solve(xs, problem->zero_controls());
  ASSERT_EQ(open.status, SolveStatus::MaxIterations);
  ASSERT_GT(open.gap_norm, 1e-3);

  options.close_gaps_cost = 1e6;  // accept any finite rollout here: the test is about feasibility
  const SolveResult closed = FddpSolver(*problem, options).solve(xs, problem->zero_controls());
  EXPECT_EQ(closed.status, SolveStatus::MaxIterations);
  EXPECT_LT(closed.gap_norm, 1e-12);
  // A trajectory of the dynamics: the rollout of its controls from x0 reproduces it, and its
  // cost is the reported one.
  ProblemData data(*problem);
  std::vector<VecX> xs_roll;
  const double cost = problem->rollout(data, closed.us, xs_roll);
  EXPECT_LT(max_difference(xs_roll, closed.xs), 1e-12);
  EXPECT_NEAR(cost, closed.cost, 1e-9 * std::abs(cost));

  // A rollout costing more than close_gaps_cost allows is not taken.
  options.close_gaps_cost = 0.0;
  const SolveResult strict = FddpSolver(*problem, options).solve(xs, problem->zero_controls());
  if (strict.gap_norm < 1e-12) {
    EXPECT_LE(strict.cost, open.cost + 1e-12);  // taken only because it cost no more
  } else {  // not taken: the iterate is the one without the rollout
    EXPECT_NEAR(strict.gap_norm, open.gap_norm, 1e-12);
    EXPECT_EQ(max_difference(strict.xs, open.xs), 0.0);
    EXPECT_EQ(max_difference(strict.us, open.us), 0.0);
    EXPECT_EQ(strict.cost, open.cost);
  }
}

TEST(Fddp, ParallelDerivativesGiveTheSameIterates) {
  auto running = std::make_shared<UnicycleModel>(false, 1.0);
  auto terminal = std::make_shared<UnicycleModel>(true, 100.0);
  auto problem = make_problem(40, Eigen::Vector3d(1.0, -1.0, 0.3), running, terminal);
  FddpSolver serial(*problem);
  const SolveResult a = serial.solve();
  ThreadPool pool(2);
  FddpSolver parallel(*problem);
  const SolveResult b = parallel.solve({}, {}, pool);
  ASSERT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(max_difference(a.us, b.us), 0.0);
}

TEST(Executor, ThreadPoolVisitsEveryIndexOnceAndRethrows) {
  ThreadPool pool(2);
  EXPECT_EQ(pool.concurrency(), 2);
  std::vector<std::atomic<int>> hits(101);
  for (int round = 0; round < 3; ++round) {
    pool.parallel_for(101, [&](int i) { hits[i]++; });
  }
  for (auto& h : hits) EXPECT_EQ(h.load(), 3);
  EXPECT_THROW(pool.parallel_for(10,
                                 [](int i) {
                                   if (i == 7) throw Error("seven");
                                 }),
               Error);
  // Still usable after an exception.
  std::atomic<int> count{0};
  pool.parallel_for(5, [&](int) { count++; });
  EXPECT_EQ(count.load(), 5);
  EXPECT_THROW(ThreadPool(0), Error);
}

// ---- bad input and diverging solves: a status, the last good iterate, never a crash ----

std::unique_ptr<ShootingProblem> faulty_unicycle(
    std::shared_ptr<FaultyModel>& faulty, std::shared_ptr<FaultyModel>* terminal_out = nullptr) {
  auto inner = std::make_shared<UnicycleModel>(false, 1.0);
  faulty = std::make_shared<FaultyModel>(inner);
  auto terminal = std::make_shared<FaultyModel>(std::make_shared<UnicycleModel>(true, 100.0));
  if (terminal_out) *terminal_out = terminal;
  std::vector<ModelPtr> nodes(20, faulty);
  return std::make_unique<ShootingProblem>(Eigen::Vector3d(1.0, 1.0, 0.5), nodes, terminal);
}

TEST(FddpBadInput, GuessThatCannotBeEvaluated) {
  std::shared_ptr<FaultyModel> faulty;
  auto problem = faulty_unicycle(faulty);
  faulty->throw_above = 1.0;
  std::vector<VecX> us(20, Eigen::Vector2d(2.0, 0.0));
  FddpSolver solver(*problem);
  const SolveResult r = solver.solve({}, us);
  EXPECT_EQ(r.status, SolveStatus::InvalidInitialGuess);
  EXPECT_NE(r.message.find("control out of range"), std::string::npos) << r.message;
  EXPECT_EQ(max_difference(r.us, us), 0.0);
}

TEST(FddpBadInput, NonFiniteDerivativesStopWithTheLastIterate) {
  std::shared_ptr<FaultyModel> faulty;
  auto problem = faulty_unicycle(faulty);
  faulty->nan_derivatives = true;
  FddpSolver solver(*problem);
  const SolveResult r = solver.solve();
  EXPECT_EQ(r.status, SolveStatus::NumericalFailure);
  EXPECT_NE(r.message.find("node 0"), std::string::npos) << r.message;
  EXPECT_EQ(max_difference(r.us, problem->zero_controls()), 0.0);
}

TEST(FddpBadInput, WrongGradientGivesNoDescent) {
  std::shared_ptr<FaultyModel> faulty, terminal;
  auto problem = faulty_unicycle(faulty, &terminal);
  faulty->wrong_gradient = true;
  terminal->wrong_gradient = true;
  FddpSolver solver(*problem);
  const SolveResult r = solver.solve();
  EXPECT_EQ(r.status, SolveStatus::NoDescent) << r.message;
  // Every trial was rejected: the returned iterate is the guess, with its cost.
  ProblemData data(*problem);
  std::vector<VecX> xs;
  const double guess_cost = problem->rollout(data, problem->zero_controls(), xs);
  EXPECT_DOUBLE_EQ(r.cost, guess_cost);
  EXPECT_LE(r.iterations, FddpOptions{}.max_iterations);
}

// The pipelined path (several tasks) must not hang when a node fails to differentiate.
TEST(FddpBadInput, FailingDerivativesOnTwoThreadsStopCleanly) {
  ThreadPool pool(2);
  for (int mode = 0; mode < 3; ++mode) {
    std::shared_ptr<FaultyModel> faulty, terminal;
    auto problem = faulty_unicycle(faulty, &terminal);
    if (mode == 0) faulty->nan_derivatives = true;
    if (mode == 1) faulty->throw_in_derivatives = true;
    if (mode == 2) {
      faulty->wrong_gradient = true;
      terminal->wrong_gradient = true;
    }
    FddpSolver solver(*problem);
    const SolveResult r = solver.solve({}, {}, pool);
    EXPECT_EQ(r.status, mode == 2 ? SolveStatus::NoDescent : SolveStatus::NumericalFailure)
        << "mode " << mode << ": " << r.message;
    if (mode == 1) {
      EXPECT_NE(r.message.find("derivatives unavailable"), std::string::npos);
    }
    EXPECT_EQ(max_difference(r.us, problem->zero_controls()), 0.0);
  }
}

TEST(FddpBadInput, NanRegionIsAvoidedAndTheSolveEnds) {
  std::shared_ptr<FaultyModel> faulty;
  auto problem = faulty_unicycle(faulty);
  faulty->nan_above = 0.5;  // the optimum wants larger controls
  faulty->throw_above = 0.8;
  FddpOptions options;
  options.max_iterations = 50;
  FddpSolver solver(*problem, options);
  const SolveResult r = solver.solve();
  EXPECT_TRUE(std::isfinite(r.cost));
  for (const auto& u : r.us) EXPECT_LE(u.lpNorm<Eigen::Infinity>(), 0.5);
  ProblemData data(*problem);
  std::vector<VecX> xs;
  EXPECT_LT(r.cost, problem->rollout(data, problem->zero_controls(), xs));
  EXPECT_LE(r.iterations, 50);
}

TEST(FddpBadInput, WrongSizesAreErrors) {
  std::shared_ptr<FaultyModel> faulty;
  auto problem = faulty_unicycle(faulty);
  FddpSolver solver(*problem);
  std::vector<VecX> us(20, Eigen::Vector3d::Zero());
  try {
    solver.solve({}, us);
    FAIL() << "expected mato::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("control 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ShootingProblem(Eigen::Vector2d::Zero(), {faulty}, faulty), Error);
}

// On several tasks the line search rolls two step lengths out at once, alpha into the solver's
// own buffers and alpha f into a second set that is swapped in when only it passes; it must take
// the same steps as the serial search, so every iterate is the same to the last bit.
void expect_same_solve(const ShootingProblem& problem, const FddpOptions& options) {
  FddpSolver serial(problem, options);
  const SolveResult a = serial.solve();
  ThreadPool pool(2);
  FddpSolver parallel(problem, options);
  const SolveResult b = parallel.solve({}, {}, pool);
  const SolveResult again = parallel.solve({}, {}, pool);  // with the buffers the first swapped
  EXPECT_EQ(a.status, b.status);
  ASSERT_EQ(a.log.size(), b.log.size());
  int second_trials = 0;  // accepted steps f, f^3, ...: those the second trial found
  for (std::size_t i = 0; i < a.log.size(); ++i) {
    EXPECT_EQ(a.log[i].step, b.log[i].step) << "iteration " << i + 1;
    EXPECT_EQ(a.log[i].accepted, b.log[i].accepted) << "iteration " << i + 1;
    EXPECT_EQ(a.log[i].cost, b.log[i].cost) << "iteration " << i + 1;
    if (!a.log[i].accepted || a.log[i].step == 1.0) continue;
    const long halvings =
        std::lround(std::log(a.log[i].step) / std::log(options.line_search_factor));
    if (halvings % 2 == 1) ++second_trials;
  }
  EXPECT_GT(second_trials, 0)
      << "no step was taken from the second trial: the swap was not exercised";
  EXPECT_EQ(max_difference(a.xs, b.xs), 0.0);
  EXPECT_EQ(max_difference(a.us, b.us), 0.0);
  ASSERT_EQ(again.log.size(), a.log.size());
  EXPECT_EQ(max_difference(again.us, a.us), 0.0);
}

TEST(Fddp, ParallelLineSearchTakesTheSerialSteps) {
  // Far from the goal with a stiff terminal cost: the first steps are partial.
  auto running = std::make_shared<UnicycleModel>(false, 1.0);
  auto terminal = std::make_shared<UnicycleModel>(true, 1e4);
  auto problem = make_problem(30, Eigen::Vector3d(4.0, -3.0, 2.5), running, terminal);
  expect_same_solve(*problem, FddpOptions{});
  // Trials that throw or return NaN on one task and not the other.
  std::shared_ptr<FaultyModel> faulty;
  auto faulty_problem = faulty_unicycle(faulty);
  faulty->nan_above = 0.5;
  faulty->throw_above = 0.8;
  FddpOptions options;
  options.max_iterations = 50;
  expect_same_solve(*faulty_problem, options);
  EXPECT_GT(faulty->faults.load(), 0) << "no trial threw or gave NaN";
}

}  // namespace
}  // namespace mato::ocp
