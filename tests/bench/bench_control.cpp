// mato::control timings on the Mini Cheetah, standing on all four feet (the largest QP: every
// force free). Two kinds of input:
//  * a closed-loop trace: the states every 10 ms of the centroidal MPC recovering from a push
//    (contact_simulation.hpp), taken in order, so warm starts are those of a control loop;
//  * random pushes (0.4 m/s and rad/s in every dof, 2 cm, 0.1 rad), each call a different one:
//    the worst case, with many active friction constraints and cold-ish warm starts.
//   BM_Linearize/<N>         sample the plan + linearize (9) + discretize, N steps
//   BM_Condense/<N>          ... + condense (11) + constraints (the whole QP build)
//   BM_QpSolve/<N>           the dense QP alone (closed-loop trace), warm-started from the
//                            previous tick's solve
//   BM_MpcStep/<N>           linearize + condense + solve + inverse dynamics: one MPC tick
//                            (closed-loop trace); BM_MpcStepRandom/<N> on random pushes
//   BM_InverseDynamics       ID alone (every control tick)
//   BM_ConvexMpcStep/<N>     the original convex MPC: build + solve + stance torques
// Each reports the median and 99th percentile of single calls (counters p50_us, p99_us) next to
// Google Benchmark's mean.
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <random>
#include <vector>

#include "contact_simulation.hpp"
#include "mato/control/config.hpp"
#include "mato/core/clock.hpp"
#include "mato/model/algorithms.hpp"
#include "test_support.hpp"

namespace {

using namespace mato;
using namespace mato::control;

struct Fixture {
  const model::Robot& robot = testing::mini_cheetah();
  Plan plan = testing::make_plan(
      testing::standing_trajectory(robot, testing::standing_configuration(robot), 5.0, 0.01));
  std::vector<RobotState> states;  // random pushes
  std::vector<RobotState> trace;   // closed loop, every 10 ms
  Fixture() {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 256; ++i) {
      RobotState s;
      s.q = testing::standing_configuration(robot, Vec3(0.05 * u(rng), 0.05 * u(rng), 0.1 * u(rng)),
                                            0.29 + 0.02 * u(rng));
      s.q.head<2>() << 0.02 * u(rng), 0.02 * u(rng);
      for (int j = 0; j < kNumJoints; ++j) s.q[7 + j] += 0.05 * u(rng);
      for (int k = 0; k < s.v.size(); ++k) s.v[k] = 0.4 * u(rng);
      states.push_back(s);
    }
    // The closed-loop trace: pushed at t = 0 (feet kept still), 2 s at 500 Hz.
    ConfigVector q0 = testing::standing_configuration(robot);
    VelocityVector v0 = VelocityVector::Zero();
    v0.head<6>() << 0.1, -0.08, 0.05, 0.3, -0.2, 0.3;
    model::Data data(robot.model);
    model::forward_kinematics(robot.model, data, q0);
    MatX J(3, robot.model.nv);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      model::frame_point_jacobian(robot.model, data,
                                  robot.foot_frames[static_cast<std::size_t>(leg)], J);
      v0.segment<3>(6 + 3 * leg) =
          J.block<3, 3>(0, 6 + 3 * leg).lu().solve(-J.leftCols<6>() * v0.head<6>());
    }
    testing::ContactSimulation sim(robot, q0, v0, {true, true, true, true});
    CentroidalMpcController controller(robot, CentroidalMpcControllerSettings{},
                                       TouchdownSettings{});
    controller.start(plan);
    ControlOutput out;
    for (int k = 0; k < 1000; ++k) {
      if (k % 5 == 0) trace.push_back(sim.state());
      controller.compute(0.002 * k, sim.state(), out);
      for (int s = 0; s < 4; ++s) sim.step(out.command, 0.0005);
    }
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

Nanoseconds thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<Nanoseconds>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// Times each call of `body(i)` and reports the median and 99th percentile of the wall time
// (p50_us, p99_us: what a loop sees, preemption by other processes included) and of this
// thread's CPU time (cpu_p50_us, cpu_p99_us: the computation alone).
template <typename Body> void timed(benchmark::State& state, Body&& body) {
  std::vector<double> wall, cpu;
  wall.reserve(1 << 16);
  cpu.reserve(1 << 16);
  std::size_t i = 0;
  for (auto _ : state) {
    const Nanoseconds start = monotonic_ns();
    const Nanoseconds cpu_start = thread_cpu_ns();
    body(i++);
    const Nanoseconds cpu_end = thread_cpu_ns();
    const Nanoseconds end = monotonic_ns();
    if (wall.size() < wall.capacity()) {
      wall.push_back(1e-3 * static_cast<double>(end - start));
      cpu.push_back(1e-3 * static_cast<double>(cpu_end - cpu_start));
    }
  }
  if (wall.empty()) return;
  const auto percentile = [](std::vector<double>& v, std::size_t num, std::size_t den) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, v.size() * num / den)];
  };
  state.counters["p50_us"] = percentile(wall, 1, 2);
  state.counters["p99_us"] = percentile(wall, 99, 100);
  state.counters["cpu_p50_us"] = percentile(cpu, 1, 2);
  state.counters["cpu_p99_us"] = percentile(cpu, 99, 100);
}

