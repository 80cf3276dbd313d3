// "Algorithms do not allocate": every algorithm runs with malloc instrumented and must not
// call it once Data exists (glibc-specific: malloc is interposed and forwards to
// __libc_malloc).
#include <atomic>
#include <cstdlib>

#include "test_support.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

// Interpose glibc's malloc (Eigen and operator new both end up here) to count calls.
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_malloc(size);
}

namespace mato::model::test {
namespace {

// Allocations made by `action`.
long allocations_of(const std::function<void()>& action) {
  g_allocations = 0;
  g_counting = true;
  action();
  g_counting = false;
  return g_allocations.load();
}

TEST(NoAllocation, AlgorithmsUseOnlyTheirData) {
  const Robot& robot = mini_cheetah();
  const Model& model = robot.model;
  Data data(model);
  std::mt19937 rng(100);
  VecX q = neutral(model);
  q[2] = robot.config.standing_base_height;
  for (int i = 0; i < kNumJoints; ++i) q[7 + i] = robot.config.standing_joints[i];
  const VecX v = random_vector(rng, model.nv), a = random_vector(rng, model.nv);
  const VecX tau = random_vector(rng, model.nv);
  VecX q_out(model.nq), v_out(model.nv);
  MatX J(6, model.nv), J3(3, model.nv);
  const std::array<FrameIndex, 4> feet = robot.foot_frames;
  const std::array<PointForce, 2> forces = {PointForce{feet[0], Vec3(1, 2, 3)},
                                            PointForce{feet[3], Vec3(0, 0, 9)}};
  const std::function<void()> actions[] = {
      [&] { forward_kinematics(model, data, q, v, a); },
      [&] { update_frame_placements(model, data); },
      [&] { frame_jacobian(model, data, feet[1], J); },
      [&] { frame_point_jacobian(model, data, feet[1], J3); },
      [&] { frame_acceleration_bias(model, data, q, v, feet[2]); },
      [&] { center_of_mass(model, data, q, v); },
      [&] { com_jacobian(model, data, q); },
      [&] { rnea(model, data, q, v, a); },
      [&] { rnea(model, data, q, v, a, forces); },
      [&] { nonlinear_effects(model, data, q, v); },
      [&] { gravity_terms(model, data, q); },
      [&] { crba(model, data, q); },
      [&] { cholesky_decompose(model, data); },
      [&] { centroidal_momentum(model, data, q, v); },
      [&] { centroidal_momentum_bias(model, data, q, v); },
      [&] { composite_inertia_at_com(model, data, q); },
      [&] { forward_dynamics(model, data, q, v, tau); },
      [&] { contact_dynamics(model, data, q, v, tau, feet); },
      [&] { impulse_dynamics(model, data, q, v, feet); },
      [&] { integrate(model, q, v, 0.01, q_out); },
      [&] { difference(model, q, q_out, v_out); },
  };
  for (std::size_t k = 0; k < std::size(actions); ++k) {
    EXPECT_EQ(allocations_of(actions[k]), 0) << "algorithm #" << k;
  }
  // The counter works: an allocating call is seen.
  EXPECT_GT(allocations_of([&] { VecX x = integrate(model, q, v, 0.01); }), 0);
}

}  // namespace
}  // namespace mato::model::test
