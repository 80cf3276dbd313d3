// mato::model timings on the Mini Cheetah (with its YAML: armature, leg joint order) at random
// states: a pool of configurations around the standing pose (bent legs, so that the four foot
// contacts are well posed) with random base poses, velocities, accelerations and torques.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "mato/model/algorithms.hpp"
#include "mato/model/derivatives.hpp"
#include "mato/model/urdf_loader.hpp"

namespace {

using namespace mato;
using namespace mato::model;

struct State {
  VecX q, v, a, tau;
};

struct MiniCheetah {
  Robot robot = load_robot(std::string(MATO_DEPLOY_DIR) + "/robots/mini_cheetah.yaml");
  std::vector<FrameIndex> feet{robot.foot_frames.begin(), robot.foot_frames.end()};
  std::vector<State> states;

  MiniCheetah() {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Model& m = robot.model;
    for (int i = 0; i < 64; ++i) {
      State s{random_configuration(m, rng), VecX(m.nv), VecX(m.nv), VecX(m.nv)};
      for (int j = 0; j < kNumJoints; ++j) {
        s.q[7 + j] = robot.config.standing_joints[static_cast<std::size_t>(j)] + 0.3 * u(rng);
      }
      for (int k = 0; k < m.nv; ++k) {
        s.v[k] = u(rng);
        s.a[k] = 5.0 * u(rng);
        s.tau[k] = k < 6 ? 0.0 : 10.0 * u(rng);
      }
      states.push_back(s);
    }
  }
};

const MiniCheetah& mini_cheetah() {
  static const MiniCheetah robot;
  return robot;
}

// Calls body(model, data, deriv, state, feet) once per iteration, cycling through the states.
template <typename Body> void run(benchmark::State& bench, Body body) {
  const MiniCheetah& mc = mini_cheetah();
  const Model& m = mc.robot.model;
  Data data(m, 4);
  DerivativeData deriv(m, 4);
  std::size_t i = 0;
  for (auto _ : bench) {
    body(m, data, deriv, mc.states[i], std::span<const FrameIndex>(mc.feet));
    benchmark::ClobberMemory();
    i = (i + 1) % mc.states.size();
  }
}

#define MATO_BENCH(name, ...)                                                        \
  void name(benchmark::State& bench) {                                               \
    run(bench, [](const Model& m, Data& data, DerivativeData& deriv, const State& s, \
                  std::span<const FrameIndex> feet) {                                \
      (void)data, (void)deriv, (void)feet;                                           \
      __VA_ARGS__;                                                                   \
    });                                                                              \
  }                                                                                  \
  BENCHMARK(name)

MATO_BENCH(BM_ForwardKinematics, forward_kinematics(m, data, s.q, s.v, s.a));
MATO_BENCH(BM_Rnea, benchmark::DoNotOptimize(rnea(m, data, s.q, s.v, s.a).data()));
MATO_BENCH(BM_Crba, benchmark::DoNotOptimize(crba(m, data, s.q).data()));
MATO_BENCH(BM_CentroidalMap,
           benchmark::DoNotOptimize(centroidal_momentum_matrix(m, data, s.q).data()));
// forward_dynamics is CRBA + tree-sparse LTDL (the library has no ABA).
MATO_BENCH(BM_ForwardDynamics,
           benchmark::DoNotOptimize(forward_dynamics(m, data, s.q, s.v, s.tau).data()));
MATO_BENCH(BM_ContactDynamics,
           benchmark::DoNotOptimize(contact_dynamics(m, data, s.q, s.v, s.tau, feet).data()));
MATO_BENCH(BM_ImpulseDynamics,
           benchmark::DoNotOptimize(impulse_dynamics(m, data, s.q, s.v, feet).data()));
MATO_BENCH(BM_RneaDerivatives, rnea_derivatives(m, deriv, s.q, s.v, s.a);
           benchmark::DoNotOptimize(deriv.dtau_dq.data()));
MATO_BENCH(BM_ForwardDynamicsDerivatives, forward_dynamics_derivatives(m, deriv, s.q, s.v, s.tau);
           benchmark::DoNotOptimize(deriv.ddq_dq.data()));
// The full set: ddq and lambda with their q, v and tau derivatives, four feet.
MATO_BENCH(BM_ContactDynamicsDerivatives,
           contact_dynamics_derivatives(m, deriv, s.q, s.v, s.tau, feet);
           benchmark::DoNotOptimize(deriv.lambda_dq.data()));
MATO_BENCH(BM_ImpulseDynamicsDerivatives, impulse_dynamics_derivatives(m, deriv, s.q, s.v, feet);
           benchmark::DoNotOptimize(deriv.lambda_dq.data()));

}  // namespace
