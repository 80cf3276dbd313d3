// mato-sim's operator interface over DDS, in lock-step so that every number is exact: sim time
// in RobotState, SIM_STEP while running and paused, pause, reset with a spawn choice, gravity
// changed at run time, a refused request, ground-truth foot forces carrying the weight, and the
// latched e-stop (released is not cleared; after the clear, damping until an arm and a fresh
// command).
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <utility>

#include "mato/model/center_of_mass.hpp"
#include "sim_arming.hpp"
#include "sim_lockstep_client.hpp"
#include "sim_test_support.hpp"

namespace mato::test {
namespace {

constexpr int kStepsPerCommand = 2;
constexpr Nanoseconds kStepNs = 1'000'000;  // the default 1 kHz physics

std::vector<std::string> lockstep_args() {
  return {"--motion",
          kSimMotion,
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
}

struct Fixture {
  ChildProcess sim{MATO_SIM_EXECUTABLE, lockstep_args()};
  dds::Participant participant;
  LockstepClient client{participant};
  SimOperator op{participant};

  dds::RobotStateData next() {
    std::optional<dds::RobotStateData> state = client.next_state(10 * kSecond);
    if (!state) throw Error("no state from mato-sim");
    return *state;
  }
  dds::RobotStateData tick(const dds::RobotStateData& state, int k) {
    client.send(hold_command(state, sim_standing_joints(), 80.0, 2.0, k));
    return next();
  }
};

TEST(SimSystemControl, StepPauseResetGravityOverDds) {
  Fixture f;
  ASSERT_TRUE(f.client.connect(20 * kSecond)) << "mato-sim did not appear";
  ASSERT_TRUE(f.op.connect(20 * kSecond));
  ASSERT_EQ(arm_sim(f.participant), "");
  dds::RobotStateData state = f.next();
  const dds::RobotStateData air_spawn = state;
  EXPECT_EQ(state.sim_time, 0);
  EXPECT_EQ(state.foot_force_source, dds::ForceSource::GroundTruth);
  EXPECT_EQ(state.foot_force, motion::LegVectors::Zero()) << "spawned in the air";

  for (int k = 0; k < 10; ++k) state = f.tick(state, k);
  EXPECT_EQ(state.sim_time, 10 * kStepsPerCommand * kStepNs)
      << "sim time = ticks x steps x h, exactly";

  // Lock-step, running: SIM_STEP advances now, with the command in force, and publishes.
  std::uint64_t seq = f.op.send(mato_msg_SIM_STEP, 5);
  state = f.next();
  EXPECT_EQ(state.sim_time, 25 * kStepNs);
  auto status = f.op.answer(seq);
  ASSERT_TRUE(status) << "no SimStatus answering the step";
  EXPECT_TRUE(status->last_control_ok);
  EXPECT_EQ(status->last_control_request, mato_msg_SIM_STEP);
  EXPECT_EQ(status->steps, 25u);
  EXPECT_EQ(status->sim_time_ns, 25 * kStepNs);
  EXPECT_EQ(status->clock, mato_msg_SIM_CLOCK_LOCKSTEP);
  EXPECT_EQ(status->commands_accepted, 10u);
  EXPECT_EQ(status->drives, mato_msg_SIM_DRIVES_COMMAND);

  // Paused: a command is taken and does not tick; a step still steps.
  ASSERT_TRUE(f.op.answer(f.op.send(mato_msg_SIM_PAUSE)).value().paused);
  f.client.send(hold_command(state, sim_standing_joints(), 80.0, 2.0, 0));
  EXPECT_FALSE(f.client.next_state(kSecond / 2).has_value()) << "paused, yet a command ticked";
  f.op.send(mato_msg_SIM_STEP, 3);
  state = f.next();
  EXPECT_EQ(state.sim_time, 28 * kStepNs);
  ASSERT_FALSE(f.op.answer(f.op.send(mato_msg_SIM_RESUME)).value().paused);

  // A request beyond the per-request limit is refused, and says so.
  status = f.op.answer(f.op.send(mato_msg_SIM_STEP, 1'000'000));
  ASSERT_TRUE(status);
  EXPECT_FALSE(status->last_control_ok);
  EXPECT_NE(std::string(dds::text_of(status->message)).find("at most"), std::string::npos)
      << dds::text_of(status->message);

  // A malformed request (a step of no steps) is answered too, naming the field.
  status = f.op.answer(f.op.send(mato_msg_SIM_STEP, 0));
  ASSERT_TRUE(status);
  EXPECT_FALSE(status->last_control_ok);
  EXPECT_NE(std::string(dds::text_of(status->message)).find("SimControl.steps"), std::string::npos)
      << dds::text_of(status->message);

  // A gravity ODE cannot take (it aborted mato-sim with SIGABRT) is refused, naming the range.
  status = f.op.answer(f.op.send(mato_msg_SIM_SET_GRAVITY, 0, mato_msg_SIM_SPAWN_CONFIGURED, 0.0,
                                 Vec3(0, 0, -1e300)));
  ASSERT_TRUE(status) << "no answer: mato-sim died?";
  EXPECT_FALSE(status->last_control_ok);
  EXPECT_NE(std::string(dds::text_of(status->message)).find("at most 100 m/s^2"), std::string::npos)
      << dds::text_of(status->message);
  EXPECT_GT(status->gravity[2], -20.0) << "gravity unchanged";

  // Reset standing: time 0, the base exactly drop_height below the air spawn.
  f.op.send(mato_msg_SIM_RESET, 0, mato_msg_SIM_SPAWN_STANDING);
  state = f.next();
  EXPECT_EQ(state.sim_time, 0);
  EXPECT_NEAR(air_spawn.q[2] - state.q[2], 0.1, 1e-12);
  EXPECT_EQ(state.q.tail<kNumJoints>(), air_spawn.q.tail<kNumJoints>());
  // Standing still under PD: the ground-truth foot forces carry the weight.
  dds::JointCommandData still;
  still.q_des = sim_standing_joints();
  still.kp.setConstant(80.0);
  still.kd.setConstant(2.0);
  still.leg_mode.fill(LegMode::Enabled);
  for (int k = 0; k < 300; ++k) {
    f.client.send(still);
    state = f.next();
  }
  const double weight = model::total_mass(sim_test_robot().model) * 9.81;
  EXPECT_NEAR(state.foot_force.row(2).sum(), weight, 0.05 * weight)
      << "vertical foot forces vs m g";
  for (bool contact : state.foot_contact) EXPECT_TRUE(contact);
  std::printf("standing: vertical foot forces %.3f N, m g %.3f N\n", state.foot_force.row(2).sum(),
              weight);

  // Zero gravity from now on; reset in the air and step paused: the held robot floats in place
  // (with gravity it would fall g t^2 / 2 = 49 mm in 0.1 s).
  status = f.op.answer(
      f.op.send(mato_msg_SIM_SET_GRAVITY, 0, mato_msg_SIM_SPAWN_CONFIGURED, 0.0, Vec3::Zero()));
  ASSERT_TRUE(status);
  EXPECT_EQ(status->gravity[2], 0.0);
  f.op.send(mato_msg_SIM_RESET, 0, mato_msg_SIM_SPAWN_AIR, 0.2);
  const dds::RobotStateData floating = f.next();
  EXPECT_NEAR(floating.q[2] - air_spawn.q[2], 0.1, 1e-12) << "drop height 0.2 instead of 0.1";
  f.op.send(mato_msg_SIM_PAUSE);
  f.op.send(mato_msg_SIM_STEP, 100);
  state = f.next();
  EXPECT_EQ(state.sim_time, 100 * kStepNs);
  EXPECT_NEAR(state.q[2], floating.q[2], 1e-9) << "zero gravity: no fall";
  EXPECT_NEAR(state.imu.linear_acceleration.norm(), 0.0, 1e-6) << "weightless: no specific force";

  const auto summary = stop_sim(f.sim);
  EXPECT_EQ(summary.at("resets"), "2");
  EXPECT_EQ(summary.at("controls"), "12");  // the refused ones count
}

TEST(SimSystemControl, EstopLatchesUntilClearedAndAFreshCommand) {
  Fixture f;
  ASSERT_TRUE(f.client.connect(20 * kSecond));
  ASSERT_TRUE(f.op.connect(20 * kSecond));
  ASSERT_EQ(arm_sim(f.participant), "");
  // A command whose torques are recognisable exactly: no gains, a known feed-forward. While it
  // drives, RobotState's effort equals it bit for bit; damping (tau = -kd qd) never does.
  const motion::JointVector feed_forward = motion::JointVector::LinSpaced(0.25, 3.0);
  const auto driving_command = [&](const dds::RobotStateData&) {
    dds::JointCommandData c;
    c.tau_ff = feed_forward;
    c.leg_mode.fill(LegMode::Enabled);
    return c;
  };
  const auto damped = [&](const dds::RobotStateData& s) { return s.tau != feed_forward; };
  dds::RobotStateData state = f.next();
  f.client.send(driving_command(state));
  state = f.next();
  ASSERT_FALSE(damped(state));

  auto engaging = std::make_unique<dds::Writer<mato_msg_EStop>>(f.participant, dds::topics::estop);
  ASSERT_TRUE(engaging->wait_for_readers(1, 20 * kSecond));
  mato_msg_EStop msg{};
  dds::assign(msg.source, "sim_system_test");
  dds::assign(msg.reason, "test");
  msg.engaged = true;
  engaging->publish(msg);
  auto status = f.op.wait([](const mato_msg_SimStatus& s) { return s.estopped; }, 10 * kSecond);
  ASSERT_TRUE(status) << "no e-stop in SimStatus";
  f.client.send(driving_command(state));
  state = f.next();
  EXPECT_TRUE(damped(state)) << "e-stop: damping";

  // Another writer with the same source name says released: not the engaging writer, which is
  // still there and engaged, so the latch holds.
  {
    dds::Participant other(dds::DomainConfig::from_environment());
    dds::Writer<mato_msg_EStop> intruder(other, dds::topics::estop);
    ASSERT_TRUE(intruder.wait_for_readers(1, 20 * kSecond));
    mato_msg_EStop release = msg;
    release.engaged = false;
    dds::assign(release.reason, "not the operator");
    intruder.publish(release);
    ASSERT_TRUE(intruder.wait_for_acks(5 * kSecond));
    for (int k = 0; k < 20; ++k) {
      f.client.send(driving_command(state));
      state = f.next();
      ASSERT_TRUE(damped(state)) << "released by a writer that did not engage it (tick " << k
                                 << ")";
    }
    status = f.op.wait([](const mato_msg_SimStatus&) { return true; }, 5 * kSecond);
    ASSERT_TRUE(status);
    EXPECT_TRUE(status->estopped);
  }

  // The engaging writer goes away: released is not cleared.
  engaging.reset();
  for (int k = 0; k < 20; ++k) {
    f.client.send(driving_command(state));
    state = f.next();
    ASSERT_TRUE(damped(state)) << "the e-stop did not latch (tick " << k << ")";
  }

  // An explicit clear: the latch opens, but the drives wait for a command sent after it.
  dds::Writer<mato_msg_EStop> clearing(f.participant, dds::topics::estop);
  ASSERT_TRUE(clearing.wait_for_readers(1, 20 * kSecond));
  msg.engaged = false;
  dds::assign(msg.reason, "test clears");
  clearing.publish(msg);
  status = f.op.wait([](const mato_msg_SimStatus& s) { return !s.estopped; }, 10 * kSecond);
  ASSERT_TRUE(status) << "the clear did not arrive";
  EXPECT_EQ(status->drives, mato_msg_SIM_DRIVES_DAMPING) << "cleared, and no command since";
  EXPECT_FALSE(status->armed) << "the e-stop disarmed";
  f.client.send(driving_command(state));
  state = f.next();
  EXPECT_TRUE(damped(state)) << "cleared but not armed: still damping";
  ASSERT_EQ(arm_sim(f.participant), "");
  f.client.send(driving_command(state));
  state = f.next();
  EXPECT_FALSE(damped(state)) << "armed, a fresh command after the clear drives again";
  const auto summary = stop_sim(f.sim);
  EXPECT_EQ(summary.at("estops"), "1");
}

// `mato-sim control` / `mato-sim status` (the shell's side of the same topics) against a
// running simulator: exit 0 and the answering status when carried out, 2 for an argument out of
// range.
TEST(SimSystemControl, ShellToolAnswersWithTheSimulatorsStatus) {
  Fixture f;
  ASSERT_TRUE(f.op.connect(20 * kSecond));
  const auto run_tool = [](const std::vector<std::string>& args) {
    ChildProcess tool(MATO_SIM_EXECUTABLE, args);
    const std::optional<std::string> line = tool.read_line(20 * kSecond);
    const std::optional<int> status = tool.wait_exit(20 * kSecond);
    return std::pair<std::string, int>(line.value_or(""), status.value_or(-1));
  };
  auto [line, status] = run_tool({"control", "pause"});
  EXPECT_EQ(status, 0) << line;
  EXPECT_NE(line.find("done"), std::string::npos) << line;
  EXPECT_NE(line.find("paused=1"), std::string::npos) << line;
  std::tie(line, status) = run_tool({"control", "step", "--steps", "7"});
  EXPECT_EQ(status, 0) << line;
  EXPECT_NE(line.find("steps=7 "), std::string::npos) << line;
  // A step count outside 1..100000 is an argument error now, refused before the request is sent
  // (exit 2, the message on stderr); the simulator's own refusal of steps 0 is checked above.
  std::tie(line, status) = run_tool({"control", "step", "--steps", "0"});
  EXPECT_EQ(status, 2) << "an argument out of range: " << line;
  EXPECT_EQ(line, "");
  std::tie(line, status) = run_tool({"status"});
  EXPECT_EQ(status, 0) << line;
  EXPECT_NE(line.find("clock=lockstep"), std::string::npos) << line;
  stop_sim(f.sim);
}

}  // namespace
}  // namespace mato::test
