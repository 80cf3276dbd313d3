// `mato check` as a user runs it: a hand-written free-fall plan (every body falls at g from
// rest, zero torques and forces: physically exact) passes with status 0; the same plan with a
// knee torque above its effort fails with status 1 and names the check; a missing plan file, a
// plan whose motion spec cannot be found and missing arguments give status 2 and one clear
// error. A plan file with an extra "check" object (as `mato plan --out` writes) still loads.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace mato::test {
namespace {

using ::testing::HasSubstr;

const std::string kDeploy = MATO_DEPLOY_DIR;

// A motion with no contact, on no terrain, under standard gravity, 0.2 s at 0.01 s.
std::string fall_motion() {
  return write_temp_file("cli_fall",
                         "name: cli_fall\nrobot: mini_cheetah\nduration: 0.2\n"
                         "contacts:\n  FR: []\n  FL: []\n  HR: []\n  HL: []\n"
                         "initial:\n  position: [0.0, 0.0, 1.0]\n  rpy: [0.0, 0.0, 0.0]\n"
                         "final:\n  rpy: [0.0, 0.0, 0.0]\n"
                         "terrain:\n  ground: false\n"
                         "options:\n  time_step: 0.01\n",
                         ".yaml");
}

// Semi-implicit Euler of a free fall: v_{k+1} = v_k + dt g, z_{k+1} = z_k + dt v_{k+1}.
nlohmann::json fall_plan(double knee_torque = 0.0) {
  const int n = 21;
  const double dt = 0.01;
  nlohmann::json j = {{"format", "mato.trajectory"},
                      {"version", 1},
                      {"robot", "mini_cheetah"},
                      {"motion", "cli_fall"}};
  const std::vector<double> joints = {0.0, -0.799379, 1.675709};
  double z = 1.0, vz = 0.0;
  for (int k = 0; k < n; ++k) {
    std::vector<double> q = {0.0, 0.0, z, 0.0, 0.0, 0.0, 1.0};
    for (int leg = 0; leg < 4; ++leg) q.insert(q.end(), joints.begin(), joints.end());
    std::vector<double> v(18, 0.0);
    v[2] = vz;
    std::vector<double> tau(12, 0.0);
    if (k == 5) tau[2] = knee_torque;
    const nlohmann::json zero3 = {
        {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
    j["time"].push_back(dt * k);
    j["q"].push_back(q);
    j["v"].push_back(v);
    j["tau"].push_back(tau);
    j["forces"].push_back(zero3);
    j["h"].push_back(std::vector<double>(6, 0.0));  // the planner's claims: not read by the checker
    j["com"].push_back(std::vector<double>(3, 0.0));
    j["feet"].push_back(zero3);
    j["contacts"].push_back({false, false, false, false});
    vz += dt * -9.81;
    z += dt * vz;
  }
  return j;
}

std::string check_args(const std::string& plan, const std::string& motion) {
  return "check " + plan + " --motion " + motion + " --robots " + kDeploy + "/robots";
}

TEST(CliCheck, FreeFallPassesWithStatusZero) {
  const std::string plan = write_temp_file("cli_fall_plan", fall_plan().dump(), ".json");
  const CliResult r = run_mato(check_args(plan, fall_motion()));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("verdict: PASS"));
  EXPECT_THAT(r.out, HasSubstr("momentum"));
}

TEST(CliCheck, TorqueAboveEffortFailsWithStatusOneAndJson) {
  nlohmann::json j = fall_plan(30.0);
  j["check"] = {{"verdict", "pass"}};  // a stale "check" object from `mato plan` is ignored
  const std::string plan = write_temp_file("cli_fall_torque", j.dump(), ".json");
  CliResult r = run_mato(check_args(plan, fall_motion()));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("joint_effort"));
  EXPECT_THAT(r.out, HasSubstr("FR_knee"));
  EXPECT_THAT(r.out, HasSubstr("verdict: FAIL"));
  r = run_mato(check_args(plan, fall_motion()) + " --json");
  EXPECT_EQ(r.status, 1) << r.err;
  const nlohmann::json report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report["verdict"], "fail");
  EXPECT_EQ(report["checks"]["joint_effort"]["verdict"], "fail");
  EXPECT_EQ(report["checks"]["joint_effort"]["worst"], 30.0);
  EXPECT_EQ(report["checks"]["joint_effort"]["bound"], 26.0);
  EXPECT_EQ(report["checks"]["joint_effort"]["where"], "FR_knee");
  EXPECT_EQ(report["checks"]["joint_effort"]["knot"], 5);
  EXPECT_EQ(report["checks"]["swing_clearance"]["verdict"], "n/a");  // no terrain
}

TEST(CliCheck, MissingPlanFileIsStatusTwoWithItsName) {
  const CliResult r = run_mato("check /no/such/plan.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("plan file '/no/such/plan.json' does not exist"));
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(CliCheck, UnknownMotionAndBadArgumentsAreStatusTwo) {
  // The plan's motion name is looked up in deploy/motions when --motion is absent.
  const std::string plan = write_temp_file("cli_fall_named", fall_plan().dump(), ".json");
  CliResult r = run_mato("check " + plan);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown motion 'cli_fall' (known: "));
  r = run_mato("check");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("plan"));
  r = run_mato("check " + plan + " --no-such-option");
  EXPECT_EQ(r.status, 2);
  const std::string broken =
      write_temp_file("cli_broken", "{\"format\": \"mato.trajectory\"", ".json");
  r = run_mato(check_args(broken, fall_motion()));
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr(broken));
}

}  // namespace
}  // namespace mato::test
