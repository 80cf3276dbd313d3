// bench_wholebody: the whole-body FDDP on the 180 deg twisting jump (100 knots + 1 impact,
// Mini Cheetah) against the hand-built CEN-like reference of the unit tests.
//
//   BM_Derivatives/<threads>   calc_diff of every node (what one FDDP iteration differentiates)
//   BM_NodeDerivatives/<node>  calc_diff of one node (contact, flight, impact)
//   BM_Rollout                 one nonlinear rollout (calc of every node, sequential)
//   BM_Solve/<guess>/<threads> a full solve; counters: iterations, ms per iteration, and the
//                              split of an iteration into derivatives, backward pass (Riccati +
//                              expected-improvement rollout) and forward pass (line search)
//   BM_SolveAtSolution/<thr>   evaluation + derivatives + backward pass at the optimum
//   BM_WarmStart               the Ceres fit that builds the warm start
// Paper, Table I: WBD 5.3 s over three consensus iterations for the twisting jump (Crocoddyl).
#include <benchmark/benchmark.h>

#include "../unit/wholebody/jump_reference.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/wholebody/wholebody.hpp"

namespace {

using namespace mato;
using namespace mato::wholebody;

struct Setup {
  model::Robot robot = model::load_robot(MATO_DEPLOY_DIR "/robots/mini_cheetah.yaml");
  motion::MotionSpec spec = motion::load_motion_spec(MATO_DEPLOY_DIR "/motions/twisting_jump.yaml",
                                                     MATO_DEPLOY_DIR "/robots");
  CentroidalReference reference = test::twisting_jump_reference(robot, spec);
  WholeBodyProblem problem{robot, spec, reference, initial_state(robot, spec)};
  ocp::InitialGuess warm = warm_start(problem);
  ocp::InitialGuess standing = standing_guess(problem);
  // The converged solution: a feasible trajectory to differentiate and roll out.
  ocp::SolveResult solution =
      ocp::FddpSolver(problem.problem(), WholeBodyOptions::default_fddp_options())
          .solve(warm.xs, warm.us);
};

const Setup& setup() {
  static const Setup s;
  return s;
}

std::unique_ptr<ocp::Executor> executor(int threads) {
  if (threads <= 1) return std::make_unique<ocp::SerialExecutor>();
  return std::make_unique<ocp::ThreadPool>(threads);
}

void BM_Derivatives(benchmark::State& state) {
  const Setup& s = setup();
  const ocp::ShootingProblem& problem = s.problem.problem();
  ocp::ProblemData data(problem);
  auto exec = executor(static_cast<int>(state.range(0)));
  problem.calc(data, s.solution.xs, s.solution.us, *exec);
  for (auto _ : state) {
    problem.calc_diff(data, s.solution.xs, s.solution.us, *exec);
    benchmark::ClobberMemory();
  }
  state.counters["nodes"] = problem.horizon() + 1;
}
BENCHMARK(BM_Derivatives)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// One node's calc_diff: range(0) = node index (10: four feet in contact, 40: flight, 70: impact).
void BM_NodeDerivatives(benchmark::State& state) {
  const Setup& s = setup();
  const ocp::ShootingProblem& problem = s.problem.problem();
  const int t = static_cast<int>(state.range(0));
  const ocp::ActionModel& model = problem.running(t);
  auto data = model.create_data();
  model.calc(*data, s.solution.xs[t], s.solution.us[t]);
  for (auto _ : state) {
    model.calc_diff(*data, s.solution.xs[t], s.solution.us[t]);
    benchmark::ClobberMemory();
  }
  state.SetLabel(model.name());
}
BENCHMARK(BM_NodeDerivatives)->Arg(10)->Arg(40)->Arg(70)->Unit(benchmark::kMicrosecond);

void BM_Rollout(benchmark::State& state) {
  const Setup& s = setup();
  const ocp::ShootingProblem& problem = s.problem.problem();
  ocp::ProblemData data(problem);
  std::vector<VecX> xs;
  for (auto _ : state) {
    benchmark::DoNotOptimize(problem.rollout(data, s.solution.us, xs));
  }
}
BENCHMARK(BM_Rollout)->Unit(benchmark::kMillisecond)->UseRealTime();

// range(0): 0 = warm start, 1 = standing guess; range(1): threads.
void BM_Solve(benchmark::State& state) {
  const Setup& s = setup();
  const ocp::InitialGuess& guess = state.range(0) == 0 ? s.warm : s.standing;
  auto exec = executor(static_cast<int>(state.range(1)));
  ocp::FddpSolver solver(s.problem.problem(), WholeBodyOptions::default_fddp_options());
  ocp::SolveResult last;
  for (auto _ : state) {
    last = solver.solve(guess.xs, guess.us, *exec);
    benchmark::ClobberMemory();
  }
  const double it = std::max(1, last.iterations);
  state.counters["iterations"] = last.iterations;
  state.counters["converged"] = last.converged() ? 1 : 0;
  state.counters["ms_per_iter"] = 1e3 * last.times.total / it;
  state.counters["deriv_ms_per_iter"] = 1e3 * last.times.derivatives / it;
  state.counters["backward_ms_per_iter"] = 1e3 * last.times.backward / it;
  state.counters["forward_ms_per_iter"] = 1e3 * last.times.forward / it;
  state.counters["cost"] = last.cost;
  state.SetLabel(state.range(0) == 0 ? "warm start" : "standing guess");
}
BENCHMARK(BM_Solve)
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// A solve started at the converged solution stops after one evaluation, one derivative pass and
// one backward pass: with BM_Derivatives and BM_Rollout this isolates the backward pass.
void BM_SolveAtSolution(benchmark::State& state) {
  const Setup& s = setup();
  auto exec = executor(static_cast<int>(state.range(0)));
  ocp::FddpSolver solver(s.problem.problem(), WholeBodyOptions::default_fddp_options());
  ocp::SolveResult last;
  for (auto _ : state) {
    last = solver.solve(s.solution.xs, s.solution.us, *exec);
    benchmark::ClobberMemory();
  }
  state.counters["iterations"] = last.iterations;
  state.counters["backward_ms"] = 1e3 * last.times.backward;
  state.counters["deriv_ms"] = 1e3 * last.times.derivatives;
}
BENCHMARK(BM_SolveAtSolution)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WarmStart(benchmark::State& state) {
  const Setup& s = setup();
  WarmStartReport report;
  for (auto _ : state) {
    benchmark::DoNotOptimize(warm_start(s.problem, {}, &report));
  }
  state.counters["ceres_iterations"] = report.iterations;
}
BENCHMARK(BM_WarmStart)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
