// mato::qp timings on MPC-sized problems, n = 24 h variables for horizons h = 5, 10, 20.
//   BM_MpcCold/<h>       condensed-MPC QPs (tests/unit/qp/random_qp.hpp, MpcScenario: friction
//                        pyramids + normal-force rows on 4 feet, 20 h rows, bounds on all 24 h
//                        variables, trot with swing feet fixed at zero force), one tick after
//                        another, each solved from scratch
//   BM_MpcWarm/<h>       the same ticks, each warm-started from the previous tick's active set
//                        shifted by one step (what an MPC does)
//   BM_MpcWarmSame/<h>   ... warm-started from the previous active set without shifting
//   BM_DenseCold/<h>     random dense QPs of the same size (dense C, 20 h rows, all variables
//                        boxed): no structure to exploit, many active constraints
//   BM_DenseWarm/<h>     ... re-solved after a 1 % perturbation of q and the row bounds
// Each reports the mean (Google Benchmark), the median and 99th percentile of single solves in
// thread CPU time (counters p50_us, p99_us) and active-set changes per solve (iterations). With
// --benchmark_repetitions=N the aggregates include a p99 across repetitions as well.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>
#include <vector>

#include "mato/qp/qp.hpp"
#include "random_qp.hpp"

namespace {

using namespace mato;
using namespace mato::qp;
using testing::MpcScenario;

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto index =
      static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(values.size() - 1)));
  return values[std::min(index, values.size() - 1)];
}

double p99(const std::vector<double>& values) { return percentile(values, 0.99); }

// Precomputed ticks of one scenario per horizon.
const std::vector<Problem>& mpc_ticks(int horizon) {
  static std::map<int, std::vector<Problem>> cache;
  auto& ticks = cache[horizon];
  if (ticks.empty()) {
    const MpcScenario scenario(2024, horizon);
    ticks.resize(horizon >= 20 ? 64 : 160);
    for (std::size_t t = 0; t < ticks.size(); ++t)
      scenario.problem_at(static_cast<int>(t), ticks[t]);
  }
  return ticks;
}

// Random dense problems and their 1 %-perturbed successors.
struct DensePair {
  Problem first, next;
};
const std::vector<DensePair>& dense_problems(int horizon) {
  static std::map<int, std::vector<DensePair>> cache;
  auto& pairs = cache[horizon];
  if (pairs.empty()) {
    testing::Rng rng(7 + horizon);
    testing::RandomQpShape shape;
    shape.n = 24 * horizon;
    shape.m = 20 * horizon;
    shape.bounded_fraction = 1.0;
    shape.equality_fraction = 0.0;
    std::uniform_real_distribution<double> noise(-0.01, 0.01);
    pairs.resize(horizon >= 20 ? 8 : 24);
    for (DensePair& pair : pairs) {
      pair.first = testing::random_feasible_qp(rng, shape);
      pair.next = pair.first;
      for (double& v : pair.next.q) v *= 1.0 + noise(rng);
      for (int i = 0; i < shape.m; ++i) {
        const double shift = noise(rng);
        pair.next.l[i] += shift;
        pair.next.u[i] += shift;
      }
    }
  }
  return pairs;
}

// Step k of this tick is step k + 1 of the previous one; the last step repeats.
void shift_one_step(const ActiveSet& previous, int horizon, ActiveSet& out) {
  for (int k = 0; k < horizon; ++k) {
    const int from = std::min(k + 1, horizon - 1);
    std::copy_n(previous.vars.begin() + from * MpcScenario::kVariablesPerStep,
                MpcScenario::kVariablesPerStep,
                out.vars.begin() + k * MpcScenario::kVariablesPerStep);
    std::copy_n(previous.rows.begin() + from * MpcScenario::kRowsPerStep, MpcScenario::kRowsPerStep,
                out.rows.begin() + k * MpcScenario::kRowsPerStep);
  }
}

double thread_cpu_us() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return 1e6 * static_cast<double>(now.tv_sec) + 1e-3 * static_cast<double>(now.tv_nsec);
}

