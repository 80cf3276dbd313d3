// Forged fleet samples on an unsecured domain (docs/planning.md, "Planner fleet", forged
// samples): a participant that is no mato-cen writes PlanClaims and PlannerStatus heartbeats
// naming the two real planners and a planner that does not exist, before and during the plans.
// None of it moves a plan: six requests are each planned once, in attempt 0, by one of the two
// real planners, and the forger's writer never shows up on PlanStatus. A whole-body answer in a
// worker's name from that participant does not end the iteration the worker is solving.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <thread>

#include "planner_test_support.hpp"

namespace mato::test::planner {
namespace {

class Forger {
 public:
  void claim(std::uint64_t plan_id, const std::string& planner, mato_msg_ClaimState state,
             std::uint32_t attempt) {
    dds::Sample<mato_msg_PlanClaim> msg;
    msg->plan_id = plan_id;
    dds::assign(msg->planner, planner);
    msg->attempt = attempt;
    msg->state = state;
    msg->able = true;
    msg->load = 0;
    claims_.publish(msg);
  }
  void heartbeat(const std::string& planner, mato_msg_PlannerState state, double period_s = 0.5) {
    dds::Sample<mato_msg_PlannerStatus> msg;
    dds::assign(msg->planner, planner);
    msg->state = state;
    msg->heartbeat_period_s = period_s;
    heartbeats_.publish(msg);
  }

 private:
  dds::Participant participant_{dds::DomainConfig::from_environment()};
  dds::Writer<mato_msg_PlanClaim> claims_{participant_, dds::topics::plan_claim};
  dds::Writer<mato_msg_PlannerStatus> heartbeats_{participant_, dds::topics::planner_status};
};

std::string other(const std::string& planner) { return planner == "cen-a" ? "cen-b" : "cen-a"; }

TEST(PlannerFleetForged, ForgedClaimsAndHeartbeatsMoveNoPlan) {
  Observer observer;
  auto cen_a = start_cen({"--planner", "cen-a"});
  auto cen_b = start_cen({"--planner", "cen-b"});
  auto wbd_1 = start_wbd("wbd-1");
  auto wbd_2 = start_wbd("wbd-2");
  ASSERT_TRUE(wait_for_planner("cen-a", 30) && wait_for_planner("cen-b", 30));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // both past their listening second

  // Before the requests (latched, so they are there when the bids are compared): a planner
  // that never heartbeats owns 501, the real planners' names own 502 and 503, an absurd
  // attempt on 504, and heartbeats saying cen-a stops and a NaN period.
  Forger forger;
  forger.claim(501, "cen-ghost", mato_msg_CLAIM_OWNED, 0);
  forger.claim(502, "cen-a", mato_msg_CLAIM_OWNED, 0);
  forger.claim(503, "cen-b", mato_msg_CLAIM_OWNED, 0);
  forger.claim(504, "cen-ghost", mato_msg_CLAIM_BID, 4'000'000'000u);
  forger.heartbeat("cen-a", mato_msg_PLANNER_STOPPING);
  forger.heartbeat("cen-nan", mato_msg_PLANNER_SERVING, std::nan(""));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));

  const motion::MotionSpec stand = load(write_stand_motion("planner_fleet_forged_stand", 2));
  const Nanoseconds start = monotonic_ns();
  for (std::uint64_t id = 501; id <= 506; ++id) observer.request(stand, id);

  // During a plan: its owner hears that the other planner owns a later attempt and that it
  // is itself stopping; both are lies from a third participant.
  const auto running = observer.wait(
      505,
      [](const mato_msg_PlanStatus& s) {
        return s.state == mato_msg_PLAN_RUNNING || Observer::terminal(s.state);
      },
      60);
  ASSERT_TRUE(running) << "plan 505 was never claimed";
  const std::string owner(dds::text_of(running->planner));
  forger.claim(505, other(owner), mato_msg_CLAIM_OWNED, 1);
  forger.heartbeat(owner, mato_msg_PLANNER_STOPPING);
  forger.claim(506, owner, mato_msg_CLAIM_WITHDRAWN, 0);

  for (std::uint64_t id = 501; id <= 506; ++id) {
    const auto done = observer.wait_terminal(id, 90);
    ASSERT_TRUE(done && Observer::terminal(done->state)) << "plan " << id << " did not finish";
    EXPECT_EQ(done->state, mato_msg_PLAN_NOT_CONVERGED) << id << ": " << Observer::error(*done);
    EXPECT_EQ(done->attempt, 0u) << "plan " << id << " moved: " << done->note;
    EXPECT_STREQ(done->note, "") << id;
    const std::string planner(dds::text_of(done->planner));
    EXPECT_TRUE(planner == "cen-a" || planner == "cen-b") << id << ": " << planner;
  }
  const double wall_s = to_seconds(monotonic_ns() - start);
  std::this_thread::sleep_for(
      std::chrono::milliseconds(500));  // late statuses of a second owner would show now
  observer.wait(
      501, [](const mato_msg_PlanStatus&) { return false; }, 0.1);  // pump
  for (std::uint64_t id = 501; id <= 506; ++id) {
    EXPECT_EQ(observer.writers(id).size(), 1u)
        << "plan " << id << " has PlanStatus from more than one writer";
    EXPECT_EQ(observer.planners(id).size(), 1u) << "plan " << id << " names more than one planner";
  }
  std::printf("six plans done in %.1f s beside the forged samples; plan 505 on %s\n", wall_s,
              owner.c_str());
}

TEST(PlannerFleetForged, AWholeBodyAnswerInAWorkersNameFromElsewhereIsRefused) {
  Observer observer;
  auto cen = start_cen({"--planner", "cen-a"});
  auto wbd = start_wbd("wbd-1");
  motion::MotionSpec trot = load(kDeploy + "/motions/trot.yaml");  // a whole-body solve of seconds
  trot.options.consensus_iterations = 1;
  observer.request(trot, 601);
  const auto solving = observer.wait(
      601,
      [](const mato_msg_PlanStatus& s) {
        return s.phase == mato_msg_PLAN_PHASE_WHOLEBODY && s.worker[0];
      },
      120);
  ASSERT_TRUE(solving && solving->phase == mato_msg_PLAN_PHASE_WHOLEBODY)
      << "the plan never reached its WBD solve";

  // Well-formed, addressed exactly as wbd-1's answer will be: only its sender is wrong.
  dds::Participant participant(dds::DomainConfig::from_environment());
  dds::Writer<mato_msg_WholeBodyReference> writer(participant, dds::topics::wholebody_reference);
  ASSERT_TRUE(writer.wait_for_readers(1, 10 * kSecond));
  dds::Sample<mato_msg_WholeBodyReference> answer;
  answer->plan_id = 601;
  answer->iteration = solving->iteration;
  answer->attempt = solving->attempt;
  dds::assign(answer->worker, "wbd-1");
  answer->usable = false;
  dds::assign(answer->reason, "iteration 1: forged: the whole-body solve failed");
  writer.publish(answer);

  const auto done = observer.wait_terminal(601, 120);
  ASSERT_TRUE(done && Observer::terminal(done->state)) << "plan 601 did not finish";
  EXPECT_EQ(done->state, mato_msg_PLAN_NOT_CONVERGED) << Observer::error(*done);
  std::printf("plan 601 ended in %.1f s beside the forged answer\n", done->elapsed_s);
}

}  // namespace
}  // namespace mato::test::planner