CentroidalMpcSettings mpc_settings(int horizon) {
  CentroidalMpcSettings s;
  s.horizon = horizon;
  return s;
}

void BM_Linearize(benchmark::State& state) {
  const Fixture& f = fixture();
  CentroidalMpc mpc(f.robot.model, f.robot.foot_frames,
                    mpc_settings(static_cast<int>(state.range(0))));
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
  CentroidalMpc mpc(f.robot.model, f.robot.foot_frames,
                    mpc_settings(static_cast<int>(state.range(0))));
  timed(state, [&](std::size_t i) {
    const RobotState& s = f.states[i % f.states.size()];
    mpc.build(f.plan, ReferenceClock::uniform(0.5), s.q, s.v);
    benchmark::DoNotOptimize(mpc.problem().P.data());
  });
}

void BM_QpSolve(benchmark::State& state) {
  const Fixture& f = fixture();
  CentroidalMpc mpc(f.robot.model, f.robot.foot_frames,
                    mpc_settings(static_cast<int>(state.range(0))));
  // The problems are built outside the timing; the solves follow each other warm-started.
  std::vector<qp::Problem> problems;
  for (std::size_t k = 0; k < f.trace.size(); ++k) {
    mpc.build(f.plan, ReferenceClock::uniform(0.01 * static_cast<double>(k)), f.trace[k].q,
              f.trace[k].v);
    problems.push_back(mpc.problem());
  }
  const int n = mpc.num_variables(), m = mpc.num_constraints();
  qp::Workspace ws(n, m);
  qp::Result result(n, m);
  qp::solve(problems[0], qp::Settings{}, ws, result);
  long failures = 0;
  timed(state, [&](std::size_t i) {
    if (qp::solve(problems[i % problems.size()], qp::Settings{}, result.active, ws, result) !=
        qp::Status::Solved)
      ++failures;
  });
  state.counters["failures"] = static_cast<double>(failures);
  state.counters["variables"] = n;
}

void mpc_step(benchmark::State& state, const std::vector<RobotState>& states, bool advance_clock) {
  const Fixture& f = fixture();
  CentroidalMpc mpc(f.robot.model, f.robot.foot_frames,
                    mpc_settings(static_cast<int>(state.range(0))));
  InverseDynamics id(f.robot.model, f.robot.foot_frames);
  long failures = 0;
  long iterations = 0, solves = 0;
  timed(state, [&](std::size_t i) {
    const std::size_t k = i % states.size();
    const RobotState& s = states[k];
    const double t = advance_clock ? 0.01 * static_cast<double>(k) : 0.5;
    if (mpc.solve(f.plan, ReferenceClock::uniform(t), s.q, s.v) != qp::Status::Solved) ++failures;
    iterations += mpc.result().iterations;
    ++solves;
    const CentroidalInput u = mpc.first_input();
    const LegVectors forces = Eigen::Map<const LegVectors>(u.data());
    benchmark::DoNotOptimize(id.compute(s.q, s.v, forces, u.tail<kNumJoints>()).data());
  });
  state.counters["failures"] = static_cast<double>(failures);
  state.counters["qp_iterations"] =
      solves > 0 ? static_cast<double>(iterations) / static_cast<double>(solves) : 0.0;
}

void BM_MpcStep(benchmark::State& state) { mpc_step(state, fixture().trace, true); }
void BM_MpcStepRandom(benchmark::State& state) { mpc_step(state, fixture().states, false); }

void BM_InverseDynamics(benchmark::State& state) {
  const Fixture& f = fixture();
  InverseDynamics id(f.robot.model, f.robot.foot_frames);
  const LegVectors forces =
      testing::balancing_forces(f.robot, f.states[0].q, {true, true, true, true});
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
BENCHMARK(BM_MpcStepRandom)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InverseDynamics)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ConvexMpcStep)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);

}  // namespace
