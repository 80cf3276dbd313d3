// Two mato-cen and two mato-wbd on one domain (docs/planning.md, "Planner fleet"): ten
// requests at once are each planned exactly once, by one planner (one PlanStatus writer per
// plan id, seen on the topic, and the planner it names), each whole-body iteration is answered
// once, and both planners take a share. A worker busy with one planner declines another's
// reference at once. `mato plan` with several motions and iteration counts sends them as one
// batch and waits for all.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>
#include <thread>
#include <tuple>

#include <gmock/gmock.h>

#include "mato/dds/convert_consensus.hpp"
#include "planner_test_support.hpp"

namespace mato::test::planner {
namespace {

using ::testing::HasSubstr;

// Every whole-body answer on the domain, declines apart, counted per (plan, attempt, iteration).
class AnswerCounter {
 public:
  void pump() {
    for (auto& r : reader_.take(64)) {
      if (!r.meta.instance_alive) continue;
      const mato_msg_WholeBodyReference& a = r.data.get();
      if (a.declined) {
        ++declined_[a.plan_id];
        continue;
      }
      ++answers_[{a.plan_id, a.attempt, a.iteration}];
      workers_[a.plan_id].insert(std::string(dds::text_of(a.worker)));
    }
  }
  // Waits for the decline of plan `id` (true when it came).
  bool wait_declined(std::uint64_t id, double timeout_s) {
    const Nanoseconds end = monotonic_ns() + to_nanoseconds(timeout_s);
    while (monotonic_ns() < end) {
      pump();
      if (declined_.contains(id)) return true;
      reader_.wait_for_data(50'000'000);
    }
    return false;
  }
  int answers(std::uint64_t id, std::uint32_t attempt, std::uint32_t iteration) const {
    auto it = answers_.find({id, attempt, iteration});
    return it == answers_.end() ? 0 : it->second;
  }
  int total_answers() const {
    int n = 0;
    for (const auto& [key, count] : answers_) n += count;
    return n;
  }
  int declines() const {
    int n = 0;
    for (const auto& [id, count] : declined_) n += count;
    return n;
  }

