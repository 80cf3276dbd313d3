// Nothing in a control tick allocates: each controller's compute() (MPC and QP solves included)
// and the supervisor's update() with faults and recoveries, counted by an interposed malloc once
// the objects exist.
#include <atomic>
#include <cstdlib>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mato/control/config.hpp"
#include "test_support.hpp"

extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* __libc_calloc(std::size_t n, std::size_t size);
extern "C" void* __libc_realloc(void* p, std::size_t size);

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

extern "C" void* malloc(std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t n, std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}

namespace mato::control {
namespace {

class Counter {
 public:
  Counter() {
    allocations = 0;
    counting = true;
  }
  ~Counter() { counting = false; }
  long count() const { return allocations.load(); }
};

TEST(NoAllocation, CounterWorks) {
  Counter c;
  void* p = std::malloc(16);
  std::free(p);
  EXPECT_EQ(c.count(), 1);
}

TEST(NoAllocation, ControllersAndSupervisorTicks) {
  const model::Robot& robot = testing::mini_cheetah();
  const ConfigVector q = testing::standing_configuration(robot);
  const Plan plan = testing::make_plan(testing::standing_trajectory(robot, q, 2.0, 0.01));
  RobotState state;
  state.q = q;
  state.v[0] = 0.1;  // off the plan, so constraints and warm starts do work
  state.v[4] = 0.2;
  ControlConfig config = default_control_config(robot.config);
  for (ControllerKind kind :
       {ControllerKind::CentroidalMpc, ControllerKind::ConvexMpc, ControllerKind::JointPd}) {
    config.kind = kind;
    std::unique_ptr<Controller> controller = make_controller(robot, config);
    controller->start(plan);
    ControlOutput out;
    controller->compute(0.0, state, out);  // first solve (cold) outside the count
    for (int k = 1; k < 100; ++k) {
      Counter c;
      controller->compute(k * 0.002, state, out);
      EXPECT_EQ(c.count(), 0) << to_string(kind) << " tick " << k
                              << (out.solved ? " (a solve)" : "");
    }
    EXPECT_TRUE(out.ok) << to_string(kind);
  }
  config.kind = ControllerKind::CentroidalMpc;
  config.supervisor.ramp_time = 0.05;
  config.supervisor.settle_time = 0.0;
  Supervisor supervisor(robot, make_controller(robot, config), config.supervisor);
  supervisor.update(0.0, &state, 0.0);
  supervisor.set_plan(&plan);
  long allocations_in_ticks = 0;
  RobotState bad = state;
  bad.q[8] = std::nan("");
  for (int k = 1; k < 300; ++k) {
    Counter c;
    supervisor.update(k * 0.002, k % 50 == 0 ? &bad : &state, k % 70 == 0 ? 1.0 : 0.0);
    allocations_in_ticks += c.count();
  }
  EXPECT_EQ(allocations_in_ticks, 0);
  EXPECT_EQ(supervisor.status().mode, Mode::Tracking);

  // The end of a short plan and the MPC's stand after it (made and solved inside a tick).
  const Plan short_plan = testing::make_plan(testing::standing_trajectory(robot, q, 0.1, 0.01));
  Supervisor standing(robot, make_controller(robot, config), config.supervisor);
  standing.update(0.0, &state, 0.0);
  standing.set_plan(&short_plan);
  allocations_in_ticks = 0;
  for (int k = 1; k < 300; ++k) {
    Counter c;
    standing.update(k * 0.002, &state, 0.0);
    allocations_in_ticks += c.count();
  }
  EXPECT_EQ(allocations_in_ticks, 0);
  EXPECT_EQ(standing.status().mode, Mode::Standing);
  EXPECT_THAT(std::string(standing.status().message()),
              ::testing::HasSubstr("standing on centroidal_mpc"));
}

}  // namespace
}  // namespace mato::control