class SolveTimer {
 public:
  explicit SolveTimer(benchmark::State& state) : state_(state) { times_.reserve(1 << 16); }
  // Thread CPU time: on a shared machine, wall-clock percentiles measure the scheduler.
  template <typename F> void time(F&& solve_once) {
    const double start = thread_cpu_us();
    solve_once();
    times_.push_back(thread_cpu_us() - start);
  }
  void report(long iterations) {
    state_.counters["p50_us"] = percentile(times_, 0.5);
    state_.counters["p99_us"] = percentile(times_, 0.99);
    state_.counters["iterations"] = static_cast<double>(iterations) /
                                    static_cast<double>(std::max<std::size_t>(1, times_.size()));
  }

 private:
  benchmark::State& state_;
  std::vector<double> times_;
};

enum class Warm { Cold, Shifted, Same };

void run_mpc(benchmark::State& state, Warm warm) {
  const int horizon = static_cast<int>(state.range(0));
  const std::vector<Problem>& ticks = mpc_ticks(horizon);
  const int n = ticks[0].num_variables(), m = ticks[0].num_constraints();
  Workspace ws(n, m);
  Result result(n, m);
  ActiveSet guess;
  guess.resize(n, m);
  solve(ticks.back(), Settings{}, ws, result);
  SolveTimer timer(state);
  long iterations = 0, failures = 0;
  std::size_t tick = 0;
  for (auto _ : state) {
    const Problem& p = ticks[tick];
    timer.time([&] {
      Status status = Status::InvalidInput;
      switch (warm) {
        case Warm::Cold: status = solve(p, Settings{}, ws, result); break;
        case Warm::Shifted:
          shift_one_step(result.active, horizon, guess);
          status = solve(p, Settings{}, guess, ws, result);
          break;
        case Warm::Same: status = solve(p, Settings{}, result.active, ws, result); break;
      }
      failures += status != Status::Solved;
    });
    iterations += result.iterations;
    tick = (tick + 1) % ticks.size();
  }
  timer.report(iterations);
  if (failures > 0) state.SkipWithError("a solve failed");
}

void run_dense(benchmark::State& state, bool warm) {
  const int horizon = static_cast<int>(state.range(0));
  const std::vector<DensePair>& pairs = dense_problems(horizon);
  const int n = pairs[0].first.num_variables(), m = pairs[0].first.num_constraints();
  Workspace ws(n, m);
  Result first(n, m), result(n, m);
  std::vector<ActiveSet> first_active;
  for (const DensePair& pair : pairs) {
    solve(pair.first, Settings{}, ws, first);
    first_active.push_back(first.active);
  }
  SolveTimer timer(state);
  long iterations = 0, failures = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    timer.time([&] {
      const Status status = warm ? solve(pairs[k].next, Settings{}, first_active[k], ws, result)
                                 : solve(pairs[k].next, Settings{}, ws, result);
      failures += status != Status::Solved;
    });
    iterations += result.iterations;
    k = (k + 1) % pairs.size();
  }
  timer.report(iterations);
  if (failures > 0) state.SkipWithError("a solve failed");
}

void BM_MpcCold(benchmark::State& state) { run_mpc(state, Warm::Cold); }
void BM_MpcWarm(benchmark::State& state) { run_mpc(state, Warm::Shifted); }
void BM_MpcWarmSame(benchmark::State& state) { run_mpc(state, Warm::Same); }
void BM_DenseCold(benchmark::State& state) { run_dense(state, false); }
void BM_DenseWarm(benchmark::State& state) { run_dense(state, true); }

#define MATO_QP_BENCHMARK(name)       \
  BENCHMARK(name)                     \
      ->Arg(5)                        \
      ->Arg(10)                       \
      ->Arg(20)                       \
      ->Unit(benchmark::kMicrosecond) \
      ->ComputeStatistics("p99", p99)

MATO_QP_BENCHMARK(BM_MpcCold);
MATO_QP_BENCHMARK(BM_MpcWarm);
MATO_QP_BENCHMARK(BM_MpcWarmSame);
MATO_QP_BENCHMARK(BM_DenseCold);
MATO_QP_BENCHMARK(BM_DenseWarm);

}  // namespace
