// What mato-cen does with requests it cannot plan and with cancels: an unknown robot or motion,
// a NaN in the sample, an invalid schedule, an unsolvable motion each end FAILED with a reason
// naming the problem, in bounded time; a queued plan is cancelled without running, a running one
// stops at its next step; through all of it the services keep serving. A motion can also be
// requested by name (`mato plan --motion twisting_jump`).
#include <gtest/gtest.h>

#include <cmath>

#include <gmock/gmock.h>

#include "mato/dds/convert_consensus.hpp"
#include "planner_test_support.hpp"

namespace mato::test::planner {
namespace {

using ::testing::HasSubstr;

class PlannerRequests : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cen_ = start_cen();
    wbd_ = start_wbd("requests-wbd");
  }
  static void TearDownTestSuite() {
    wbd_.reset();
    cen_.reset();
  }
  static std::unique_ptr<ChildProcess> cen_, wbd_;

  // Requests the stand motion and expects it done: the services still serve.
  void expect_served(std::uint64_t id) {
    observer_.request(load(write_stand_motion("planner_requests_stand", 1)), id);
    const auto done = observer_.wait_terminal(id, 120);
    ASSERT_TRUE(done);
    EXPECT_EQ(done->state, mato_msg_PLAN_NOT_CONVERGED) << Observer::error(*done);
  }
  std::string failure(std::uint64_t id, double timeout_s = 30) {
    const auto status = observer_.wait_terminal(id, timeout_s);
    if (!status) return "no status";
    EXPECT_EQ(status->state, mato_msg_PLAN_FAILED);
    return Observer::error(*status);
  }

  Observer observer_;
};
std::unique_ptr<ChildProcess> PlannerRequests::cen_, PlannerRequests::wbd_;

TEST_F(PlannerRequests, BadRequestsFailWithTheirReasonAndServiceGoesOn) {
  motion::MotionSpec stand = load(write_stand_motion("planner_requests_stand", 1));

  motion::MotionSpec robotless = stand;
  robotless.robot = "no_such_robot";
  observer_.request(robotless, 10);
  EXPECT_THAT(failure(10), HasSubstr("unknown robot 'no_such_robot' (known: a1, mini_cheetah"));

  dds::Sample<mato_msg_PlanRequest> nan = dds::to_msg(stand, 11);
  nan->initial_pose.position[2] = std::nan("");
  observer_.request(nan);
  EXPECT_EQ(failure(11), "invalid request: PlanRequest.initial_pose.position[2] is NaN");

  dds::Sample<mato_msg_PlanRequest> no_step = dds::to_msg(stand, 12);
  no_step->options.time_step_ns = 0;
  observer_.request(no_step);
  EXPECT_EQ(failure(12),
            "invalid request: PlanRequest.options.time_step_ns = 0 ns must be positive");

  dds::Sample<mato_msg_PlanRequest> off_grid = dds::to_msg(stand, 13);
  off_grid->contacts[1].stance._buffer[0].end_ns = 123'456'789;  // not on the 10 ms knot grid
  observer_.request(off_grid);
  EXPECT_THAT(failure(13), HasSubstr("invalid request: PlanRequest.contacts"));

  // Feet in stance throughout cannot carry the body 1 m in 0.3 s: Ipopt proves it infeasible.
  motion::MotionSpec impossible = stand;
  impossible.final.position = Vec3(1.0, 0.0, 0.29);
  observer_.request(impossible, 14);
  EXPECT_THAT(failure(14, 120), HasSubstr("iteration 1: the centroidal solve ended infeasible"));

  // The same id again (even with a good spec) is the same plan: still failed, not re-planned.
  observer_.request(stand, 11);
  EXPECT_EQ(failure(11, 5), "invalid request: PlanRequest.initial_pose.position[2] is NaN");

  expect_served(15);
}

