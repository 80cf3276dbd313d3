// mato::control timings on the Mini Cheetah, standing on all four feet (the largest QP: every
// force free) and pushed off the plan differently at each call, so that warm starts and active
// sets change as in a control loop:
//   BM_Linearize/<N>         sample the plan + linearize (9) + discretize, N steps
//   BM_Condense/<N>          ... + condense (11) + constraints (the whole QP build)
//   BM_QpSolve/<N>           the dense QP alone, warm-started from the previous state's solve
//   BM_MpcStep/<N>           linearize + condense + solve + inverse dynamics: one MPC tick
//   BM_InverseDynamics       ID alone (every control tick)
//   BM_ConvexMpcStep/<N>     the original convex MPC: build + solve + stance torques
// Each reports the median and 99th percentile of single calls (counters p50_us, p99_us) next to
// Google Benchmark's mean.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <vector>

#include "mato/control/config.hpp"
#include "mato/core/clock.hpp"
#include "test_support.hpp"

namespace {

using namespace mato;
using namespace mato::control;

struct Fixture {
  const model::Robot& robot = testing::mini_cheetah();
  Plan plan = testing::make_plan(testing::standing_trajectory(robot, testing::standing_configuration(robot), 5.0, 0.01));
  std::vector<RobotState> states;
  Fixture() {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 256; ++i) {
      RobotState s;
      s.q = testing::standing_configuration(robot, Vec3(0.05 * u(rng), 0.05 * u(rng), 0.1 * u(rng)), 0.29 + 0.02 * u(rng));
      s.q.head<2>() << 0.02 * u(rng), 0.02 * u(rng);
      for (int j = 0; j < kNumJoints; ++j) s.q[7 + j] += 0.05 * u(rng);
      for (int k = 0; k < s.v.size(); ++k) s.v[k] = 0.4 * u(rng);
      states.push_back(s);
    }
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

// Times each call of `body(i)` and reports the median and 99th percentile.
template <typename Body> void timed(benchmark::State& state, Body&& body) {
  std::vector<double> samples;
  samples.reserve(1 << 16);
  std::size_t i = 0;
  for (auto _ : state) {
    const Nanoseconds start = monotonic_ns();
    body(i++);
    const Nanoseconds end = monotonic_ns();
    if (samples.size() < samples.capacity()) samples.push_back(1e-3 * static_cast<double>(end - start));
  }
  if (samples.empty()) return;
  std::sort(samples.begin(), samples.end());
  state.counters["p50_us"] = samples[samples.size() / 2];
  state.counters["p99_us"] = samples[std::min(samples.size() - 1, samples.size() * 99 / 100)];
}

CentroidalMpcSettings mpc_settings(int horizon) {
  CentroidalMpcSettings s;
  s.horizon = horizon;
  return s;
}

void BM_Linearize(benchmark::State& state) {
  const Fixture& f = fixture();
  CentroidalMpc mpc(f.robot.model, f.robot.foot_frames, mpc_settings(static_cast<int>(state.range(0))));
  model::Data data(f.robot.model);
  std::vector<StepLinearization> lin(static_cast<std::size_t>(state.range(0)));
  ReferencePoint ref;
  timed(state, [&](std::size_t) {
    for (std::size_t k = 0; k < lin.size(); ++k) {
      f.plan.sample(0.5 + 0.01 * static_cast<double>(k), ref);
      linearize(f.robot.model, data, ref.knot.q, ref.rpy, ref.knot.feet, lin[k]);
    }
    benchmark::DoNotOptimize(lin.back().Ah.data());
  });
}

void BM_Condense(benchmark::State& state) {
  const Fixture& f = fixture();
  CentroidalMpc mpc(f.robot.model, f.robot.foot_frames, mpc_settings(static_cast<int>(state.range(0))));
  timed(state, [&](std::size_t i) {
    const RobotState& s = f.states[i % f.states.size()];
    mpc.build(f.plan, ReferenceClock::uniform(0.5), s.q, s.v);
    benchmark::DoNotOptimize(mpc.problem().P.data());
  });
}

void BM_QpSolve(benchmark::State& state) {
  const Fixture& f = fixture();
  CentroidalMpc mpc(f.robot.model, f.robot.foot_frames, mpc_settings(static_cast<int>(state.range(0))));
  // The problems are built outside the timing; the solves follow each other warm-started.
  std::vector<qp::Problem> problems;
  for (std::size_t k = 0; k < 32; ++k) {
    mpc.build(f.plan, ReferenceClock::uniform(0.5), f.states[k].q, f.states[k].v);
    problems.push_back(mpc.problem());
  }
  const int n = mpc.num_variables(), m = mpc.num_constraints();
  qp::Workspace ws(n, m);
  qp::Result result(n, m);
  qp::solve(problems[0], qp::Settings{}, ws, result);
  long failures = 0;
  timed(state, [&](std::size_t i) {
    if (qp::solve(problems[i % problems.size()], qp::Settings{}, result.active, ws, result) != qp::Status::kSolved) ++failures;
  });
  state.counters["failures"] = static_cast<double>(failures);
  state.counters["variables"] = n;
}

void BM_MpcStep(benchmark::State& state) {
  const Fixture& f = fixture();
  CentroidalMpc mpc(f.robot.model, f.robot.foot_frames, mpc_settings(static_cast<int>(state.range(0))));
  InverseDynamics id(f.robot.model, f.robot.foot_frames);
  long failures = 0;
  timed(state, [&](std::size_t i) {
    const RobotState& s = f.states[i % f.states.size()];
    if (mpc.solve(f.plan, ReferenceClock::uniform(0.5), s.q, s.v) != qp::Status::kSolved) ++failures;
    const CentroidalInput u = mpc.first_input();
    const LegVectors forces = Eigen::Map<const LegVectors>(u.data());
    benchmark::DoNotOptimize(id.compute(s.q, s.v, forces, u.tail<kNumJoints>()).data());
  });
  state.counters["failures"] = static_cast<double>(failures);
}

void BM_InverseDynamics(benchmark::State& state) {
  const Fixture& f = fixture();
  InverseDynamics id(f.robot.model, f.robot.foot_frames);
  const LegVectors forces = testing::balancing_forces(f.robot, f.states[0].q, {true, true, true, true});
  timed(state, [&](std::size_t i) {
    const RobotState& s = f.states[i % f.states.size()];
    benchmark::DoNotOptimize(id.compute(s.q, s.v, forces, JointVector::Constant(1.0)).data());
  });
}

void BM_ConvexMpcStep(benchmark::State& state) {
  const Fixture& f = fixture();
  ConvexMpcControllerSettings s;
  s.mpc.horizon = static_cast<int>(state.range(0));
  s.solve_period = 1e-9;  // re-solve at every call
  ConvexMpcController controller(f.robot, s, TouchdownSettings{});
  controller.start(f.plan);
  ControlOutput out;
  long failures = 0;
  timed(state, [&](std::size_t i) {
    controller.compute(0.5 + 1e-6 * static_cast<double>(i), f.states[i % f.states.size()], out);
    if (!out.ok) ++failures;
  });
  state.counters["failures"] = static_cast<double>(failures);
}

BENCHMARK(BM_Linearize)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Condense)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QpSolve)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcStep)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InverseDynamics)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ConvexMpcStep)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);

}  // namespace