 private:
  static dds::QosProfile deep() {
    dds::QosProfile q = dds::topics::wholebody_reference.qos;
    q.history_depth = 64;  // a decline and the answer share an instance: keep both
    return q;
  }
  dds::Participant participant_{dds::DomainConfig::from_environment()};
  dds::Reader<mato_msg_WholeBodyReference> reader_{participant_, dds::topics::wholebody_reference,
                                                   deep()};
  std::map<std::tuple<std::uint64_t, std::uint32_t, std::uint32_t>, int> answers_;
  std::map<std::uint64_t, int> declined_;
  std::map<std::uint64_t, std::set<std::string>> workers_;
};

TEST(PlannerFleet, TenRequestsArePlannedOnceEachAndBothPlannersTakeAShare) {
  AnswerCounter answers;
  Observer observer;
  auto cen_a = start_cen({"--planner", "cen-a"});
  auto cen_b = start_cen({"--planner", "cen-b"});
  auto wbd_1 = start_wbd("wbd-1");
  auto wbd_2 = start_wbd("wbd-2");

  const motion::MotionSpec stand = load(write_stand_motion("planner_fleet_stand", 1));
  constexpr int kPlans = 10;
  const Nanoseconds start = monotonic_ns();
  for (int i = 1; i <= kPlans; ++i) observer.request(stand, 100 + i);

  std::map<std::string, int> share;
  double busy_s = 0.0;  // the plans' own elapsed times, summed
  for (int i = 1; i <= kPlans; ++i) {
    const std::uint64_t id = 100 + i;
    const auto done = observer.wait_terminal(id, 150);
    ASSERT_TRUE(done && Observer::terminal(done->state)) << "plan " << id << " did not finish";
    EXPECT_EQ(done->state, mato_msg_PLAN_NOT_CONVERGED) << id << ": " << Observer::error(*done);
    EXPECT_EQ(done->attempt, 0u);
    EXPECT_STREQ(done->note, "");
    ++share[std::string(dds::text_of(done->planner))];
    busy_s += done->elapsed_s;
  }
  const double wall_s = to_seconds(monotonic_ns() - start);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // late duplicates would show now
  observer.wait(
      101, [](const mato_msg_PlanStatus&) { return false; }, 0.1);  // pump
  answers.pump();

  for (int i = 1; i <= kPlans; ++i) {
    const std::uint64_t id = 100 + i;
    EXPECT_EQ(observer.writers(id).size(), 1u)
        << "plan " << id << " has PlanStatus from more than one writer";
    EXPECT_EQ(observer.planners(id).size(), 1u) << "plan " << id << " names more than one planner";
    EXPECT_EQ(answers.answers(id, 0, 1), 1)
        << "plan " << id << ": iteration 1 answered other than once";
  }
  EXPECT_EQ(answers.total_answers(), kPlans);
  EXPECT_EQ(share.size(), 2u) << "one planner took every plan";
  for (const auto& [planner, n] : share)
    EXPECT_TRUE(planner == "cen-a" || planner == "cen-b") << planner;
  std::printf(
      "%d plans in %.1f s wall (plans' own times sum to %.1f s); cen-a %d, cen-b %d; %d declines\n",
      kPlans, wall_s, busy_s, share["cen-a"], share["cen-b"], answers.declines());
}

TEST(PlannerFleet, AWorkerBusyWithOnePlannerDeclinesAnother) {
  AnswerCounter answers;
  Observer observer;
  auto cen = start_cen({"--planner", "cen-a"});
  auto wbd = start_wbd("wbd-1");
  observer.request(load(kDeploy + "/motions/trot.yaml"), 201);  // a whole-body solve of seconds
  const auto solving = observer.wait(
      201,
      [](const mato_msg_PlanStatus& s) {
        return s.phase == mato_msg_PLAN_PHASE_WHOLEBODY && s.worker[0];
      },
      120);
  ASSERT_TRUE(solving && solving->phase == mato_msg_PLAN_PHASE_WHOLEBODY)
      << "the plan never reached its WBD solve";

  // Another planner's reference to the same worker: declined at once, not queued. The other
  // planner heartbeats, as a worker serves only planners it hears (docs/planning.md).
  dds::Participant participant(dds::DomainConfig::from_environment());
  dds::Writer<mato_msg_CentroidalReference> writer(participant, dds::topics::centroidal_reference);
  dds::Writer<mato_msg_PlannerStatus> heartbeats(participant, dds::topics::planner_status);
  dds::Sample<mato_msg_PlannerStatus> heartbeat;
  dds::assign(heartbeat->planner, "cen-b");
  heartbeat->state = mato_msg_PLANNER_SERVING;
  heartbeat->heartbeat_period_s = 0.5;
  heartbeats.publish(heartbeat);
  dds::Sample<mato_msg_CentroidalReference> reference;
  reference->plan_id = 202;
  reference->iteration = 1;
  dds::assign(reference->worker, "wbd-1");
  dds::assign(reference->planner, "cen-b");
  const Nanoseconds sent = monotonic_ns();
  writer.publish(reference);
  EXPECT_TRUE(answers.wait_declined(202, 10)) << "the busy worker did not decline";
  std::printf("declined %.3f s after sending\n", to_seconds(monotonic_ns() - sent));
  EXPECT_EQ(answers.answers(202, 0, 1), 0);

  observer.cancel(201, "test over");
  const auto ended = observer.wait_terminal(201, 60);
  ASSERT_TRUE(ended);
  EXPECT_EQ(ended->state, mato_msg_PLAN_CANCELLED);
}

TEST(PlannerFleet, MatoPlanSendsABatchAndWaitsForAll) {
  Observer observer;
  auto cen_a = start_cen({"--planner", "cen-a"});
  auto cen_b = start_cen({"--planner", "cen-b"});
  auto wbd_1 = start_wbd("wbd-1");
  auto wbd_2 = start_wbd("wbd-2");
  // Two motions (one file twice) times two iteration counts: four plans, motion by motion.
  const std::string stand = write_stand_motion("planner_fleet_batch_stand", 1);
  ChildProcess mato(MATO_CLI_EXECUTABLE, {"plan", "--json", "--quiet", "--robots", kRobots,
                                          "--motion", stand, stand, "--iterations", "1", "2"});
  std::vector<nlohmann::json> lines;
  const Nanoseconds end = monotonic_ns() + 120 * kSecond;
  while (monotonic_ns() < end) {
    std::optional<std::string> line = mato.read_line(end - monotonic_ns());
    if (!line) break;
    if (!line->empty() && line->front() == '{') lines.push_back(nlohmann::json::parse(*line));
  }
  EXPECT_EQ(mato.wait_exit(5 * kSecond), 0);
  ASSERT_EQ(lines.size(), 4u) << "one JSON line per motion and iteration count";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    EXPECT_EQ(lines[i]["status"], "done") << lines[i].dump();
    EXPECT_EQ(lines[i]["iterations"].size(), i % 2 + 1) << "line " << i;
  }
}

}  // namespace
}  // namespace mato::test::planner