TEST_F(PlannerRequests, AWorkerRefusesAMalformedReferenceWithTheFieldAndGoesOn) {
  const motion::MotionSpec stand = load(write_stand_motion("planner_requests_stand", 1));
  dds::CentroidalWork work;
  work.plan_id = 40;
  work.iteration = 1;
  work.worker = "requests-wbd";
  work.spec = stand;
  for (int k = 0; k < stand.knot_count(); ++k) {
    wholebody::CentroidalKnot knot;
    knot.time = stand.knot_time(k);
    knot.contacts = stand.contacts_at_knot(k);
    work.reference.knots.push_back(knot);
  }
  // A worker serves only the planner whose heartbeat comes from the sender (docs/planning.md),
  // so this participant heartbeats as one.
  work.planner = "requests-probe";
  dds::Sample<mato_msg_CentroidalReference> msg = dds::to_msg(work);
  msg->knots._buffer[3].com[1] = std::nan("");
  dds::Participant participant(dds::DomainConfig::from_environment());
  dds::Reader<mato_msg_WholeBodyReference> answers(participant, dds::topics::wholebody_reference);
  dds::Writer<mato_msg_CentroidalReference> references(participant,
                                                       dds::topics::centroidal_reference);
  dds::Writer<mato_msg_PlannerStatus> heartbeats(participant, dds::topics::planner_status);
  dds::Sample<mato_msg_PlannerStatus> heartbeat;
  dds::assign(heartbeat->planner, work.planner);
  heartbeat->state = mato_msg_PLANNER_SERVING;
  heartbeat->heartbeat_period_s = 0.5;
  heartbeats.publish(heartbeat);
  references.publish(msg);
  std::optional<dds::WholeBodyAnswer> answer;
  const Nanoseconds end = monotonic_ns() + 30 * kSecond;
  while (!answer && monotonic_ns() < end) {
    heartbeats.publish(heartbeat);
    answers.wait_for_data(100'000'000);
    for (auto& r : answers.take_valid(8))
      if (r.meta.instance_alive && r.data->plan_id == 40) answer = dds::from_msg(r.data.get());
  }
  ASSERT_TRUE(answer) << "the worker did not answer";
  EXPECT_FALSE(answer->usable);
  EXPECT_EQ(answer->worker, "requests-wbd");
  EXPECT_EQ(
      answer->reason,
      "iteration 1: mato-wbd 'requests-wbd' refused the centroidal reference: CentroidalReference.knots[3].com[1] is NaN");
  expect_served(41);
}

TEST_F(PlannerRequests, MotionsCanBeRequestedByName) {
  dds::Sample<mato_msg_PlanRequest> unknown;  // duration 0, no schedule: a name
  unknown->plan_id = 30;
  dds::assign(unknown->motion, "moonwalk");
  observer_.request(unknown);
  // The known ones are the shipped motion files, listed by name (whatever motions ship).
  const std::string reason = failure(30);
  EXPECT_THAT(
      reason,
      HasSubstr(
          "unknown motion 'moonwalk' (known: canter, canter_a1, canter_from_rest, canter_stop, parkour"));
  EXPECT_THAT(reason, HasSubstr("twisting_jump, zero_g_reorientation"));

  const CliPlan named =
      run_mato_plan({"--motion", "twisting_jump", "--hierarchical", "--timeout", "120"}, 150);
  ASSERT_EQ(named.status, 0) << named.json.dump();
  EXPECT_EQ(named.json["iterations"].size(), 1u);  // --hierarchical replaced the file's 3
  EXPECT_GT(named.json["final_yaw_deg"].get<double>(), 90.0);  // the twisting jump's half turn
}

TEST_F(PlannerRequests, QueuedAndRunningPlansCanBeCancelled) {
  observer_.request(load(kDeploy + "/motions/trot.yaml"), 20);  // seconds of work
  ASSERT_TRUE(observer_.wait(
      20, [](const mato_msg_PlanStatus& s) { return s.state == mato_msg_PLAN_RUNNING; }, 60));
  observer_.request(load(write_stand_motion("planner_requests_stand", 1)), 21);
  const auto queued = observer_.wait(
      21, [](const mato_msg_PlanStatus& s) { return s.state == mato_msg_PLAN_QUEUED; }, 30);
  ASSERT_TRUE(queued && queued->state == mato_msg_PLAN_QUEUED);
  EXPECT_EQ(queued->queue_position, 0u);

  observer_.cancel(21, "not needed after all");
  const auto dropped = observer_.wait_terminal(21, 10);
  ASSERT_TRUE(dropped);
  EXPECT_EQ(dropped->state, mato_msg_PLAN_CANCELLED);
  EXPECT_EQ(Observer::error(*dropped), "not needed after all");
  EXPECT_EQ(observer_.states(21),
            (std::vector<mato_msg_PlanState>{mato_msg_PLAN_QUEUED, mato_msg_PLAN_CANCELLED}));

  observer_.cancel(20, "");
  const auto stopped = observer_.wait_terminal(20, 60);  // after the solve in progress at most
  ASSERT_TRUE(stopped);
  EXPECT_EQ(stopped->state, mato_msg_PLAN_CANCELLED);
  EXPECT_EQ(Observer::error(*stopped), "cancelled on request");

  observer_.cancel(21, "again");  // finished: nothing happens
  expect_served(22);
  const auto still = observer_.wait_terminal(21, 1);
  ASSERT_TRUE(still);
  EXPECT_EQ(Observer::error(*still), "not needed after all");
}

}  // namespace
}  // namespace mato::test::planner
