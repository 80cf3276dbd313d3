// mato-cen + mato-wbd + `mato plan` as separate processes on the loopback profile: the plan
// that comes over DDS is the plan `mato plan --local` computes in one process (same residuals
// per iteration, the inertia residual included, same trajectory, within the solvers' tolerance) for
// the twisting jump with three alternating iterations (the worker warm-starts iterations 2 and 3
// from its previous solution as the in-process planner does), with two workers on the domain of
// which exactly one answers each iteration, and for a stand whose tracking weights differ
// between iteration 1 and the later ones; re-sending a plan id returns that plan again.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>

#include "mato/motion/trajectory_json.hpp"
#include "planner_test_support.hpp"

namespace mato::test::planner {
namespace {

class PlannerPipeline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cen_ = start_cen();
    wbd_ = start_wbd("pipeline-wbd-1");
    second_wbd_ = start_wbd("pipeline-wbd-2");
  }
  static void TearDownTestSuite() {
    second_wbd_.reset();
    wbd_.reset();
    cen_.reset();
  }
  static std::unique_ptr<ChildProcess> cen_, wbd_, second_wbd_;
};
std::unique_ptr<ChildProcess> PlannerPipeline::cen_, PlannerPipeline::wbd_,
    PlannerPipeline::second_wbd_;

// Iterations each worker has answered, from the newest WorkerStatus of each (heartbeats come
// every 0.5 s: waits for one after `settle_s`).
std::map<std::string, std::uint32_t> solved_by_worker(double settle_s) {
  dds::Participant participant(dds::DomainConfig::from_environment());
  dds::Reader<mato_msg_WorkerStatus> reader(participant, dds::topics::worker_status);
  std::map<std::string, std::uint32_t> solved;
  const Nanoseconds end = monotonic_ns() + to_nanoseconds(settle_s);
  while (monotonic_ns() < end || solved.size() < 2) {
    reader.wait_for_data(100'000'000);
    for (auto& r : reader.take_valid(16))
      if (r.meta.instance_alive) solved[std::string(dds::text_of(r.data->worker))] = r.data->solved;
    if (monotonic_ns() > end + 10 * kSecond) break;
  }
  return solved;
}

// Largest relative difference of two non-negative numbers, floored at 1.
double relative(double a, double b) {
  return std::abs(a - b) / std::max({1.0, std::abs(a), std::abs(b)});
}

// How close the DDS plan must be to the local one: residuals (relative), and the trajectories'
// q, v, tau (absolute; negative: not compared).
struct Closeness {
  double residuals = 1e-6;
  double q = 1e-6, v = 1e-5, tau = 1e-4;
};

void expect_same_plan(const std::string& motion, const std::vector<std::string>& extra,
                      const std::string& stem, const Closeness& close = {}) {
  const std::string local_path = std::string(MATO_BINARY_DIR) + "/" + stem + "_local.json";
  const std::string dds_path = std::string(MATO_BINARY_DIR) + "/" + stem + "_dds.json";
  std::vector<std::string> common{"--motion", motion, "--robots", kRobots};
  common.insert(common.end(), extra.begin(), extra.end());
  std::vector<std::string> local_args = common, dds_args = common;
  local_args.insert(local_args.end(), {"--local", "--out", local_path});
  dds_args.insert(dds_args.end(), {"--out", dds_path, "--timeout", "200"});
  const CliPlan local = run_mato_plan(local_args, 240);
  const CliPlan remote = run_mato_plan(dds_args, 240);
  ASSERT_EQ(local.status, 0) << local.json.dump();
  ASSERT_EQ(remote.status, 0) << remote.json.dump();
  EXPECT_EQ(remote.json["status"], "done");
  ASSERT_EQ(remote.json["iterations"].size(), local.json["iterations"].size());
  // The inertia residual travels in PlanStatus too: measured (finite, not the 0 of a field
  // left unset) and the same as in-process.
  const nlohmann::json& inertia = remote.json["residuals"]["inertia"];
  ASSERT_TRUE(inertia.is_number()) << remote.json.dump();
  EXPECT_TRUE(std::isfinite(inertia.get<double>()));
  EXPECT_GT(inertia.get<double>(), 0.0);
  for (std::size_t i = 0; i < local.json["iterations"].size(); ++i)
    for (const char* q : {"com", "ee", "am", "inertia"})
      EXPECT_LT(relative(remote.json["iterations"][i]["residuals"][q],
                         local.json["iterations"][i]["residuals"][q]),
                close.residuals)
          << stem << " iteration " << i + 1 << " " << q;
  // Final yaw in degrees: 1e-3 deg for the identity, 10 deg for residuals within 1 %.
  EXPECT_LT(std::abs(remote.json["final_yaw_deg"].get<double>() -
                     local.json["final_yaw_deg"].get<double>()),
            close.residuals * 1e3);

  const motion::Trajectory a = motion::load_trajectory(local_path);
  const motion::Trajectory b = motion::load_trajectory(dds_path);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.robot, b.robot);
  EXPECT_EQ(a.motion, b.motion);
  double q = 0, v = 0, tau = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(a.knots[k].time, b.knots[k].time, 1e-9);
    q = std::max(q, (a.knots[k].q - b.knots[k].q).lpNorm<Eigen::Infinity>());
    v = std::max(v, (a.knots[k].v - b.knots[k].v).lpNorm<Eigen::Infinity>());
    tau = std::max(tau, (a.knots[k].tau - b.knots[k].tau).lpNorm<Eigen::Infinity>());
  }
  if (close.q >= 0) {
    EXPECT_LT(q, close.q) << stem;
  }
  if (close.v >= 0) {
    EXPECT_LT(v, close.v) << stem;
  }
  if (close.tau >= 0) {
    EXPECT_LT(tau, close.tau) << stem;
  }
  std::printf(
      "%s: local %.2f s (CEN %.2f, WBD %.2f), DDS %.2f s (CEN %.2f, WBD %.2f); max |dq| %.1e |dv| %.1e "
      "|dtau| %.1e\n",
      stem.c_str(), local.json["cen_s"].get<double>() + local.json["wbd_s"].get<double>(),
      local.json["cen_s"].get<double>(), local.json["wbd_s"].get<double>(),
      remote.json["cen_s"].get<double>() + remote.json["wbd_s"].get<double>(),
      remote.json["cen_s"].get<double>(), remote.json["wbd_s"].get<double>(), q, v, tau);
}

