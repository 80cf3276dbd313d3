// mato::centroidal solve times per shipped motion: the first alternating iteration (cold, from
// the spec guess), a warm re-solve (previous primal-dual point), and three alternating
// iterations as in Table I of the paper (cold, then twice: reference = the previous solution
// seen through motion::Trajectory, warm start), with Ipopt iteration counts as counters.
// Paper, Table I (CEN, 3 iterations, aggregated): twisting jump 45.3 s, cantering 36.8 s,
// parkour 213 s, inertia shaping 35.9 s.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "mato/centroidal/centroidal.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec_yaml.hpp"

namespace {

using namespace mato;
using namespace mato::centroidal;

const std::string kDeploy = MATO_DEPLOY_DIR;

CentroidalOptions options_for(const std::string& motion) {
  CentroidalOptions options;
  options.solver.max_iterations = 1000;
  options.solver.max_cpu_time = 300.0;
  options.solver.max_wall_time = 600.0;
  if (motion.rfind("parkour", 0) == 0) {  // see tests/unit/centroidal/test_parkour.cpp
    options.constraints.box_half_extent = Vec3(0.225, 0.10, 0.15);
    options.constraints.max_normal_force_factor = 3.0;
  }
  return options;
}

struct Setup {
  model::Robot robot;
  CentroidalProblem problem;
  CentroidalOptions options;
};

const Setup& setup(const std::string& motion) {
  static std::map<std::string, Setup> cache;
  auto it = cache.find(motion);
  if (it == cache.end()) {
    const motion::MotionSpec spec = motion::load_motion_spec(kDeploy + "/motions/" + motion + ".yaml", kDeploy + "/robots");
    model::Robot robot = model::load_robot(kDeploy + "/robots/" + spec.robot + ".yaml");
    CentroidalProblem problem = make_problem(spec, robot);
    it = cache.emplace(motion, Setup{std::move(robot), std::move(problem), options_for(motion)}).first;
  }
  return it->second;
}

void report(benchmark::State& state, const SolverStats& s, int solves = 1) {
  state.counters["ipopt_iterations"] = s.iterations;
  state.counters["cpu_s"] = s.cpu_time;
  state.counters["violation"] = s.constraint_violation;
  state.counters["success"] = s.status == SolveStatus::Success ? 1.0 : 0.0;
  state.counters["solves"] = solves;
}

void Cold(benchmark::State& state, const std::string& motion) {
  const Setup& s = setup(motion);
  SolverStats stats;
  for (auto _ : state) stats = solve(s.problem, s.options).stats;
  report(state, stats);
}

void Warm(benchmark::State& state, const std::string& motion) {
  const Setup& s = setup(motion);
  const CentroidalResult first = solve(s.problem, s.options);
  SolveInputs inputs;
  inputs.warm_start = &first;
  SolverStats stats;
  for (auto _ : state) stats = solve(s.problem, s.options, inputs).stats;
  report(state, stats);
}

void ThreeIterations(benchmark::State& state, const std::string& motion) {
  const Setup& s = setup(motion);
  SolverStats total;
  for (auto _ : state) {
    CentroidalResult result = solve(s.problem, s.options);
    total = result.stats;
    for (int iteration = 1; iteration < 3; ++iteration) {
      const WholeBodyReference reference = reference_from_trajectory(
          to_motion_trajectory(result.trajectory, s.problem), s.robot, s.problem.spec.terrain);
      SolveInputs inputs;
      inputs.reference = &reference;
      inputs.warm_start = &result;
      result = solve(s.problem, s.options, inputs);
      total.iterations += result.stats.iterations;
      total.cpu_time += result.stats.cpu_time;
      total.constraint_violation = std::max(total.constraint_violation, result.stats.constraint_violation);
      if (result.stats.status != SolveStatus::Success) total.status = result.stats.status;
    }
  }
  report(state, total, 3);
}

#define MATO_CENTROIDAL_BENCH(motion)                                                          \
  BENCHMARK_CAPTURE(Cold, motion, #motion)->Unit(benchmark::kMillisecond)->Iterations(1);      \
  BENCHMARK_CAPTURE(Warm, motion, #motion)->Unit(benchmark::kMillisecond)->Iterations(1);      \
  BENCHMARK_CAPTURE(ThreeIterations, motion, #motion)->Unit(benchmark::kMillisecond)->Iterations(1)

MATO_CENTROIDAL_BENCH(twisting_jump);
MATO_CENTROIDAL_BENCH(canter);
MATO_CENTROIDAL_BENCH(parkour);
MATO_CENTROIDAL_BENCH(zero_g_reorientation);
MATO_CENTROIDAL_BENCH(trot);
MATO_CENTROIDAL_BENCH(canter_a1);
MATO_CENTROIDAL_BENCH(parkour_a1);
MATO_CENTROIDAL_BENCH(zero_g_reorientation_a1);

}  // namespace
