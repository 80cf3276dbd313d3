// mato::sim timings. Physics alone: one dWorldStep of the Mini Cheetah with its drives, standing
// on flat ground (four foot contacts) and in flight (no contact), and on the parkour course.
// Closed loop: mato-sim as a process in lock-step, this benchmark as the controller (a PD hold
// with a state-dependent feed-forward) over DDS on the loopback profile; items are physics steps.
#include <benchmark/benchmark.h>

#include <csignal>
#include <cstdlib>

#include "child_process.hpp"
#include "mato/model/configuration.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/sim/state_log.hpp"
#include "mato/sim/world.hpp"
#include "sim_arming.hpp"
#include "sim_lockstep_client.hpp"

namespace {

using namespace mato;

const std::string kDeploy = MATO_DEPLOY_DIR;

const model::Robot& mini_cheetah() {
  static const model::Robot robot = model::load_robot(kDeploy + "/robots/mini_cheetah.yaml");
  return robot;
}

VecX standing_q(double z) {
  const model::Robot& r = mini_cheetah();
  VecX q = model::neutral(r.model);
  q[2] = z;
  for (int j = 0; j < kNumJoints; ++j)
    q[7 + j] = r.config.standing_joints[static_cast<std::size_t>(j)];
  return q;
}

sim::JointCommand hold(const VecX& q) {
  const model::Robot& r = mini_cheetah();
  VecX kp(kNumJoints), kd(kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) {
    kp[j] = r.config.kp[static_cast<std::size_t>(j % 3)];
    kd[j] = r.config.kd[static_cast<std::size_t>(j % 3)];
  }
  return sim::JointCommand::hold(q.tail(kNumJoints), kp, kd);
}

void run_steps(benchmark::State& state, sim::World& world) {
  for (auto _ : state) {
    world.step();
    benchmark::DoNotOptimize(world.state().q.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["contacts"] = world.contact_count();
}

void BM_PhysicsStepStanding(benchmark::State& state) {
  sim::World world(mini_cheetah(), motion::Terrain::flat(), sim::SimConfig{});
  const VecX q = standing_q(mini_cheetah().config.standing_base_height);
  world.set_state(q, VecX::Zero(mini_cheetah().model.nv));
  world.set_command(hold(q));
  world.set_motor_mode(sim::MotorMode::Command);
  world.step(500);  // settled on its feet
  run_steps(state, world);
}
BENCHMARK(BM_PhysicsStepStanding);

void BM_PhysicsStepFlight(benchmark::State& state) {
  sim::SimConfig config;
  config.gravity.setZero();
  sim::World world(mini_cheetah(), motion::Terrain::none(), config);
  const VecX q = standing_q(1.0);
  world.set_state(q, VecX::Zero(mini_cheetah().model.nv));
  world.set_command(hold(q));
  world.set_motor_mode(sim::MotorMode::Command);
  run_steps(state, world);
}
BENCHMARK(BM_PhysicsStepFlight);

void BM_PhysicsStepParkourCourse(benchmark::State& state) {
  const motion::MotionSpec spec =
      motion::load_motion_spec(kDeploy + "/motions/parkour.yaml", kDeploy + "/robots");
  sim::World world(mini_cheetah(), spec.terrain, sim::SimConfig{});
  const VecX q = standing_q(mini_cheetah().config.standing_base_height);
  world.set_state(q, VecX::Zero(mini_cheetah().model.nv));
  world.set_command(hold(q));
  world.set_motor_mode(sim::MotorMode::Command);
  world.step(500);
  run_steps(state, world);
}
BENCHMARK(BM_PhysicsStepParkourCourse);

void BM_LogRow(benchmark::State& state) {
  sim::World world(mini_cheetah(), motion::Terrain::flat(), sim::SimConfig{});
  const VecX q = standing_q(mini_cheetah().config.standing_base_height);
  world.set_state(q, VecX::Zero(mini_cheetah().model.nv));
  sim::StateLog log("/dev/null", mini_cheetah().model);
  const sim::JointCommand command = hold(q);
  for (auto _ : state) log.write(world.state(), command);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LogRow);

// Lock-step over DDS: each iteration is one controller tick (state in, command out) and
// `steps_per_command` physics steps in the simulator process.
void BM_LockstepClosedLoopOverDds(benchmark::State& state) {
  const int steps_per_command = static_cast<int>(state.range(0));
  setenv("CYCLONEDDS_URI", ("file://" + kDeploy + "/dds/loopback.xml").c_str(), 0);
  setenv("MATO_DOMAIN_ID", "46", 0);
  test::ChildProcess sim(
      MATO_SIM_EXECUTABLE,
      {"--motion", kDeploy + "/motions/parkour.yaml", "--clock", "lockstep", "--steps-per-command",
       std::to_string(steps_per_command), "--log-level", "warn"});
  dds::Participant participant;
  test::LockstepClient client(participant);
  if (!client.connect(20'000'000'000)) {
    state.SkipWithError("mato-sim did not appear on DDS");
    return;
  }
  if (const std::string problem = test::arm_sim(participant); !problem.empty()) {
    state.SkipWithError(("mato-sim: " + problem).c_str());
    return;
  }
  motion::JointVector joints;
  for (int j = 0; j < kNumJoints; ++j)
    joints[j] = mini_cheetah().config.standing_joints[static_cast<std::size_t>(j)];
  std::optional<dds::RobotStateData> robot = client.next_state(10'000'000'000);
  double tick = 0.0;
  for (auto _ : state) {
    if (!robot) {
      state.SkipWithError("no state from mato-sim");
      break;
    }
    client.send(test::hold_command(*robot, joints, 80.0, 2.0, tick++));
    robot = client.next_state(10'000'000'000);
  }
  state.SetItemsProcessed(state.iterations() * steps_per_command);
  state.counters["ticks/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  sim.send_signal(SIGINT);
  sim.wait_exit(10'000'000'000);
}
BENCHMARK(BM_LockstepClosedLoopOverDds)
    ->Arg(1)
    ->Arg(2)
    ->Arg(10)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace
