// mato-sim as a process, driven over DDS in lock-step by this test (the controller): runs are
// bit-identical to each other and to an in-process mato::sim::World fed the same commands; bad
// commands are rejected and counted; an e-stop damps the drives; a bad robot file is exit 2.
#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <map>
#include <sstream>

#include "convert.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/sim/command_gate.hpp"
#include "mato/sim/spawn.hpp"
#include "mato/sim/world.hpp"
#include "service_config.hpp"
#include "sim_arming.hpp"
#include "sim_lockstep_client.hpp"
#include "system_test_env.hpp"

namespace mato::test {
namespace {

const std::string kDeploy = MATO_DEPLOY_DIR;
const std::string kMotion = kDeploy + "/motions/parkour.yaml";
constexpr int kStepsPerCommand = 2;

std::vector<std::string> sim_args(std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"--motion",
                                kMotion,
                                "--clock",
                                "lockstep",
                                "--steps-per-command",
                                std::to_string(kStepsPerCommand),
                                "--spawn",
                                "air",
                                "--drop-height",
                                "0.1",
                                "--log-level",
                                "warn"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// "mato-sim: steps=10 rejected=2 ..." -> {steps: 10, rejected: 2, ...}
std::map<std::string, std::string> summary_of(const std::string& line) {
  std::map<std::string, std::string> out;
  std::istringstream in(line);
  for (std::string word; in >> word;) {
    const auto eq = word.find('=');
    if (eq != std::string::npos) out[word.substr(0, eq)] = word.substr(eq + 1);
  }
  return out;
}

// Stops the simulator and returns its summary line's fields.
std::map<std::string, std::string> stop(ChildProcess& sim) {
  sim.send_signal(SIGINT);
  const auto line = sim.read_line(10 * kSecond);
  EXPECT_TRUE(line.has_value()) << "no summary from mato-sim";
  EXPECT_EQ(sim.wait_exit(10 * kSecond), 0);
  return line ? summary_of(*line) : std::map<std::string, std::string>{};
}

const model::Robot& mini_cheetah() {
  static const model::Robot robot = model::load_robot(kDeploy + "/robots/mini_cheetah.yaml");
  return robot;
}

motion::JointVector standing_joints() {
  motion::JointVector j;
  for (int k = 0; k < kNumJoints; ++k)
    j[k] = mini_cheetah().config.standing_joints[static_cast<std::size_t>(k)];
  return j;
}

struct LockstepRun {
  std::vector<dds::RobotStateData> states;  // states[0] = spawn, states[k + 1] after command k
  std::vector<dds::JointCommandData> commands;
  std::map<std::string, std::string> summary;
};

LockstepRun lockstep_run(int ticks) {
  LockstepRun run;
  ChildProcess sim(MATO_SIM_EXECUTABLE, sim_args());
  dds::Participant participant;
  LockstepClient client(participant);
  EXPECT_TRUE(client.connect(20 * kSecond)) << "mato-sim did not appear";
  EXPECT_EQ(arm_sim(participant), "");
  for (int k = 0; k <= ticks; ++k) {
    std::optional<dds::RobotStateData> state = client.next_state(10 * kSecond);
    if (!state) {
      ADD_FAILURE() << "no state after command " << k;
      break;
    }
    run.states.push_back(*state);
    if (k == ticks) break;
    run.commands.push_back(hold_command(*state, standing_joints(), 80.0, 2.0, k));
    client.send(run.commands.back());
  }
  run.summary = stop(sim);
  return run;
}

bool same_bits(const double* a, const double* b, std::size_t n) {
  return std::memcmp(a, b, n * sizeof(double)) == 0;
}

bool bit_identical(const dds::RobotStateData& a, const dds::RobotStateData& b) {
  return same_bits(a.q.data(), b.q.data(), a.q.size()) &&
         same_bits(a.v.data(), b.v.data(), a.v.size()) &&
         same_bits(a.tau.data(), b.tau.data(), a.tau.size()) && a.foot_contact == b.foot_contact &&
         same_bits(a.imu.linear_acceleration.data(), b.imu.linear_acceleration.data(), 3);
}

TEST(SimSystemLockstep, RunsAreBitIdenticalAndEqualAnInProcessWorld) {
  constexpr int kTicks = 400;  // 0.8 s: the drop, the landing, standing
  const LockstepRun first = lockstep_run(kTicks);
  const LockstepRun second = lockstep_run(kTicks);
  ASSERT_EQ(first.states.size(), static_cast<std::size_t>(kTicks + 1));
  ASSERT_EQ(second.states.size(), first.states.size());
  int contacts = 0;
  for (std::size_t k = 0; k < first.states.size(); ++k) {
    ASSERT_TRUE(bit_identical(first.states[k], second.states[k])) << "runs differ at state " << k;
    contacts += first.states[k].foot_contact[0] ? 1 : 0;
  }
  EXPECT_GT(contacts, 100) << "the robot should have landed";
  EXPECT_EQ(first.summary.at("steps"), std::to_string(kTicks * kStepsPerCommand));
  EXPECT_EQ(first.summary.at("accepted"), std::to_string(kTicks));
  EXPECT_EQ(first.summary.at("rejected"), "0");

  // The same world in this process, through the same gate, fed the commands that crossed DDS.
  const motion::MotionSpec spec = motion::load_motion_spec(kMotion, kDeploy + "/robots");
  const sim_service::ServiceConfig config = sim_service::default_config(spec);
  const sim::SpawnState spawn =
      sim::spawn_state(mini_cheetah(), spec, {sim::SpawnMode::InAir, 0.1});
  sim::World world(mini_cheetah(), spec.terrain, config.sim);
  world.set_state(spawn.q, spawn.v);
  VecX kp(kNumJoints), kd(kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) {
    kp[j] = mini_cheetah().config.kp[static_cast<std::size_t>(j % 3)];
    kd[j] = mini_cheetah().config.kd[static_cast<std::size_t>(j % 3)];
  }
  sim::CommandGate gate(sim::CommandLimits::from_config(config.sim.motors, kNumJoints),
                        config.command_timeout,
                        sim::JointCommand::hold(spawn.q.tail(kNumJoints), kp, kd));
  ASSERT_TRUE(gate.arm());  // as the process was, before the first command
  EXPECT_TRUE(bit_identical(sim_service::robot_state_of(world.state()), first.states[0]));
  for (std::size_t k = 0; k < first.commands.size(); ++k) {
    ASSERT_FALSE(
        gate.offer(sim_service::joint_command_of(first.commands[k]), world.time()).has_value());
    for (int s = 0; s < kStepsPerCommand; ++s) {
      world.set_motor_mode(gate.update(world.time()));
      world.set_command(gate.command());
      world.step();
    }
    ASSERT_TRUE(bit_identical(sim_service::robot_state_of(world.state()), first.states[k + 1]))
        << "the process and the in-process world differ after command " << k;
  }
}

TEST(SimSystemLockstep, BadCommandsAreRejectedAndTheLastValidOneHolds) {
  ChildProcess sim(MATO_SIM_EXECUTABLE, sim_args());
  dds::Participant participant;
  LockstepClient client(participant);
  ASSERT_TRUE(client.connect(20 * kSecond));
  ASSERT_EQ(arm_sim(participant), "");
  std::optional<dds::RobotStateData> state = client.next_state(10 * kSecond);
  ASSERT_TRUE(state);
  const dds::JointCommandData good = hold_command(*state, standing_joints(), 80.0, 2.0, 0);
  client.send(good);
  ASSERT_TRUE(state = client.next_state(10 * kSecond));

  mato_msg_JointCommand nan = dds::to_msg(good);
  nan.q_des[4] = std::numeric_limits<double>::quiet_NaN();
  client.send_raw(nan);
  ASSERT_TRUE(state = client.next_state(10 * kSecond))
      << "a NaN command must not stop the simulator";
  EXPECT_TRUE(state->q.allFinite() && state->tau.allFinite());

  dds::JointCommandData greedy = good;
  greedy.kp[7] = 1e5;  // far above motors.max_kp
  client.send(greedy);
  ASSERT_TRUE(state = client.next_state(10 * kSecond));
  EXPECT_LT(state->tau.cwiseAbs().maxCoeff(), 26.0 + 1e-9) << "never beyond the effort limits";

  // An enum out of range never reaches the simulator: Cyclone refuses it when deserialising,
  // so there is no tick (only the unchanged state re-sent, which the client ignores).
  mato_msg_JointCommand bad_mode = dds::to_msg(good);
  bad_mode.leg_mode[2] = static_cast<mato_msg_LegMode>(42);
  client.send_raw(bad_mode);
  EXPECT_FALSE(client.next_state(kSecond).has_value());

  const auto summary = stop(sim);
  EXPECT_EQ(summary.at("received"), "3");
  EXPECT_EQ(summary.at("accepted"), "1");
  EXPECT_EQ(summary.at("rejected"), "2");
  EXPECT_EQ(summary.at("steps"), std::to_string(3 * kStepsPerCommand))
      << "rejected commands still tick";
}

TEST(SimSystemLockstep, EstopDampsTheDrives) {
  ChildProcess sim(MATO_SIM_EXECUTABLE, sim_args());
  dds::Participant participant;
  LockstepClient client(participant);
  dds::Writer<mato_msg_EStop> estop(participant, dds::topics::estop);
  ASSERT_TRUE(client.connect(20 * kSecond));
  ASSERT_EQ(arm_sim(participant), "");
  ASSERT_TRUE(estop.wait_for_readers(1, 20 * kSecond));
  std::optional<dds::RobotStateData> state;
  motion::JointVector bent = standing_joints();
  bent.array() += 0.15;  // PD torques of about 80 * 0.15 = 12 N m
  ASSERT_TRUE(state = client.next_state(10 * kSecond));
  dds::JointCommandData first = hold_command(*state, bent, 80.0, 2.0, 0);
  first.tau_ff.setZero();
  client.send(first);
  ASSERT_TRUE(state = client.next_state(10 * kSecond));
  EXPECT_GT(state->tau.cwiseAbs().maxCoeff(), 5.0) << "PD torques before the e-stop";

  mato_msg_EStop stop_msg{};
  dds::assign(stop_msg.source, "sim_system_test");
  dds::assign(stop_msg.reason, "test");
  stop_msg.engaged = true;
  estop.publish(stop_msg);
  ASSERT_TRUE(estop.wait_for_acks(10 * kSecond));
  dds::JointCommandData c = hold_command(*state, bent, 80.0, 2.0, 0);
  c.tau_ff.setZero();
  client.send(c);
  ASSERT_TRUE(state = client.next_state(10 * kSecond));
  // Damping: tau = -kd qd with the default motors.damping_kd of 1 N m s/rad.
  EXPECT_LT(state->tau.cwiseAbs().maxCoeff(),
            1.5 * state->v.tail<kNumJoints>().cwiseAbs().maxCoeff() + 1e-6);
  stop(sim);
}

TEST(SimSystemLockstep, ResetAndPauseBySignal) {
  ChildProcess sim(MATO_SIM_EXECUTABLE, sim_args());
  dds::Participant participant;
  LockstepClient client(participant);
  ASSERT_TRUE(client.connect(20 * kSecond));
  ASSERT_EQ(arm_sim(participant), "");
  std::optional<dds::RobotStateData> spawn = client.next_state(10 * kSecond);
  ASSERT_TRUE(spawn);
  std::optional<dds::RobotStateData> state = spawn;
  for (int k = 0; k < 20; ++k) {
    client.send(hold_command(*state, standing_joints(), 80.0, 2.0, k));
    ASSERT_TRUE(state = client.next_state(10 * kSecond));
  }
  EXPECT_FALSE(bit_identical(*state, *spawn));

  sim.send_signal(SIGUSR1);  // reset: the spawn state is published again
  ASSERT_TRUE(state = client.next_state(10 * kSecond));
  EXPECT_TRUE(bit_identical(*state, *spawn)) << "reset must return to the spawn state";

  sim.send_signal(SIGUSR2);  // pause: commands are taken but time does not move
  Nanoseconds settle = monotonic_ns() + kSecond / 5;
  while (monotonic_ns() < settle) client.next_state(settle - monotonic_ns());
  client.send(hold_command(*state, standing_joints(), 80.0, 2.0, 0));
  EXPECT_FALSE(client.next_state(kSecond / 2).has_value()) << "paused, yet a new state came";
  sim.send_signal(SIGUSR2);  // resume
  settle = monotonic_ns() + kSecond / 5;
  while (monotonic_ns() < settle) client.next_state(settle - monotonic_ns());
  client.send(hold_command(*state, standing_joints(), 80.0, 2.0, 0));
  ASSERT_TRUE(state = client.next_state(10 * kSecond));

  const auto summary = stop(sim);
  EXPECT_EQ(summary.at("received"), "22");
  EXPECT_EQ(summary.at("steps"), std::to_string(21 * kStepsPerCommand))
      << "the paused command did not step";
}

TEST(SimSystemRealTime, RunsForItsDurationAndStreamsStates) {
  // Real time, no controller: the spawn pose is held, states stream at 1 kHz (best effort),
  // the run ends by itself after 0.5 s of sim time. (Real-time factor and overruns are in
  // the summary; they depend on the machine's load and are not asserted.)
  ChildProcess sim(MATO_SIM_EXECUTABLE, {"--motion", kMotion, "--clock", "realtime", "--duration",
                                         "0.5", "--log-level", "warn"});
  dds::Participant participant;
  dds::Reader<mato_msg_RobotState> states(participant, dds::topics::robot_state);
  ASSERT_TRUE(states.wait_for_writers(1, 20 * kSecond));
  std::size_t received = 0;
  const Nanoseconds deadline = monotonic_ns() + 10 * kSecond;
  std::optional<std::string> line;
  while (monotonic_ns() < deadline && !line) {
    states.wait_for_data(10'000'000);
    received += states.take_valid(64).size();
    line = sim.read_line(1'000'000);
  }
  ASSERT_TRUE(line) << "no summary";
  const auto summary = summary_of(*line);
  std::printf("real time 0.5 s: %s\n", line->c_str());
  EXPECT_EQ(summary.at("steps"), "500");
  EXPECT_GT(received, 50u);
  EXPECT_EQ(summary.at("rejected"), "0");
  EXPECT_EQ(sim.wait_exit(10 * kSecond), 0);
}

TEST(SimSystemLockstep, UnbuildableRobotIsExitTwo) {
  ChildProcess sim(MATO_SIM_EXECUTABLE,
                   sim_args({"--robot", kDeploy + "/robots/no_such_robot.yaml"}));
  EXPECT_EQ(sim.wait_exit(20 * kSecond), 2);
}

}  // namespace
}  // namespace mato::test
