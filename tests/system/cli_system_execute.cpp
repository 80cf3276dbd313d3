// `mato execute --plan FILE` as a user runs it, against real mato-sim and mato-mpc on the
// lock-step clock (this test's DDS domain): a plan file from `mato plan --local --out` is
// judged by mato check, published and flown to its end, and recorded for `mato report` with the
// plan copied beside the record; a plan that fails a check is refused (exit 1, the failing checks
// named) unless --force; a plan mato-mpc rejects (made for another robot) ends the wait at once
// with the controller's reason. `mato report` shows the recorded flight in its HTML table.
#include <csignal>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gmock/gmock.h>
#include <cstdio>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "cli_runner.hpp"
#include "system_test_env.hpp"

namespace mato::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kDeploy = MATO_DEPLOY_DIR;
const std::string kRobots = kDeploy + "/robots";

// A 0.6 s stand on all four feet for `robot` (feet at (+-x, +-y), base at height z).
std::string stand_motion(const std::string& robot, double x, double y, double z) {
  std::ostringstream text;
  text << "name: cli_stand_" << robot << "\nrobot: " << robot << "\nduration: 0.6\ncontacts:\n";
  for (const char* leg : {"FR", "FL", "HR", "HL"}) text << "  " << leg << ": [[0.0, 0.6]]\n";
  for (const char* end : {"initial", "final"}) {
    text << end << ":\n  position: [0.0, 0.0, " << z << "]\n  rpy: [0.0, 0.0, 0.0]\n";
    if (std::string(end) == "initial")
      text << "  feet:\n    FR: [" << x << ", " << -y << ", 0.0]\n    FL: [" << x << ", " << y
           << ", 0.0]\n"
           << "    HR: [" << -x << ", " << -y << ", 0.0]\n    HL: [" << -x << ", " << y
           << ", 0.0]\n";
  }
  return write_temp_file("cli_stand_" + robot, text.str(), ".yaml");
}

// `mato plan --local` of the motion into a plan file; its path.
std::string plan_file(const std::string& motion) {
  const std::string out = write_temp_file("cli_execute_plan", "", ".json");
  const CliResult r = run_mato("plan --motion " + motion + " --robots " + kRobots +
                               " --local --hierarchical --quiet --out " + out);
  EXPECT_EQ(r.status, 0) << r.err;
  return out;
}

std::string mpc_config() {
  const std::string path = std::string(MATO_BINARY_DIR) + "/cli_system_execute.yaml";
  std::ofstream(path)
      << "robot: " << kRobots << "/mini_cheetah.yaml\n"
      << "loop: {rate_hz: 500, clock: lockstep, fifo_priority: 0, lock_memory: false}\n"
      << "start_checks: {health: sim}\n";
  return path;
}

TEST(CliSystemExecute, ArgumentsAndAFailingPlanAreRefusedBeforeAnythingFlies) {
  const std::string motion = stand_motion("mini_cheetah", 0.19, 0.115, 0.29);
  const std::string good = plan_file(motion);
  nlohmann::json j = nlohmann::json::parse(std::ifstream(good));
  for (auto& knot : j["tau"])
    for (auto& tau : knot) tau = 3.0 * tau.get<double>();  // the joints' dynamics no longer hold
  const std::string bad = write_temp_file("cli_execute_bad", j.dump(), ".json");

  const std::string spec = " --motion " + motion + " --robots " + kRobots;
  CliResult r = run_mato("execute --plan " + bad + spec + " --timeout 2");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_THAT(
      r.err,
      HasSubstr(
          "fails 3 check(s): dynamics_joints, joint_effort, torque_speed; not flown (--force"));
  EXPECT_THAT(r.err, Not(HasSubstr("published")));
  r = run_mato("execute");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("execute needs --plan-id N or --plan FILE"));
  r = run_mato("execute --plan /no/such/plan.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("plan file '/no/such/plan.json' does not exist"));
  EXPECT_EQ(run_mato("execute --plan " + good + " --abort").status, 2);  // --abort takes --plan-id
}

