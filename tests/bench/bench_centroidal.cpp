// mato::centroidal solve times per shipped motion (figures: docs/RESULTS.md, "Measurements
// moved from the library pages"):
//   Cold/<motion>/ellipsoid_<on|off>             first alternating iteration: no reference, the
//                                                spec guess
//   Warm/<motion>/ellipsoid_<on|off>             the same problem re-solved from the previous
//                                                primal-dual point
//   ThreeIterations/<motion>/ellipsoid_<on|off>  three CEN solves as in Table I of the paper: cold,
//                                                then twice with a reference (the previous CEN
//                                                solution seen through motion::Trajectory, a
//                                                stand-in for WBD) and a warm start
// Each motion runs with the spec's ellipsoid setting and, for Cold and Warm, also the other one.
// Counters: Ipopt iterations, process CPU seconds of the Ipopt calls, success (1 = every solve of
// the run reached Ipopt's Solve_Succeeded), constraint violation, NLP size. With
// --benchmark_repetitions=N the aggregates add a p99 to Google Benchmark's mean, median, stddev.
// Paper, Table I (CEN, 3 iterations, aggregated): twisting jump 45.3 s, cantering 36.8 s,
// parkour 213 s, inertia shaping 35.9 s.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "mato/centroidal/centroidal.hpp"
#include "mato/centroidal/ordering.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec_yaml.hpp"

namespace {

using namespace mato;
using namespace mato::centroidal;

const std::string kDeploy = MATO_DEPLOY_DIR;

const std::vector<std::string> kMotions = {
    "twisting_jump", "canter",    "parkour",    "zero_g_reorientation",
    "trot",          "canter_a1", "parkour_a1", "zero_g_reorientation_a1"};

struct Setup {
  model::Robot robot;
  CentroidalProblem problem;
};

const Setup& setup(const std::string& motion) {
  static std::map<std::string, Setup> cache;
  auto it = cache.find(motion);
  if (it == cache.end()) {
    const motion::MotionSpec spec =
        motion::load_motion_spec(kDeploy + "/motions/" + motion + ".yaml", kDeploy + "/robots");
    model::Robot robot = model::load_robot(kDeploy + "/robots/" + spec.robot + ".yaml");
    CentroidalProblem problem = make_problem(spec, robot);
    it = cache.emplace(motion, Setup{std::move(robot), std::move(problem)}).first;
  }
  return it->second;
}

// Default options; the parkour needs a larger kinematic box and force limit
// (tests/unit/centroidal/test_parkour.cpp). With the spec's ellipsoid setting the limits leave
// room for the slowest solve on a loaded machine; the other setting keeps the library's default
// limits (500 iterations, 60 s CPU, 120 s wall): the parkour with the ellipsoid and the zero-g
// reorientation without it do not solve, and end there.
CentroidalOptions options_for(const std::string& motion, bool ellipsoid) {
  CentroidalOptions options;
  options.ellipsoid = ellipsoid;
  if (ellipsoid == setup(motion).problem.ellipsoid_default()) {
    options.solver.max_iterations = 1000;
    options.solver.max_cpu_time = 300.0;
    options.solver.max_wall_time = 600.0;
  }
  if (motion.rfind("parkour", 0) == 0) {
    options.constraints.box_half_extent = Vec3(0.225, 0.10, 0.15);
    options.constraints.max_normal_force_factor = 3.0;
  }
  return options;
}

// Nearest-rank percentile of the repetitions (with few repetitions p99 is their maximum).
double p99(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const auto rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

struct Totals {
  int iterations = 0;
  double cpu = 0.0;
  double violation = 0.0;
  bool success = true;
  SolverStats last;  // NLP size of the last solve
  void add(const SolverStats& s) {
    last = s;
    iterations += s.iterations;
    cpu += s.cpu_time;
    violation = std::max(violation, s.constraint_violation);
    success = success && s.status == SolveStatus::Success;
  }
};

void report(benchmark::State& state, const Totals& t) {
  state.counters["ipopt_iterations"] = t.iterations;
  state.counters["cpu_s"] = t.cpu;
  state.counters["violation"] = t.violation;
  state.counters["success"] = t.success ? 1.0 : 0.0;
  state.counters["variables"] = t.last.variables;
  state.counters["rows"] = t.last.constraints;
  state.counters["jacobian_nnz"] = t.last.jacobian_nonzeros;
  state.counters["hessian_nnz"] = t.last.hessian_nonzeros;
}

void Cold(benchmark::State& state, const std::string& motion, bool ellipsoid) {
  const Setup& s = setup(motion);
  const CentroidalOptions options = options_for(motion, ellipsoid);
  Totals totals;
  for (auto _ : state) {
    totals = {};
    totals.add(solve(s.problem, options).stats);
  }
  report(state, totals);
}

void Warm(benchmark::State& state, const std::string& motion, bool ellipsoid) {
  const Setup& s = setup(motion);
  const CentroidalOptions options = options_for(motion, ellipsoid);
  const CentroidalResult first = solve(s.problem, options);
  SolveInputs inputs;
  inputs.warm_start = &first;
  Totals totals;
  for (auto _ : state) {
    totals = {};
    totals.add(solve(s.problem, options, inputs).stats);
  }
  report(state, totals);
}

void ThreeIterations(benchmark::State& state, const std::string& motion, bool ellipsoid) {
  const Setup& s = setup(motion);
  const CentroidalOptions options = options_for(motion, ellipsoid);
  Totals totals;
  for (auto _ : state) {
    totals = {};
    CentroidalResult result = solve(s.problem, options);
    totals.add(result.stats);
    for (int iteration = 1; iteration < 3; ++iteration) {
      const WholeBodyReference reference = reference_from_trajectory(
          to_motion_trajectory(result.trajectory, s.problem), s.robot, s.problem.spec.terrain);
      SolveInputs inputs;
      inputs.reference = &reference;
      inputs.warm_start = &result;
      result = solve(s.problem, options, inputs);
      totals.add(result.stats);
    }
  }
  report(state, totals);
}

// Every motion with its spec's ellipsoid setting, Cold and Warm also with the other one. Done
// in main (after static initialisation: loading a spec needs the YAML loader's tables).
void register_benchmarks() {
  using Function = void (*)(benchmark::State&, const std::string&, bool);
  const auto add = [](const char* kind, Function function, const std::string& motion,
                      bool ellipsoid) {
    const std::string name =
        std::string(kind) + "/" + motion + (ellipsoid ? "/ellipsoid_on" : "/ellipsoid_off");
    benchmark::RegisterBenchmark(
        name.c_str(), [=](benchmark::State& state) { function(state, motion, ellipsoid); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1)
        ->ComputeStatistics("p99", p99);
  };
  for (const std::string& motion : kMotions) {
    const bool spec_ellipsoid = setup(motion).problem.ellipsoid_default();
    add("Cold", Cold, motion, spec_ellipsoid);
    add("Warm", Warm, motion, spec_ellipsoid);
    add("ThreeIterations", ThreeIterations, motion, spec_ellipsoid);
    add("Cold", Cold, motion, !spec_ellipsoid);
    add("Warm", Warm, motion, !spec_ellipsoid);
  }
}

}  // namespace

int main(int argc, char** argv) {
  mato::centroidal::run_scotch_on_one_thread();  // the ordering mato-cen plans with
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  register_benchmarks();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
