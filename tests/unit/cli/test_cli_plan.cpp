// `mato plan` as a user runs it, without services: --local on a cheap motion writes a JSON
// trajectory and a CSV of the same numbers and prints the JSON line (checked against
// the files and against a yaw computed here another way) with mato check's figures in the JSON
// file; an unsolvable motion exits 1 with
// the solver's reason; bad arguments exit non-zero (a batch of several motions only over DDS);
// over DDS with no mato-cen on the domain the timeout gives a clear failure, one line per
// motion for a batch.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace mato::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kDeploy = MATO_DEPLOY_DIR;

std::string stand_motion(const std::string& final_position) {
  std::string text = "name: cli_stand\nrobot: mini_cheetah\nduration: 0.2\ncontacts:\n";
  for (const char* leg : {"FR", "FL", "HR", "HL"})
    text += std::string("  ") + leg + ": [[0.0, 0.2]]\n";
  text +=
      "initial:\n  position: [0.0, 0.0, 0.29]\n  rpy: [0.0, 0.0, 0.0]\n  feet:\n"
      "    FR: [0.19, -0.115, 0.0]\n    FL: [0.19, 0.115, 0.0]\n"
      "    HR: [-0.19, -0.115, 0.0]\n    HL: [-0.19, 0.115, 0.0]\n"
      "final:\n  position: " +
      final_position + "\n  rpy: [0.0, 0.0, 0.0]\n";
  return write_temp_file("cli_stand", text, ".yaml");
}

std::string args_for(const std::string& motion) {
  return "plan --motion " + motion + " --robots " + kDeploy + "/robots";
}
// The same motion twice: a batch of two.
std::string batch_args_for(const std::string& motion) {
  return "plan --motion " + motion + " " + motion + " --robots " + kDeploy + "/robots";
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(CliPlan, LocalPlanWritesTheTrajectoryAndTheJsonLine) {
  const std::string out = write_temp_file("cli_plan", "", ".json");
  const CliResult r = run_mato(args_for(stand_motion("[0.0, 0.0, 0.30]")) +
                               " --hierarchical --local --json --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> lines = r.out_lines();
  ASSERT_EQ(lines.size(), 1u) << r.out;  // with --json stdout holds the JSON line only
  const nlohmann::json j = nlohmann::json::parse(lines[0]);
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  EXPECT_THAT(keys, ::testing::UnorderedElementsAre("status", "reason", "cen_s", "wbd_s",
                                                    "residuals", "final_yaw_deg", "iterations"));
  EXPECT_EQ(j["status"], "done");
  EXPECT_EQ(j["reason"], "");
  ASSERT_EQ(j["iterations"].size(), 1u);  // --hierarchical
  EXPECT_EQ(j["cen_s"], j["iterations"][0]["cen_s"]);
  EXPECT_EQ(j["wbd_s"], j["iterations"][0]["wbd_s"]);
  EXPECT_EQ(j["residuals"], j["iterations"][0]["residuals"]);
  for (const char* q : {"com", "ee", "am"}) EXPECT_GE(j["residuals"][q].get<double>(), 0.0) << q;
  EXPECT_THAT(r.err, HasSubstr("cli_stand"));  // the Table I row went to stderr
  EXPECT_THAT(r.err, HasSubstr("hierarchical"));
  // Every residual of the row has its unit, and one number format (0.001).
  EXPECT_THAT(r.err, HasSubstr("CoM (m)    EE (m) AM (kg m^2/s) rot (rad)   I (kg m^2)"));
  EXPECT_THAT(
      r.err,
      ::testing::ContainsRegex(
          "hierarchical +[0-9]+\\.[0-9]{2} +[0-9]+\\.[0-9]{2}( +[0-9]+\\.[0-9]{3}){5}  done"));
  // The inertia residual (CEN's inertia against I_crb(q) of the whole-body knots): measured.
  EXPECT_GT(j["residuals"]["inertia"].get<double>(), 0.0);

  std::ifstream file(out);
  const nlohmann::json trajectory = nlohmann::json::parse(file);
  EXPECT_EQ(trajectory["format"], "mato.trajectory");
  const std::size_t knots = trajectory["time"].size();
  EXPECT_EQ(knots, 21u);  // 0.2 s at 10 ms, both ends
  // mato check's figures ride along as an extra object; its table went to stderr, and
  // `mato check` reads the file back (the loader ignores the "check" object).
  ASSERT_TRUE(trajectory.contains("check"));
  EXPECT_THAT(trajectory["check"]["verdict"].get<std::string>(), ::testing::AnyOf("pass", "fail"));
  EXPECT_EQ(trajectory["check"]["knots"], 21);
  EXPECT_TRUE(trajectory["check"]["checks"].contains("dynamics_base"));
  EXPECT_THAT(r.err, HasSubstr("verdict: "));
  const CliResult checked =
      run_mato("check " + out + " --motion " + stand_motion("[0.0, 0.0, 0.30]") + " --robots " +
               kDeploy + "/robots --json");
  ASSERT_NE(checked.status, 2) << checked.err;
  EXPECT_EQ(nlohmann::json::parse(checked.out)["verdict"], trajectory["check"]["verdict"]);
  // Final yaw another way: from the last quaternion directly (small angle: no unwrapping).
  const auto& q = trajectory["q"][knots - 1];
  const double x = q[3], y = q[4], z = q[5], w = q[6];
  const double yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)) * 180.0 / M_PI;
  EXPECT_NEAR(j["final_yaw_deg"].get<double>(), yaw, 1e-9);

  std::string csv = out;
  csv.replace(csv.size() - 5, 5, ".csv");
  const auto rows = read_csv(csv);
  ASSERT_EQ(rows.size(), knots + 1);
  EXPECT_EQ(rows[0].size(), 1u + 19 + 18 + 12 + 12 + 6 + 3 + 12 + 4);
  EXPECT_EQ(rows[0][0], "t");
  EXPECT_EQ(rows[0][7], "qw");
  for (std::size_t k : {std::size_t{0}, std::size_t{7}, knots - 1}) {
    ASSERT_EQ(rows[k + 1].size(), rows[0].size());
    EXPECT_EQ(std::stod(rows[k + 1][0]), trajectory["time"][k].get<double>());
    for (int i = 0; i < 19; ++i)
      EXPECT_EQ(std::stod(rows[k + 1][1 + i]), trajectory["q"][k][i].get<double>());
    EXPECT_EQ(std::stod(rows[k + 1][1 + 19 + 18]), trajectory["tau"][k][0].get<double>());
  }
}

