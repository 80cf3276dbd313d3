// Forged work for a worker on an unsecured domain (docs/planning.md, "Who may hand a worker
// work"): a participant that is no mato-cen replays a real plan's CentroidalReference to the
// real mato-wbd, once in the name of the real planner and once in the name of a planner that
// never heartbeats, and heartbeats in the real planner's name as well. mato-wbd solves none of
// it: no WholeBodyReference answers those plan ids, its WorkerStatus stays idle with the count
// of solves unchanged, and the real mato-cen is served before and after.
#include <gtest/gtest.h>

#include <cstdio>
#include <optional>
#include <string>
#include <thread>

#include "mato/dds/convert_consensus.hpp"
#include "planner_test_support.hpp"

namespace mato::test::planner {
namespace {

// Every answer and worker heartbeat on the domain, and the first reference sent to a worker.
class Tap {
 public:
  void pump() {
    // Taken after its plan ended, the reference's instance is disposed already: its data counts.
    for (auto& r : references_.take(8))
      if (!reference_ && r.data->knots._length > 0) reference_ = dds::from_msg(r.data.get());
    for (auto& r : answers_.take(8)) answered_.insert(r.data->plan_id);
    for (auto& r : workers_.take_valid(16)) {
      if (!r.meta.instance_alive || dds::text_of(r.data->worker) != "wbd-1") continue;
      solved_ = r.data->solved;
      if (r.data->state == mato_msg_WORKER_BUSY) busy_plans_.insert(r.data->plan_id);
    }
  }
  void pump_for(double seconds) {
    const Nanoseconds end = monotonic_ns() + to_nanoseconds(seconds);
    while (monotonic_ns() < end) {
      pump();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  const std::optional<dds::CentroidalWork>& reference() const { return reference_; }
  bool answered(std::uint64_t id) const { return answered_.contains(id); }
  bool busy_with(std::uint64_t id) const { return busy_plans_.contains(id); }
  std::uint32_t solved() const { return solved_; }

 private:
  dds::Participant participant_{dds::DomainConfig::from_environment()};
  dds::Reader<mato_msg_CentroidalReference> references_{participant_,
                                                        dds::topics::centroidal_reference};
  dds::Reader<mato_msg_WholeBodyReference> answers_{participant_, dds::topics::wholebody_reference};
  dds::Reader<mato_msg_WorkerStatus> workers_{participant_, dds::topics::worker_status};
  std::optional<dds::CentroidalWork> reference_;
  std::set<std::uint64_t> answered_;
  std::set<std::uint64_t> busy_plans_;
  std::uint32_t solved_ = 0;
};

// A participant that is no mato-cen, writing what one would.
class Stranger {
 public:
  void send(dds::CentroidalWork work, std::uint64_t plan_id, const std::string& planner) {
    work.plan_id = plan_id;
    work.planner = planner;
    work.worker = "wbd-1";
    dds::Sample<mato_msg_CentroidalReference> msg = dds::to_msg(work);
    references_.publish(msg);
  }
  void heartbeat(const std::string& planner) {
    dds::Sample<mato_msg_PlannerStatus> msg;
    dds::assign(msg->planner, planner);
    msg->state = mato_msg_PLANNER_SERVING;
    msg->heartbeat_period_s = 0.5;
    heartbeats_.publish(msg);
  }
  bool matched() {
    return references_.wait_for_readers(2, 10 * kSecond);
  }  // the worker and the tap

 private:
  dds::Participant participant_{dds::DomainConfig::from_environment()};
  dds::Writer<mato_msg_CentroidalReference> references_{participant_,
                                                        dds::topics::centroidal_reference};
  dds::Writer<mato_msg_PlannerStatus> heartbeats_{participant_, dds::topics::planner_status};
};

bool served(Observer& observer, std::uint64_t id) {
  const auto done = observer.wait_terminal(id, 120);
  EXPECT_TRUE(done && Observer::terminal(done->state)) << "plan " << id << " did not finish";
  if (!done) return false;
  EXPECT_NE(done->state, mato_msg_PLAN_FAILED) << id << ": " << Observer::error(*done);
  return done->state == mato_msg_PLAN_CONVERGED || done->state == mato_msg_PLAN_NOT_CONVERGED;
}

TEST(PlannerWorkerForged, ReferencesFromAStrangerAreNeverSolved) {
  Tap tap;
  Observer observer;
  auto cen = start_cen({"--planner", "cen-a"});
  auto wbd = start_wbd("wbd-1");
  ASSERT_TRUE(wait_for_planner("cen-a", 30));
  const motion::MotionSpec stand = load(write_stand_motion("planner_worker_forged_stand", 1));

  // A real plan first: the worker serves it, and the tap keeps its reference to replay.
  observer.request(stand, 1501);
  EXPECT_TRUE(served(observer, 1501));
  tap.pump_for(0.5);
  ASSERT_TRUE(tap.reference()) << "no CentroidalReference was seen";
  ASSERT_TRUE(tap.answered(1501));
  const std::uint32_t solved_before = tap.solved();

  // The stranger: in the real planner's name, in a name nobody heartbeats, and a heartbeat
  // claiming the real planner's name (refused: cen-a's own participant heartbeats it).
  Stranger stranger;
  ASSERT_TRUE(stranger.matched());
  stranger.heartbeat("cen-a");
  stranger.send(*tap.reference(), 1601, "cen-a");
  stranger.send(*tap.reference(), 1602, "cen-ghost");
  stranger.send(*tap.reference(), 1603, "");
  // Longer than a reference of an unheard planner is held for (5 s) and than the solve of one.
  tap.pump_for(7.0);
  for (std::uint64_t id : {1601, 1602, 1603}) {
    EXPECT_FALSE(tap.answered(id)) << "mato-wbd answered the stranger's plan " << id;
    EXPECT_FALSE(tap.busy_with(id)) << "mato-wbd worked on the stranger's plan " << id;
  }
  EXPECT_EQ(tap.solved(), solved_before) << "mato-wbd solved something nobody real asked for";

  // The real planner is still served.
  observer.request(stand, 1502);
  EXPECT_TRUE(served(observer, 1502));
  tap.pump_for(0.5);
  EXPECT_TRUE(tap.answered(1502));
  std::printf("solves by wbd-1: %u (two real plans)\n", tap.solved());
}

}  // namespace
}  // namespace mato::test::planner
