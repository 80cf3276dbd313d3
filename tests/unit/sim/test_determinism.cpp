// Lock-step determinism: the same commands from the same state give bit-identical states, in
// separate worlds, interleaved worlds, and one world reset and run again.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "mato/motion/motion_spec_yaml.hpp"
#include "test_support.hpp"

namespace mato::sim {
namespace {

bool bit_identical(const VecX& a, const VecX& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

bool bit_identical(const SimState& a, const SimState& b) {
  return bit_identical(a.q, b.q) && bit_identical(a.v, b.v) && bit_identical(a.tau, b.tau) &&
         std::memcmp(a.foot_force.data(), b.foot_force.data(), sizeof(double) * 3 * kNumLegs) ==
             0 &&
         a.foot_contact == b.foot_contact && a.step == b.step &&
         std::memcmp(a.imu.linear_acceleration.data(), b.imu.linear_acceleration.data(),
                     sizeof(double) * 3) == 0;
}

// Commands that change every 2 ms: random joint targets around the standing pose.
std::vector<JointCommand> command_sequence(const model::Robot& r, int count) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  const VecX stand = test::standing_q(r, 0.0).tail(kNumJoints);
  std::vector<JointCommand> out;
  for (int k = 0; k < count; ++k) {
    VecX target = stand;
    for (int j = 0; j < kNumJoints; ++j) target[j] += u(rng);
    out.push_back(
        JointCommand::hold(target, test::standing_gains(r, false), test::standing_gains(r, true)));
  }
  return out;
}

TEST(Determinism, SameCommandsGiveBitIdenticalStates) {
  const model::Robot& r = test::robot("mini_cheetah");
  const motion::MotionSpec spec =
      motion::load_motion_spec(std::string(MATO_DEPLOY_DIR) + "/motions/parkour.yaml",
                               std::string(MATO_DEPLOY_DIR) + "/robots");
  const SimConfig config;  // everything on: friction motors, armature rows, contacts on the course
  const VecX q0 = test::standing_q(r, r.config.standing_base_height + 0.1);
  const VecX v0 = VecX::Zero(r.model.nv);
  const std::vector<JointCommand> commands = command_sequence(r, 400);
  constexpr int kStepsPerCommand = 2;

  World a(r, spec.terrain, config);
  World b(r, spec.terrain, config);
  a.set_state(q0, v0);
  b.set_state(q0, v0);
  a.set_motor_mode(MotorMode::Command);
  b.set_motor_mode(MotorMode::Command);
  std::vector<SimState> trace;
  int contact_steps = 0;
  for (const JointCommand& c : commands) {  // interleaved: a, b, a, b, ...
    a.set_command(c);
    b.set_command(c);
    for (int k = 0; k < kStepsPerCommand; ++k) {
      a.step();
      b.step();
      ASSERT_TRUE(bit_identical(a.state(), b.state())) << "diverged at step " << a.state().step;
      trace.push_back(a.state());
      contact_steps += a.contact_count() > 0 ? 1 : 0;
    }
  }
  EXPECT_GT(contact_steps, 100) << "the run should include contacts";

  // One world, reset to the same state, replays the same trace.
  a.set_state(q0, v0);
  a.reset_clock();
  std::size_t n = 0;
  for (const JointCommand& c : commands) {
    a.set_command(c);
    for (int k = 0; k < kStepsPerCommand; ++k, ++n) {
      a.step();
      ASSERT_TRUE(bit_identical(a.state(), trace[n])) << "reset world diverged at step " << n;
    }
  }
}

}  // namespace
}  // namespace mato::sim
