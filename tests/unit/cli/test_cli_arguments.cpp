// The command-line conventions of every mato binary (services/common/command_line.hpp), run as
// a user runs them: each argument error exits 2 with one line naming the offending token
// (a misspelt option as unknown, not as the required one it hides; an unknown subcommand by
// name; a bad value with the value), and `--version` prints the project version and the commit.
#include <algorithm>
#include <fstream>
#include <regex>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cli_runner.hpp"

namespace mato::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// One line on stderr, exit 2, nothing on stdout.
void expect_refused(const CliResult& r, const std::string& says) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(says));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(CliArguments, AnUnknownOptionIsNamedEvenWhenARequiredOneIsMissing) {
  const CliResult r = run_mato("plan --motoin twisting_jump");
  expect_refused(r, "mato plan: unknown option '--motoin'");
  EXPECT_THAT(r.err, Not(HasSubstr("--motion is required")));
  expect_refused(run_mato("--frob"), "mato: unknown option '--frob'");
  expect_refused(run_mato("check a.json b.json"), "mato check: unexpected argument 'b.json'");
}

TEST(CliArguments, AnUnknownSubcommandIsNamed) {
  expect_refused(
      run_mato("plann --motion x"),
      "mato: unknown subcommand 'plann' (one of: model, plan, report, view, execute, check, campaign, estop, arm, status)");
  expect_refused(run_mato(""), "mato: a subcommand is required (one of: model, plan");
}

TEST(CliArguments, BadValuesExitTwoNamingTheValue) {
  expect_refused(run_mato("plan --motion x --iterations 0"),
                 "--iterations: '0' is not a whole number from 1 to 64");
  expect_refused(run_mato("plan --motion x --timeout -1"),
                 "--timeout: '-1' is not a number from 0.001 to 86400 (s)");
  expect_refused(run_mato("execute --plan-id 7 --timeout abc"),
                 "--timeout: 'abc' is not a number from 0.001 to 86400 (s)");
  // CLI11 alone took "-3" as 2^64 - 3 and waited a minute for that plan.
  expect_refused(run_mato("execute --plan-id -3"), "--plan-id: '-3' is not a whole number");
  expect_refused(run_mato("plan --motion x --plan-id 0x10"),
                 "--plan-id: '0x10' is not a whole number");
  expect_refused(run_mato("--log-level loud plan --motion x"), "loud");
}

TEST(CliArguments, WaitsShowTheirDefaultsInHelp) {
  const CliResult plan = run_mato("plan --help");
  EXPECT_EQ(plan.status, 0);
  EXPECT_THAT(plan.out, ::testing::ContainsRegex("--timeout[^\n]*=900"));
  const CliResult execute = run_mato("execute --help");
  EXPECT_EQ(execute.status, 0);
  EXPECT_THAT(execute.out, ::testing::ContainsRegex("--timeout[^\n]*=60"));
  EXPECT_THAT(plan.out, ::testing::ContainsRegex("--worker-wait[^\n]*=10"));
  for (const char* sub : {"control", "status"}) {  // mato-sim's operator tools wait too
    const CliResult sim = run_executable(MATO_SIM_EXE, std::string(sub) + " --help");
    EXPECT_EQ(sim.status, 0) << sub;
    EXPECT_THAT(sim.out, ::testing::ContainsRegex("--timeout[^\n]*=10")) << sub;
  }
}

TEST(CliArguments, EveryBinaryPrintsItsVersionAndRefusesBadArguments) {
  const std::regex version(
      R"(^(\S+) \d+\.\d+\.\d+ \(commit ([0-9a-f]{12}(-dirty)?|unknown), \w+\)\n$)");
  for (const std::string exe :
       {MATO_CLI_EXE, MATO_CEN_EXE, MATO_WBD_EXE, MATO_MPC_EXE, MATO_SIM_EXE, MATO_GATEWAY_EXE}) {
    const std::string name = exe.substr(exe.find_last_of('/') + 1);
    const CliResult r = run_executable(exe, "--version");
    EXPECT_EQ(r.status, 0) << name << ": " << r.err;
    std::smatch match;
    ASSERT_TRUE(std::regex_match(r.out, match, version)) << name << ": " << r.out;
    EXPECT_EQ(match[1], name);
    EXPECT_THAT(r.out, HasSubstr(MATO_PROJECT_VERSION));
    expect_refused(run_executable(exe, "--bogus"), name + ": unknown option '--bogus'");
  }
  // A value CLI11 cannot convert exited 105 from a service before.
  expect_refused(run_executable(MATO_MPC_EXE, "--rate-hz fast"),
                 "mato-mpc: --rate-hz: 'fast' is not a number from 1 to 10000 (Hz)");
  expect_refused(run_executable(MATO_GATEWAY_EXE, "--fifo-priority 200"),
                 "--fifo-priority: '200' is not a whole number from 0 to 99");
}

