// mato-sim's arming and its persisted e-stop latch, the gateway's contract (docs/safety.md), in
// lock-step so that each tick's torques are exact: the simulator starts disarmed and applies no
// controller command until `mato arm`; a restart comes up disarmed again, holding the robot
// still under a command stream; an e-stop engaged before a restart is still latched after it,
// refuses arms, and is released by name (`mato estop release`), after which the simulator stays
// disarmed until armed again.
#include <gtest/gtest.h>

#include <unistd.h>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim_arming.hpp"
#include "sim_lockstep_client.hpp"
#include "sim_test_support.hpp"

namespace mato::test {
namespace {

std::vector<std::string> sim_args(const std::filesystem::path& estop_file) {
  return {"--motion",    kSimMotion, "--clock",  "lockstep",     "--steps-per-command",
          "2",           "--spawn",  "standing", "--estop-file", estop_file.string(),
          "--log-level", "warn"};
}

// A fresh directory for one test's e-stop latch (shared by its simulators, one after the other).
std::filesystem::path latch_file(const std::string& test) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("mato_sim_arming_" + test + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir / "mato-sim.estop";
}

// `mato ARGS...`: exit status and stdout.
std::pair<int, std::string> mato(const std::vector<std::string>& args) {
  ChildProcess cli(MATO_CLI_EXECUTABLE, args);
  std::string out;
  while (auto line = cli.read_line(40 * kSecond)) out += *line + "\n";
  return {cli.wait_exit(40 * kSecond).value_or(-1), out};
}

// A command whose torques are recognisable exactly: no gains, a known feed-forward. Applied,
// RobotState's effort equals it bit for bit; the spawn hold and damping never do.
const motion::JointVector kFeedForward = motion::JointVector::LinSpaced(0.25, 3.0);
dds::JointCommandData driving_command() {
  dds::JointCommandData c;
  c.tau_ff = kFeedForward;
  c.leg_mode.fill(LegMode::Enabled);
  return c;
}
bool applied(const dds::RobotStateData& s) { return s.tau == kFeedForward; }
// tau = -kd qd with the default motors.damping_kd of 1 N m s/rad.
bool damping(const dds::RobotStateData& s) {
  return s.tau.cwiseAbs().maxCoeff() <= 1.5 * s.v.tail<kNumJoints>().cwiseAbs().maxCoeff() + 1e-6;
}

// One simulator and the test as its controller and operator.
struct Sim {
  explicit Sim(const std::filesystem::path& estop_file)
      : process(MATO_SIM_EXECUTABLE, sim_args(estop_file)) {}
  ChildProcess process;
  dds::Participant participant;
  LockstepClient client{participant};
  SimOperator op{participant};