TEST(CliPlan, AnUnsolvableMotionExitsOneWithTheReason) {
  const CliResult r =
      run_mato(args_for(stand_motion("[1.0, 0.0, 0.29]")) + " --hierarchical --local --json");
  EXPECT_EQ(r.status, 1);
  const nlohmann::json j = nlohmann::json::parse(r.out_lines().at(0));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_THAT(j["reason"].get<std::string>(),
              HasSubstr("iteration 1: the centroidal solve ended infeasible"));
  EXPECT_TRUE(j["final_yaw_deg"].is_null());
  EXPECT_THAT(r.err,
              HasSubstr("mato plan: failed: iteration 1: the centroidal solve ended infeasible"));
  EXPECT_THAT(r.err, Not(HasSubstr("CEN (s)")));  // no Table I row of zeros
  const CliResult table =
      run_mato(args_for(stand_motion("[1.0, 0.0, 0.29]")) + " --hierarchical --local --quiet");
  EXPECT_EQ(table.status, 1);
  EXPECT_EQ(table.out, "");
  EXPECT_THAT(table.err,
              HasSubstr("mato plan: failed: iteration 1: the centroidal solve ended infeasible"));
  EXPECT_THAT(table.err, Not(HasSubstr("CEN (s)")));
}

TEST(CliPlan, BadArgumentsAreRefused) {
  const std::string motion = stand_motion("[0.0, 0.0, 0.30]");
  EXPECT_NE(run_mato(args_for(motion) + " --iterations 3 --hierarchical --local").status, 0);
  EXPECT_NE(run_mato(args_for(motion) + " --iterations 0 --local").status, 0);
  EXPECT_NE(run_mato("plan --motion /no/such/motion.yaml --local").status, 0);
  const std::string broken =
      write_temp_file("cli_broken", "name: x\nrobot: mini_cheetah\nduration: -1\n", ".yaml");
  const CliResult r = run_mato(args_for(broken) + " --local");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("cli_broken"));  // the error names the file
  // A batch (several motions or iteration counts) runs over DDS, and writes no single --out or
  // --plan-id.
  const CliResult local_batch = run_mato(batch_args_for(motion) + " --local");
  EXPECT_EQ(local_batch.status, 2);
  EXPECT_THAT(local_batch.err,
              HasSubstr("a batch (several --motion or --iterations) runs over DDS"));
  // So are several iteration counts of one motion.
  const CliResult local_counts = run_mato(args_for(motion) + " --iterations 1 2 --local");
  EXPECT_EQ(local_counts.status, 2);
  EXPECT_THAT(local_counts.err,
              HasSubstr("a batch (several --motion or --iterations) runs over DDS"));
  EXPECT_EQ(run_mato(batch_args_for(motion) + " --out /tmp/x.json").status, 2);
  EXPECT_EQ(run_mato(batch_args_for(motion) + " --plan-id 5").status, 2);
}