// A service given an option outside its range exits 2 at once naming it; before, each of these
// started (on a private domain here, and `timeout` ends it: exit 124 instead of 2).
CliResult run_service(const std::string& exe, const std::string& arguments) {
  return run_executable("timeout", "10 env MATO_DOMAIN_ID=95 " + exe + " " + arguments);
}

TEST(CliArguments, EveryNumericOptionHasARangeNamedWhenRefused) {
  // 5000 threads were started; NaN and 1e12 s waits were taken; 1e300 m/s^2 aborted mato-sim in
  // ODE.
  expect_refused(run_service(MATO_WBD_EXE, "--threads 5000"),
                 "mato-wbd: --threads: '5000' is not a whole number from 1 to 64");
  expect_refused(run_service(MATO_WBD_EXE, "--threads 0"),
                 "--threads: '0' is not a whole number from 1 to 64");
  expect_refused(run_service(MATO_CEN_EXE, "--robots . --worker-timeout nan"),
                 "mato-cen: --worker-timeout: 'nan' is not a number from 0.05 to 600 (s)");
  expect_refused(run_service(MATO_CEN_EXE, "--robots . --worker-wait 1e12"),
                 "--worker-wait: '1e12' is not a number from 0 to 86400 (s)");
  expect_refused(run_service(MATO_CEN_EXE, "--robots . --planner-timeout 0.1"),
                 "--planner-timeout: '0.1' is not a number from 0.3 to 600 (s)");
  expect_refused(run_service(MATO_SIM_EXE, "--motion x.yaml --steps-per-command 1000000"),
                 "--steps-per-command: '1000000' is not a whole number from 1 to 1000");
  expect_refused(run_service(MATO_SIM_EXE, "--motion x.yaml --duration 1e300"),
                 "--duration: '1e300' is not a number from 0 to 1e+06 (s)");
  expect_refused(run_service(MATO_SIM_EXE, "--motion x.yaml --command-timeout nan"),
                 "--command-timeout: 'nan' is not a number from 0.001 to 10 (s)");
  expect_refused(run_service(MATO_SIM_EXE, "control gravity --gravity 0 0 -1e300"),
                 "mato-sim control: --gravity: '-1e300' is not a number from -100 to 100 (m/s^2)");
  expect_refused(run_service(MATO_SIM_EXE, "control step --steps 4294967296"),
                 "--steps: '4294967296' is not a whole number from 1 to 100000");
  expect_refused(run_service(MATO_SIM_EXE, "status --timeout 1e12"),
                 "--timeout: '1e12' is not a number from 0.001 to 86400 (s)");
  expect_refused(run_service(MATO_MPC_EXE, "--fifo-priority -1"),
                 "--fifo-priority: '-1' is not a whole number from 0 to 99");
  expect_refused(run_service(MATO_MPC_EXE, "--rate-hz 1e9"),
                 "--rate-hz: '1e9' is not a number from 1 to 10000 (Hz)");
  expect_refused(run_service(MATO_GATEWAY_EXE, "--duration -5"),
                 "--duration: '-5' is not a number from 0 to 1e+06 (s)");
  expect_refused(run_mato("plan --motion x --timeout 1e12"),
                 "--timeout: '1e12' is not a number from 0.001 to 86400 (s)");
  expect_refused(run_mato("plan --motion x --timeout nan"),
                 "--timeout: 'nan' is not a number from 0.001 to 86400 (s)");
  expect_refused(run_mato("execute --plan-id 7 --timeout inf"),
                 "--timeout: 'inf' is not a number from 0.001 to 86400 (s)");
  expect_refused(run_mato("campaign --motion x --trials 1 --seed -1"),
                 "--seed: '-1' is not a whole number from 0 to 2^64 - 1");
  expect_refused(run_mato("campaign --motion x --trials 1 --tail 1e12"),
                 "--tail: '1e12' is not a number from 0.001 to 3600 (s)");
  expect_refused(run_mato("campaign --motion x --trials 100000"),
                 "--trials: '100000' is not a whole number from 1 to 10000");
  // Each worker flies on its own domain: two at once on 232 alone would share it.
  expect_refused(
      run_mato("campaign --motion x --trials 4 --workers 2 --domain-base 232"),
      "--domain-base 232 leaves 1 DDS domain(s) below 233 for 2 flights at once (--workers)");
  expect_refused(run_mato("estop engage --timeout nan"),
                 "--timeout: 'nan' is not a number from 0.001 to 86400 (s)");
  expect_refused(run_mato("arm --timeout 1e12"),
                 "--timeout: '1e12' is not a number from 0.001 to 86400 (s)");
  expect_refused(run_mato("status --wait -1"),
                 "--wait: '-1' is not a number from 0.001 to 86400 (s)");
  expect_refused(run_mato("model /dev/null --gravity 0 0 -1e300"),
                 "--gravity: '-1e300' is not a number from -100 to 100 (m/s^2)");
}