  bool connect() { return client.connect(20 * kSecond) && op.connect(20 * kSecond); }
  dds::RobotStateData tick() {
    client.send(driving_command());
    std::optional<dds::RobotStateData> state = client.next_state(10 * kSecond);
    if (!state) throw Error("no state from mato-sim");
    return *state;
  }
  std::optional<mato_msg_SimStatus> status() {
    return op.wait([](const mato_msg_SimStatus&) { return true; }, 10 * kSecond);
  }
};

TEST(SimSystemArming, StartsDisarmedAndARestartNeverDrivesTheRobot) {
  const std::filesystem::path latch = latch_file("restart");
  {
    Sim sim(latch);
    ASSERT_TRUE(sim.connect()) << "mato-sim did not appear";
    const std::optional<dds::RobotStateData> spawn = sim.client.next_state(10 * kSecond);
    ASSERT_TRUE(spawn);
    auto status = sim.status();
    ASSERT_TRUE(status);
    EXPECT_FALSE(status->armed) << "a simulator starts disarmed";
    for (int k = 0; k < 20; ++k)
      ASSERT_FALSE(applied(sim.tick())) << "disarmed, yet the command drove (tick " << k << ")";

    const auto [armed, text] = mato({"arm", "--timeout", "30"});
    ASSERT_EQ(armed, 0) << text;
    EXPECT_NE(text.find("mato-sim ARMED"), std::string::npos) << text;
    EXPECT_TRUE(applied(sim.tick())) << "armed: the command drives";
    stop_sim(sim.process);
  }
  // The same controller keeps commanding a restarted simulator: nothing it sends is applied,
  // and the robot stays where it spawned.
  Sim sim(latch);
  ASSERT_TRUE(sim.connect()) << "the restarted mato-sim did not appear";
  const std::optional<dds::RobotStateData> spawn = sim.client.next_state(10 * kSecond);
  ASSERT_TRUE(spawn);
  dds::RobotStateData state = *spawn;
  Vec3 settled = Vec3::Zero();
  for (int k = 0; k < 500; ++k) {  // 2 s of sim time
    state = sim.tick();
    ASSERT_FALSE(applied(state)) << "a restart drove the robot (tick " << k << ")";
    if (k == 249) settled = state.q.head<3>();
  }
  // The spawn pose's hold takes the weight (the base sags about a centimetre in the first
  // second), then the robot stands still whatever the controller sends.
  const double sag = (settled - spawn->q.head<3>()).norm();
  const double drift = (state.q.head<3>() - settled).norm();
  std::printf("held after the restart: base sagged %.4f m in 1 s, then moved %.2e m in 1 s\n", sag,
              drift);
  EXPECT_LT(sag, 0.03) << "the held robot moved";
  EXPECT_LT(drift, 1e-3) << "the held robot did not stand still";
  auto status = sim.status();
  ASSERT_TRUE(status);
  EXPECT_FALSE(status->armed);
  EXPECT_NE(std::string(dds::text_of(status->message)).find("not armed"), std::string::npos)
      << dds::text_of(status->message);
  const auto summary = stop_sim(sim.process);
  EXPECT_EQ(summary.at("accepted"), "500") << "the commands were checked and counted all the same";
}

TEST(SimSystemArming, AnEStopLatchSurvivesARestartAndArmingWaitsForItsRelease) {
  const std::filesystem::path latch = latch_file("estop");
  {
    Sim sim(latch);
    ASSERT_TRUE(sim.connect()) << "mato-sim did not appear";
    ASSERT_TRUE(sim.client.next_state(10 * kSecond));
    ASSERT_EQ(arm_sim(sim.participant), "");
    ASSERT_TRUE(applied(sim.tick()));
    const auto [engaged, text] =
        mato({"estop", "engage", "--source", "operator", "--reason", "sim_system_arming"});
    ASSERT_EQ(engaged, 0) << text;  // its writer is gone once it exits: the latch stays
    ASSERT_TRUE(sim.op.wait([](const mato_msg_SimStatus& s) { return s.estopped; }, 10 * kSecond));
    EXPECT_TRUE(damping(sim.tick())) << "e-stop: damping";
    stop_sim(sim.process);
  }
  std::ifstream file(latch);
  std::stringstream contents;
  contents << file.rdbuf();
  EXPECT_NE(contents.str().find("operator"), std::string::npos) << "persisted: " << contents.str();

  Sim sim(latch);
  ASSERT_TRUE(sim.connect()) << "the restarted mato-sim did not appear";
  ASSERT_TRUE(sim.client.next_state(10 * kSecond));
  auto status = sim.status();
  ASSERT_TRUE(status);
  EXPECT_TRUE(status->estopped) << "the latch survived the restart";
  EXPECT_NE(std::string(dds::text_of(status->message)).find("operator"), std::string::npos)
      << dds::text_of(status->message);
  for (int k = 0; k < 20; ++k) ASSERT_TRUE(damping(sim.tick())) << "restored e-stop, tick " << k;

  const auto [refused, refused_text] = mato({"arm", "--timeout", "10"});
  EXPECT_EQ(refused, 1) << "armed while e-stopped: " << refused_text;
  status =
      sim.op.wait([](const mato_msg_SimStatus& s) { return s.arm_refusals > 0; }, 10 * kSecond);
  ASSERT_TRUE(status) << "the refusal is not in SimStatus";
  EXPECT_FALSE(status->armed);

  const auto [released, release_text] = mato({"estop", "release", "--source", "operator"});
  ASSERT_EQ(released, 0) << release_text;
  status = sim.op.wait([](const mato_msg_SimStatus& s) { return !s.estopped; }, 10 * kSecond);
  ASSERT_TRUE(status) << "the release by name did not release the restored latch";
  EXPECT_FALSE(status->armed);
  for (int k = 0; k < 20; ++k)
    ASSERT_TRUE(damping(sim.tick())) << "released but not armed, tick " << k;

  const auto [armed, arm_text] = mato({"arm", "--timeout", "30"});
  ASSERT_EQ(armed, 0) << arm_text;
  EXPECT_TRUE(applied(sim.tick())) << "armed after the release: the command drives";
  const auto summary = stop_sim(sim.process);
  EXPECT_EQ(summary.at("estops"), "1") << "the restored latch counts as this run's engagement";
}

}  // namespace
}  // namespace mato::test