TEST(CliSystemExecute, APlanFileFliesToItsEndAndIsRecorded) {
  const std::string motion = stand_motion("mini_cheetah", 0.19, 0.115, 0.29);
  const std::string good = plan_file(motion);
  const std::string a1_motion = stand_motion("a1", 0.18, 0.13, 0.30);
  const std::string a1 = plan_file(a1_motion);
  const fs::path store = fs::path(MATO_BINARY_DIR) / "cli_system_execute_store";
  const fs::path record = store / "flights" / "stand";
  fs::remove_all(store);
  fs::create_directories(record);
  ChildProcess sim(MATO_SIM_EXECUTABLE,
                   {"--motion", motion, "--robots-dir", kRobots, "--clock", "lockstep", "--spawn",
                    "standing", "--log", (record / "sim.csv").string(), "--log-level", "warn"});
  // mato-sim starts disarmed: the operator arms it (lock-step: nothing steps before mato-mpc).
  const CliResult armed = run_mato("arm --timeout 30");
  ASSERT_EQ(armed.status, 0) << armed.out << armed.err;
  ChildProcess mpc(MATO_MPC_EXECUTABLE, {"--config", mpc_config(), "--log-level", "warn"});

  CliResult r = run_mato("execute --plan " + good + " --motion " + motion + " --robots " + kRobots +
                         " --timeout 30 --record " + record.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("verdict: PASS"));
  // The start and end are the sim times of the states that the first tracking command and the
  // first command after it answer, matched by their writers' stamps whatever batches the two
  // topics arrive in: in lock-step the plan's 0.6 s to one 2 ms control period. (Matched by
  // batch, as before, it read 0.598 and 0.622 s in CI runs under load.)
  std::smatch tracked;
  ASSERT_TRUE(std::regex_search(
      r.out, tracked,
      std::regex("plan [0-9]+: started at sim time [0-9.]+ s, tracked for ([0-9.]+) s")))
      << r.out;
  std::printf("%s\n", tracked[0].str().c_str());
  EXPECT_NEAR(std::stod(tracked[1].str()), 0.6, 0.0025) << r.out;
  const nlohmann::json flight = nlohmann::json::parse(std::ifstream(record / "flight.json"));
  EXPECT_EQ(flight["motion"], "cli_stand_mini_cheetah");
  EXPECT_EQ(flight["robot"], "mini_cheetah");
  EXPECT_EQ(flight["plan"], "plan.json");
  EXPECT_TRUE(fs::exists(record / "plan.json"));

  // mato-mpc drives a Mini Cheetah: an A1 plan passes its checks and is rejected at once.
  const Nanoseconds before = monotonic_ns();
  r = run_mato("execute --plan " + a1 + " --motion " + a1_motion + " --robots " + kRobots +
               " --timeout 30");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("mato-mpc rejected plan"));
  EXPECT_THAT(r.err, HasSubstr("was made for robot 'a1', this controller drives 'mini_cheetah'"));
  EXPECT_LT(monotonic_ns() - before, 10 * kSecond);  // not the 30 s timeout

  mpc.send_signal(SIGINT);
  EXPECT_EQ(mpc.wait_exit(10 * kSecond), 0);
  sim.send_signal(SIGINT);
  EXPECT_EQ(sim.wait_exit(10 * kSecond), 0);

  // The record and the sim's log make a flight of the report, shown as an HTML table.
  r = run_mato("report --store " + store.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("FLIGHT motion=cli_stand_mini_cheetah controller=centroidal_mpc"));
  std::ifstream page(store / "report" / "index.html");
  const std::string html((std::istreambuf_iterator<char>(page)), {});
  EXPECT_THAT(html, HasSubstr("<td style=\"text-align:left\">cli_stand_mini_cheetah</td>"));
  EXPECT_THAT(html, Not(HasSubstr("<pre>")));
}

}  // namespace
}  // namespace mato::test