TEST(CliPlan, ABatchWithoutPlannerServicesFailsEachPlanClearly) {
  const std::string motion = stand_motion("[0.0, 0.0, 0.30]");
  const CliResult r = run_mato(batch_args_for(motion) + " --json --timeout 1");
  EXPECT_EQ(r.status, 1);
  ASSERT_EQ(r.out_lines().size(), 2u);  // one line per motion
  for (const std::string& line : r.out_lines()) {
    const nlohmann::json j = nlohmann::json::parse(line);
    EXPECT_EQ(j["status"], "failed");
    EXPECT_EQ(j["reason"], "no result within 1 s (--timeout); cancellation sent");
  }
  EXPECT_THAT(
      r.err,
      HasSubstr("2 plans: 0 done, 0 failed, 0 running, 0 queued, 2 not yet seen by a mato-cen"));
}

TEST(CliPlan, LocalPlansAMotionByNameAsMatoCenWould) {
  // The name resolves to deploy/motions/<name>.yaml (motion::MotionCatalog, as in mato-cen).
  const CliResult r = run_mato("plan --motion twisting_jump --local --hierarchical --quiet --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out_lines().at(0))["status"], "done");
  EXPECT_THAT(r.err, HasSubstr("twisting_jump"));
  const CliResult unknown = run_mato("plan --motion moonwalk --local");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_THAT(unknown.err, HasSubstr("unknown motion 'moonwalk' (known: "));
  EXPECT_THAT(unknown.err, HasSubstr("twisting_jump"));
}

// --store: what the user planned shows in mato report, a Table I motion among Table I's
// measured rows, any other motion in the table of other stored plans; a store that is not
// there is refused, named, before any planning.
TEST(CliPlan, StoreKeepsThePlanForTheReport) {
  namespace fs = std::filesystem;
  const fs::path store =
      fs::temp_directory_path() / ("cli_plan_store." + std::to_string(::getpid()));
  fs::remove_all(store);
  const CliResult missing = run_mato(
      "plan --motion twisting_jump --local --hierarchical --quiet --store " + store.string());
  EXPECT_EQ(missing.status, 2);
  EXPECT_THAT(missing.err, HasSubstr("report store '" + store.string() + "' is not a directory"));
  EXPECT_THAT(missing.err, Not(HasSubstr("iteration")));  // refused before planning
  EXPECT_FALSE(fs::exists(store));

  fs::create_directories(store);
  const CliResult jump =
      run_mato("plan --motion twisting_jump --local --hierarchical --store " + store.string());
  ASSERT_EQ(jump.status, 0) << jump.err;
  const std::string jump_record = (store / "plans" / "twisting_jump.hierarchical.json").string();
  EXPECT_THAT(jump.err, HasSubstr("mato plan: stored " + jump_record));
  const nlohmann::json record = nlohmann::json::parse(read_file(jump_record));
  EXPECT_EQ(record["format"], "mato.plan");
  EXPECT_EQ(record["motion"], "twisting_jump");
  EXPECT_EQ(record["variant"], "hierarchical");
  EXPECT_EQ(record["status"], "done");
  EXPECT_FALSE(record["semi_axes"].empty());  // the CEN solution's, as --compute stores them
  EXPECT_EQ(record["ellipsoid_rpy"].size(), record["semi_axes"].size());  // and its orientation
  const CliResult stand = run_mato(args_for(stand_motion("[0.0, 0.0, 0.30]")) +
                                   " --iterations 2 --local --quiet --store " + store.string());
  ASSERT_EQ(stand.status, 0) << stand.err;
  ASSERT_TRUE(fs::exists(store / "plans" / "cli_stand.alternating_x2.json"));
  // The baselines and the paper-like weights are stored under their own variants.
  const CliResult wbd_only =
      run_mato(args_for(stand_motion("[0.0, 0.0, 0.30]")) +
               " --planner wbd_only --local --quiet --store " + store.string());
  ASSERT_EQ(wbd_only.status, 0) << wbd_only.err;
  const nlohmann::json wbd_record =
      nlohmann::json::parse(read_file((store / "plans" / "cli_stand.wbd_only.json").string()));
  EXPECT_EQ(wbd_record["planner"], "wbd_only");
  EXPECT_EQ(wbd_record["iterations"].size(), 1u);
  const CliResult paper = run_mato(
      "plan --motion twisting_jump --local --hierarchical --quiet "
      "--weights paper --store " +
      store.string());
  ASSERT_EQ(paper.status, 0) << paper.err;
  ASSERT_TRUE(fs::exists(store / "plans" / "twisting_jump.paper_hierarchical.json"));
  EXPECT_EQ(run_mato(args_for(stand_motion("[0.0, 0.0, 0.30]")) + " --weights heavy").status, 2);
  EXPECT_EQ(run_mato(args_for(stand_motion("[0.0, 0.0, 0.30]")) + " --local --planner ik").status,
            2);

  const CliResult report = run_mato("report --store " + store.string() + " --deploy " + kDeploy);
  ASSERT_EQ(report.status, 0) << report.err;
  const std::string md = read_file((store / "report" / "results.md").string());
  EXPECT_THAT(
      md, ::testing::ContainsRegex(
              "\\| Twisting jump \\| hierarchical \\(1\\) \\| measured \\| [0-9]+\\.[0-9]{2} \\|"));
  EXPECT_THAT(
      md,
      HasSubstr(
          "| Twisting jump | hierarchical (1) | paper | 2.50 | 2.40 | 4.150 | 22.100 | 47.100 | - |"));
  EXPECT_THAT(md, HasSubstr("| Twisting jump | alternating (3) | measured | - |"));  // not planned
  // The paper-like weights' Table I has its measured row, not the other stored plans.
  const std::size_t paper_table = md.find("### Table I with the paper-like weights");
  ASSERT_NE(paper_table, std::string::npos);
  EXPECT_THAT(
      md.substr(paper_table),
      ::testing::ContainsRegex(
          "\\| Twisting jump \\| hierarchical \\(1\\) \\| measured \\| [0-9]+\\.[0-9]{2} \\|"));
  EXPECT_THAT(md, HasSubstr("| cli_stand | wbd_only |"));
  EXPECT_THAT(md, Not(HasSubstr("| twisting_jump | paper_hierarchical |")));
  EXPECT_THAT(md, HasSubstr("## Other stored plans"));
  EXPECT_THAT(md, HasSubstr("| inertia (kg m^2) |"));
  // The convergence stop's table says its tolerance and budget; no settled plan is stored here.
  EXPECT_THAT(md, HasSubstr("### Iterations to converge"));
  EXPECT_THAT(md, HasSubstr("at most 5 % of the larger of its last two values, at most 8"));
  EXPECT_THAT(
      md, ::testing::ContainsRegex("\\| cli_stand \\| alternating_x2 \\| [0-9]+\\.[0-9]{2} \\|"));
  const std::string html = read_file((store / "report" / "index.html").string());
  EXPECT_THAT(
      html,
      HasSubstr(
          "<tr class=\"measured\"><td>Twisting jump</td><td>hierarchical (1)</td><td>measured</td>"));
  EXPECT_THAT(html, HasSubstr(">cli_stand</td>"));
  fs::remove_all(store);
}

TEST(CliPlan, WithoutPlannerServicesTheTimeoutFailsClearly) {
  const CliResult r = run_mato(args_for(stand_motion("[0.0, 0.0, 0.30]")) + " --json --timeout 1");
  EXPECT_EQ(r.status, 1);
  const nlohmann::json j = nlohmann::json::parse(r.out_lines().at(0));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["reason"], "no result within 1 s (--timeout); cancellation sent");
  EXPECT_THAT(r.err, HasSubstr("no mato-cen on this DDS domain yet"));
}

}  // namespace
}  // namespace mato::test
