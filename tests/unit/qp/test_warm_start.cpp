// Warm starts: same answer as a cold start, in fewer iterations, from any guess.
#include <gtest/gtest.h>

#include <cstdio>

#include "qp_test_support.hpp"
#include "random_qp.hpp"

namespace mato::qp::testing {
namespace {

// The problem of the next "tick": q and the row bounds drift a little.
Problem perturbed(Rng& rng, const Problem& p, double size) {
  std::uniform_real_distribution<double> noise(-size, size);
  Problem next = p;
  for (double& v : next.q) v += noise(rng) * std::abs(v);
  for (int i = 0; i < p.num_constraints(); ++i) {
    const double shift = noise(rng);
    next.l[i] += shift;
    next.u[i] += shift;
  }
  return next;
}

TEST(QpWarmStart, FromOwnSolutionNeedsNoIteration) {
  Rng rng(71);
  RandomQpShape shape;
  shape.n = 30;
  shape.m = 50;
  for (int k = 0; k < 20; ++k) {
    const Problem p = random_feasible_qp(rng, shape);
    Workspace ws(shape.n, shape.m);
    Result cold, warm;
    ASSERT_EQ(solve(p, {}, ws, cold), Status::Solved);
    ASSERT_GT(cold.iterations, 0);
    ASSERT_EQ(solve(p, {}, cold.active, ws, warm), Status::Solved);
    EXPECT_EQ(warm.iterations, 0) << "#" << k;
    EXPECT_LT(relative_difference(warm.x, cold.x), 1e-12);
    EXPECT_LT(relative_difference(warm.y, cold.y), 1e-10);
  }
}

TEST(QpWarmStart, PerturbedProblemsSameAnswerFewerIterations) {
  Rng rng(72);
  RandomQpShape shape;
  shape.n = 40;
  shape.m = 60;
  long cold_iterations = 0, warm_iterations = 0;
  for (int k = 0; k < 60; ++k) {
    const Problem p = random_feasible_qp(rng, shape);
    const Problem next = perturbed(rng, p, 0.02);
    Workspace ws(shape.n, shape.m);
    Result previous, cold, warm;
    ASSERT_EQ(solve(p, {}, ws, previous), Status::Solved);
    ASSERT_EQ(solve(next, {}, ws, cold), Status::Solved);
    // The guess is the previous result's own active set, updated in place (aliasing).
    ASSERT_EQ(solve(next, {}, previous.active, ws, previous), Status::Solved);
    warm = previous;
    EXPECT_LT(relative_difference(warm.x, cold.x), 1e-10) << "#" << k;
    EXPECT_LT(std::abs(warm.objective - cold.objective), 1e-10 * (1 + std::abs(cold.objective)));
    EXPECT_LT(scaled_kkt_error(next, warm), 1e-12);
    EXPECT_LE(warm.iterations, cold.iterations) << "#" << k;
    cold_iterations += cold.iterations;
    warm_iterations += warm.iterations;
  }
  std::printf("[ qp warm start ] 60 perturbed problems: %ld cold iterations, %ld warm\n",
              cold_iterations, warm_iterations);
  EXPECT_LT(warm_iterations * 3, cold_iterations);
}

TEST(QpWarmStart, ArbitraryGuessesAreSafe) {
  Rng rng(73);
  RandomQpShape shape;
  shape.n = 25;
  shape.m = 40;
  shape.fixed_fraction = 0.1;
  std::uniform_int_distribution<int> pick(0, 3);
  for (int k = 0; k < 40; ++k) {
    const Problem p = random_feasible_qp(rng, shape);
    const Result cold = solve_fresh(p);
    ASSERT_EQ(cold.status, Status::Solved);
    ActiveSet guess;
    guess.resize(shape.n, shape.m);
    for (Side& s : guess.rows) s = static_cast<Side>(pick(rng));
    for (Side& s : guess.vars) s = static_cast<Side>(pick(rng));
    Workspace ws(shape.n, shape.m);
    Result warm;
    ASSERT_EQ(solve(p, {}, guess, ws, warm), Status::Solved) << describe(warm);
    EXPECT_LT(relative_difference(warm.x, cold.x), 1e-10) << "#" << k;
    EXPECT_LT(scaled_kkt_error(p, warm), 1e-12);
  }
}

TEST(QpWarmStart, GuessFromPrimalPoint) {
  Rng rng(74);
  RandomQpShape shape;
  shape.n = 30;
  shape.m = 45;
  for (int k = 0; k < 20; ++k) {
    const Problem p = random_feasible_qp(rng, shape);
    const Result cold = solve_fresh(p);
    ASSERT_EQ(cold.status, Status::Solved);
    ActiveSet guess;
    guess.resize(shape.n, shape.m);
    active_set_at(p, cold.x, 1e-9, guess);
    Workspace ws(shape.n, shape.m);
    Result warm;
    ASSERT_EQ(solve(p, {}, guess, ws, warm), Status::Solved);
    EXPECT_LT(relative_difference(warm.x, cold.x), 1e-10);
    EXPECT_LE(warm.iterations, 2) << "#" << k << " (a weakly active constraint may be re-decided)";
  }
}

TEST(QpWarmStart, MpcTicksWithShiftedActiveSet) {
  const MpcScenario scenario(5, 5);
  const int n = scenario.num_variables(), m = scenario.num_constraints();
  Problem p;
  Workspace ws(n, m);
  Result cold(n, m), warm(n, m);
  ActiveSet shifted;
  shifted.resize(n, m);
  long cold_iterations = 0, warm_iterations = 0;
  for (int tick = 0; tick < 60; ++tick) {
    scenario.problem_at(tick, p);
    ASSERT_EQ(solve(p, {}, ws, cold), Status::Solved) << describe(cold);
    if (tick > 0) {
      // Step k of this tick is step k + 1 of the previous one.
      const int h = scenario.horizon();
      for (int k = 0; k < h; ++k) {
        const int from = std::min(k + 1, h - 1);
        for (int v = 0; v < MpcScenario::kVariablesPerStep; ++v)
          shifted.vars[k * 24 + v] = warm.active.vars[from * 24 + v];
        for (int r = 0; r < MpcScenario::kRowsPerStep; ++r)
          shifted.rows[k * 20 + r] = warm.active.rows[from * 20 + r];
      }
      ASSERT_EQ(solve(p, {}, shifted, ws, warm), Status::Solved) << describe(warm);
      EXPECT_LT(relative_difference(warm.x, cold.x), 1e-9) << "tick " << tick;
      cold_iterations += cold.iterations;
      warm_iterations += warm.iterations;
    } else {
      warm = cold;
    }
  }
  std::printf("[ qp warm start ] 59 MPC ticks: %ld cold iterations, %ld warm\n", cold_iterations,
              warm_iterations);
  EXPECT_LT(warm_iterations * 3, cold_iterations * 2);
}

}  // namespace
}  // namespace mato::qp::testing
