// `mato plan --planner` and `--weights` over DDS (mato-cen + mato-wbd as separate processes):
// each travels in the PlanRequest and the plan that comes back is the one `mato plan --local`
// makes in one process, residuals (the inertia residual included, as PlanStatus carries it)
// within the solvers' round-off: SRBM+IK (CEN in mato-cen, the IK fit on the worker), WBD-only
// (the seed from mato-cen, the whole-body solve on the worker) and the paper-like weights (the
// worker ignores the spec's tracking weights, so the plan differs from the tuned one). A value
// no planner knows is refused at once with the field and the value named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <tuple>

#include "planner_test_support.hpp"

namespace mato::test::planner {
namespace {

using ::testing::HasSubstr;

class PlannerKinds : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cen_ = start_cen();
    wbd_ = start_wbd("kinds-wbd");
  }
  static void TearDownTestSuite() {
    wbd_.reset();
    cen_.reset();
  }
  static std::unique_ptr<ChildProcess> cen_, wbd_;
};
std::unique_ptr<ChildProcess> PlannerKinds::cen_, PlannerKinds::wbd_;

double relative(double a, double b) {
  return std::abs(a - b) / std::max({1.0, std::abs(a), std::abs(b)});
}

// A stand (write_stand_motion) whose spec sets tracking weights of its own: the tuned policy
// applies them, the paper-like one does not.
std::string write_weighted_stand(const std::string& name) {
  const std::string path = write_stand_motion(name, 1);
  std::ofstream out(path, std::ios::app);
  out << "  wholebody_tracking:\n    com: 10\n    base_orientation: 1\n";
  return path;
}

// The DDS plan and the local one, both --json; fails the test when either did not end done.
std::pair<CliPlan, CliPlan> plan_both(const std::vector<std::string>& args) {
  std::vector<std::string> local = args, remote = args;
  for (auto* a : {&local, &remote}) a->insert(a->end(), {"--robots", kRobots});
  local.push_back("--local");
  remote.insert(remote.end(), {"--timeout", "200"});
  return {run_mato_plan(local, 240), run_mato_plan(remote, 240)};
}

void expect_same_residuals(const CliPlan& local, const CliPlan& remote, double tolerance) {
  ASSERT_EQ(local.status, 0) << local.json.dump();
  ASSERT_EQ(remote.status, 0) << remote.json.dump();
  ASSERT_EQ(remote.json["iterations"].size(), local.json["iterations"].size());
  for (const char* q : {"com", "ee", "am", "orientation", "inertia"}) {
    const nlohmann::json& r = remote.json["residuals"][q];
    ASSERT_TRUE(r.is_number()) << q << ": " << remote.json.dump();
    EXPECT_TRUE(std::isfinite(r.get<double>())) << q;
    EXPECT_LT(relative(r.get<double>(), local.json["residuals"][q].get<double>()), tolerance)
        << q << ": DDS " << r << ", local " << local.json["residuals"][q];
  }
  EXPECT_GT(remote.json["residuals"]["inertia"].get<double>(), 0.0);
}

TEST_F(PlannerKinds, SrbmIkOverDdsIsTheLocalPlan) {
  const auto [local, remote] =
      plan_both({"--motion", kDeploy + "/motions/twisting_jump.yaml", "--planner", "srbm_ik"});
  expect_same_residuals(local, remote, 1e-6);
  EXPECT_EQ(remote.json["iterations"].size(), 1u);  // one CEN solve, one IK fit
  EXPECT_NEAR(remote.json["final_yaw_deg"].get<double>(), local.json["final_yaw_deg"].get<double>(),
              1e-3);
}

TEST_F(PlannerKinds, WbdOnlyOverDdsIsTheLocalPlan) {
  const std::string motion = write_stand_motion("planner_kinds_wbd_only", 3);
  const auto [local, remote] = plan_both({"--motion", motion, "--planner", "wbd_only"});
  expect_same_residuals(local, remote, 1e-6);
  EXPECT_EQ(remote.json["iterations"].size(), 1u);  // one solve, whatever the spec's count
}

TEST_F(PlannerKinds, PaperWeightsTravelWithTheRequest) {
  const std::string motion = write_weighted_stand("planner_kinds_weights");
  const auto [local, remote] = plan_both({"--motion", motion, "--weights", "paper"});
  expect_same_residuals(local, remote, 1e-6);
  const CliPlan tuned =
      run_mato_plan({"--motion", motion, "--robots", kRobots, "--timeout", "200"}, 240);
  ASSERT_EQ(tuned.status, 0) << tuned.json.dump();
  // The spec's CoM weight of 10 (instead of the planner's 1e5) lets the WBD's CoM drift from
  // CEN's: the tuned plan is another plan.
  EXPECT_GT(relative(tuned.json["residuals"]["com"].get<double>(),
                     remote.json["residuals"]["com"].get<double>()),
            1e-3)
      << "tuned " << tuned.json["residuals"] << ", paper " << remote.json["residuals"];
}

TEST_F(PlannerKinds, AnUnknownPlannerOrWeightPolicyIsRefusedNamingIt) {
  const motion::MotionSpec stand = load(write_stand_motion("planner_kinds_refused", 1));
  Observer observer;
  dds::Sample<mato_msg_PlanRequest> planner = dds::to_msg(stand, 2401);
  dds::assign(planner->planner_kind, "fastest");
  observer.request(planner);
  dds::Sample<mato_msg_PlanRequest> weights = dds::to_msg(stand, 2402);
  dds::assign(weights->weights, "heavy");
  observer.request(weights);
  for (const auto& [id, field, value] :
       {std::tuple{2401u, "planner_kind", "'fastest'"}, std::tuple{2402u, "weights", "'heavy'"}}) {
    const auto status = observer.wait_terminal(id, 20);
    ASSERT_TRUE(status) << id;
    EXPECT_EQ(status->state, mato_msg_PLAN_FAILED);
    const std::string error = Observer::error(*status);
    EXPECT_THAT(error, HasSubstr(std::string("invalid request: PlanRequest.") + field));
    EXPECT_THAT(error, HasSubstr(value));
  }
}

}  // namespace
}  // namespace mato::test::planner