TEST_F(PlannerPipeline, TwistingJumpInThreeIterationsOverDdsIsTheLocalPlan) {
  const auto before = solved_by_worker(1.0);
  expect_same_plan(kDeploy + "/motions/twisting_jump.yaml", {"--iterations", "3"},
                   "planner_pipeline_twisting_jump");
  const auto after = solved_by_worker(1.0);
  ASSERT_EQ(after.size(), 2u);
  std::uint32_t answered = 0, workers_used = 0;
  for (const auto& [name, count] : after) {
    const std::uint32_t n = count - (before.contains(name) ? before.at(name) : 0);
    answered += n;
    workers_used += n > 0 ? 1 : 0;
  }
  EXPECT_EQ(answered, 3u);      // one answer per iteration: no iteration solved twice
  EXPECT_EQ(workers_used, 1u);  // all by the worker holding the plan's previous solution
}

// A spec's tracking weights may differ between iteration 1 (first_iteration_tracking) and the
// later ones (wholebody_tracking), as the canter's and the zero-g's do: both travel in the
// PlanRequest, and the worker applies the iteration's weights as plan() does. Shown on a stand
// whose CoM weight is 1 in iteration 1 and 1e4 after, planned in 0.3 s, to the default
// closeness. (The canter was used here within 1 %: its iteration 2 sometimes went to the other
// worker, without the warm start, before a worker's answer freed it for the plan's next
// iteration; since then its DDS and local plans agree to 1e-12 as well.)
std::string write_staged_stand(const std::string& name, bool staged) {
  const std::string path = write_stand_motion(name, 2);
  std::ofstream out(path, std::ios::app);
  out << "  wholebody_tracking:\n    com: 10000\n";
  if (staged) out << "  first_iteration_tracking:\n    com: 1\n";
  return path;
}

TEST_F(PlannerPipeline, StagedTrackingWeightsTravelWithTheRequest) {
  const std::string staged = write_staged_stand("planner_pipeline_staged", true);
  // The staging must matter, or the comparison below could not fail: with the iteration-1
  // weight the iteration-1 CoM residual is several times the unstaged one.
  const CliPlan flat =
      run_mato_plan({"--motion", write_staged_stand("planner_pipeline_flat", false), "--robots",
                     kRobots, "--local"},
                    120);
  const CliPlan local = run_mato_plan({"--motion", staged, "--robots", kRobots, "--local"}, 120);
  ASSERT_EQ(flat.status, 0) << flat.json.dump();
  ASSERT_EQ(local.status, 0) << local.json.dump();
  const double flat_com = flat.json["iterations"][0]["residuals"]["com"].get<double>();
  const double staged_com = local.json["iterations"][0]["residuals"]["com"].get<double>();
  EXPECT_GT(staged_com, 2.0 * flat_com);
  expect_same_plan(staged, {}, "planner_pipeline_staged");
}

TEST_F(PlannerPipeline, ResendingAPlanIdGivesThatPlanAgain) {
  const std::string motion = write_stand_motion("planner_pipeline_repeat", 1);
  const std::vector<std::string> args{"--motion",  motion, "--robots",  kRobots,
                                      "--plan-id", "4242", "--timeout", "120"};
  const CliPlan first = run_mato_plan(args, 150);
  ASSERT_EQ(first.status, 0) << first.json.dump();
  // The second client gets the latched status and trajectory of plan 4242; a second planning
  // run would report other solve times.
  const CliPlan second = run_mato_plan(args, 150);
  ASSERT_EQ(second.status, 0) << second.json.dump();
  EXPECT_EQ(second.json, first.json);
  Observer observer;
  const auto status = observer.wait_terminal(4242, 10);
  ASSERT_TRUE(status);
  EXPECT_EQ(status->state, mato_msg_PLAN_NOT_CONVERGED);  // one fixed iteration, no tolerances
}

}  // namespace
}  // namespace mato::test::planner