// A file named `name` in the test's temporary directory holding `text`; its path.
std::string write_temp_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// --mpc-settings is read before anything is planned or flown: a file that is not a mapping, or
// that sets what the campaign sets itself, is one line naming the file and the key.
TEST(CliArguments, CampaignMpcSettingsAreCheckedBeforeAnyFlight) {
  const std::string list = write_temp_file("mpc_settings_list.yaml", "- 1\n- 2\n");
  expect_refused(run_mato("campaign --motion twisting_jump --trials 1 --mpc-settings " + list),
                 "must be a YAML mapping of mato-mpc settings");
  const std::string clash = write_temp_file(
      "mpc_settings_clash.yaml", "estimator: {filter: {slip_gate: 3}}\nbase_state: estimated\n");
  const CliResult r =
      run_mato("campaign --motion twisting_jump --trials 1 --mpc-settings " + clash);
  expect_refused(r, "'base_state' is set by mato campaign itself");
  EXPECT_THAT(r.err, HasSubstr("mpc_settings_clash.yaml"));
  // Controller settings may go under control:, but not the controller or the supervisor.
  const std::string controller = write_temp_file("mpc_settings_controller.yaml",
                                                 "control:\n  centroidal_mpc: {horizon: 10}\n"
                                                 "  controller: joint_pd\n");
  expect_refused(
      run_mato("campaign --motion twisting_jump --trials 1 --mpc-settings " + controller),
      "control.controller is set by mato campaign itself");
  const std::string flow = write_temp_file("mpc_settings_control_list.yaml", "control: [1, 2]\n");
  expect_refused(run_mato("campaign --motion twisting_jump --trials 1 --mpc-settings " + flow),
                 "control: must be a mapping of controller settings");
  expect_refused(run_mato("campaign --motion twisting_jump --trials 1 --mpc-settings " +
                          ::testing::TempDir() + "/no_such_settings.yaml"),
                 "no_such_settings.yaml");
}

// --perturbation is read as mato-sim reads it, before anything is planned or flown: a file that
// is not a mapping, or names a knob mato-sim does not know, is one error naming the file.
TEST(CliArguments, CampaignPerturbationFileIsCheckedBeforeAnyFlight) {
  const std::string comment = write_temp_file("perturbation_comment.yaml", "# nothing\n");
  const CliResult r =
      run_mato("campaign --motion twisting_jump --trials 1 --perturbation " + comment);
  expect_refused(r, "perturbation_comment.yaml");
  EXPECT_THAT(r.err, HasSubstr("mapping"));
  const std::string unknown = write_temp_file("perturbation_unknown.yaml", "total_mas: 0.1\n");
  const CliResult u =
      run_mato("campaign --motion twisting_jump --trials 1 --perturbation " + unknown);
  expect_refused(u, "perturbation_unknown.yaml");
  EXPECT_THAT(u.err, HasSubstr("total_mas"));
}

}  // namespace
}  // namespace mato::test
