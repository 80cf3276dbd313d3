// mato-cen's whole-body level: each WBD solve leaves as a CentroidalReference on real DDS and
// its answer comes back through the AnswerBox (posted here by a thread playing the worker).
// Every bounded wait ends with its own reason (no free worker, a worker gone silent, no answer
// in time), a cancel ends any wait, and the references sent are disposed of afterwards.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "mato/dds/convert_consensus.hpp"
#include "mato/dds/dds.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "remote_wholebody.hpp"

namespace mato::cen_service {
namespace {

constexpr Nanoseconds kSecond = 1'000'000'000;

const motion::MotionSpec& jump() {
  static const motion::MotionSpec spec = motion::load_motion_spec(
      MATO_DEPLOY_DIR "/motions/twisting_jump.yaml", MATO_DEPLOY_DIR "/robots");
  return spec;
}

// A CEN step whose reference has the spec's grid (its numbers do not matter here).
consensus::CenStep cen_step() {
  consensus::CenStep step;
  step.result.stats.status = centroidal::SolveStatus::Success;
  step.seconds = 0.5;
  for (int k = 0; k < jump().knot_count(); ++k) {
    wholebody::CentroidalKnot knot;
    knot.time = jump().knot_time(k);
    knot.contacts = jump().contacts_at_knot(k);
    step.reference.knots.push_back(knot);
  }
  return step;
}

// The workers here are heartbeats handed to the roster, not DDS peers: any participant GUID.
const std::string kWorkerParticipant = "0123456789abcdef0123456789abcdef";
const std::string kOtherWorkerParticipant = "fedcba9876543210fedcba9876543210";

mato_msg_WorkerStatus idle_worker(const char* name) {
  mato_msg_WorkerStatus s{};
  dds::assign(s.worker, name);
  s.state = mato_msg_WORKER_IDLE;
  return s;
}

class RemoteWholeBodyTest : public ::testing::Test {
 protected:
  RemoteWholeBodyTest() {
    job_.plan_id = 7;
    job_.spec = jump();
    job_.cancel = std::make_shared<std::atomic<bool>>(false);
    job_.cancel_reason = std::make_shared<std::string>();
    config_.worker_timeout = 60.0;
    config_.worker_wait = 0.3;
    config_.wbd_timeout = 60.0;
  }

  RemoteWholeBody level() {
    return RemoteWholeBody(
        job_, config_, workers_, answers_, writer_,
        [this](const std::string& worker) { told_.push_back(worker); },
        [this](const std::string& why) { waits_.push_back(why); });
  }

  // Solves iteration 1 while another thread cancels the plan after `delay`; the outcome and
  // how long the solve took.
  std::pair<consensus::WholeBodyOutcome, double> solve_cancelled_after(
      std::chrono::milliseconds delay) {
    RemoteWholeBody remote = level();
    std::thread canceller([&] {
      std::this_thread::sleep_for(delay);
      *job_.cancel = true;
    });
    const Nanoseconds start = monotonic_ns();
    consensus::WholeBodyOutcome out = remote.solve({1, false}, cen_step());
    const double seconds = to_seconds(monotonic_ns() - start);
    canceller.join();
    return {std::move(out), seconds};
  }

  // Waits for the reference of (plan 7, iteration) on DDS, as a worker would.
  std::optional<dds::CentroidalWork> receive(std::uint32_t iteration) {
    const Nanoseconds end = monotonic_ns() + 20 * kSecond;
    while (monotonic_ns() < end) {
      reader_.wait_for_data(50'000'000);
      for (auto& r : reader_.take(8))
        if (r.meta.instance_alive && r.data->plan_id == 7 && r.data->iteration == iteration)
          return dds::from_msg(r.data.get());
    }
    return std::nullopt;
  }

  PlanJob job_;
  CenConfig config_;
  WorkerRoster workers_{to_nanoseconds(60.0)};
  AnswerBox answers_;
  dds::Participant participant_{dds::DomainConfig::from_environment()};
  dds::Writer<mato_msg_CentroidalReference> writer_{participant_,
                                                    dds::topics::centroidal_reference};
  dds::Reader<mato_msg_CentroidalReference> reader_{participant_,
                                                    dds::topics::centroidal_reference};
  std::vector<std::string> told_;   // what the level reported as the plan's worker
  std::vector<std::string> waits_;  // and why it waited for one
};

TEST_F(RemoteWholeBodyTest, NoFreeWorkerEndsTheWaitWithAReason) {
  RemoteWholeBody remote = level();
  const Nanoseconds start = monotonic_ns();
  const consensus::WholeBodyOutcome out = remote.solve({1, false}, cen_step());
  EXPECT_FALSE(out.returned);
  EXPECT_FALSE(out.cancelled);
  EXPECT_EQ(
      out.reason,
      "iteration 1: no mato-wbd worker was free within 0.3 s (no mato-wbd worker on the roster: "
      "none heard yet; is mato-wbd running on this DDS domain?)");
  EXPECT_GE(to_seconds(monotonic_ns() - start), 0.3);
  EXPECT_EQ(told_, std::vector<std::string>{""});  // the phase started, nobody took it
  EXPECT_EQ(waits_, std::vector<std::string>{
                        "no mato-wbd worker on the roster: none heard yet"});  // said once
}

// Workers that are alive but busy (with another planner) are another wait than none at all.
TEST_F(RemoteWholeBodyTest, TheWaitSaysWhetherAnyWorkerIsAlive) {
  workers_.heard(idle_worker("taken-wbd"), kWorkerParticipant, monotonic_ns());
  workers_.mark_busy("taken-wbd");
  EXPECT_EQ(workers_.why_none_free(monotonic_ns()), "all 1 mato-wbd workers alive are busy");
  const consensus::WholeBodyOutcome out = level().solve({1, false}, cen_step());
  EXPECT_EQ(waits_, std::vector<std::string>{"all 1 mato-wbd workers alive are busy"});
  EXPECT_NE(out.reason.find("(all 1 mato-wbd workers alive are busy;"), std::string::npos)
      << out.reason;
  WorkerRoster silent(to_nanoseconds(0.05));
  silent.heard(idle_worker("gone-wbd"), kWorkerParticipant, monotonic_ns());
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(silent.why_none_free(monotonic_ns()),
            "no mato-wbd worker on the roster: the 1 known went silent or stopped");
}

TEST_F(RemoteWholeBodyTest, ACancelEndsTheWaitForAWorker) {
  config_.worker_wait = 30.0;
  const auto [out, seconds] = solve_cancelled_after(std::chrono::milliseconds(200));
  EXPECT_TRUE(out.cancelled);
  EXPECT_FALSE(out.returned);
  EXPECT_LT(seconds, 5.0);  // not the 30 s worker wait
}

TEST_F(RemoteWholeBodyTest, ACancelEndsTheWaitForTheAnswer) {
  workers_.heard(idle_worker("busy-wbd"), kWorkerParticipant, monotonic_ns());
  const auto [out, seconds] = solve_cancelled_after(std::chrono::milliseconds(300));
  EXPECT_TRUE(out.cancelled);
  EXPECT_FALSE(out.returned);
  EXPECT_LT(seconds, 5.0);                                       // not the 60 s answer timeout
  EXPECT_EQ(told_, (std::vector<std::string>{"", "busy-wbd"}));  // it was sent before the cancel
}

// mato-wbd hears a plan's PlanCancel too and answers with its stopped solve; an unusable answer
// to a plan whose cancel flag is set ends the solve as cancelled, not as a failure. (The flag is
// set before the solve so that the answer, not the wait's own check, decides.)
TEST_F(RemoteWholeBodyTest, AnUnusableAnswerToACancelledPlanIsTheCancel) {
  workers_.heard(idle_worker("stopped-wbd"), kWorkerParticipant, monotonic_ns());
  *job_.cancel = true;
  RemoteWholeBody remote = level();
  std::thread worker([&] {
    const std::optional<dds::CentroidalWork> sent = receive(1);
    if (!sent) return;
    dds::WholeBodyAnswer answer;
    answer.plan_id = sent->plan_id;
    answer.iteration = sent->iteration;
    answer.worker = "stopped-wbd";
    answer.reason = "iteration 1: not needed; mato-wbd 'stopped-wbd' stopped the whole-body solve";
    answer.stats.solver_iterations = 5;
    answer.stats.message = "cancelled after 5 iterations";
    answers_.post(std::move(answer));
  });
  const consensus::WholeBodyOutcome out = remote.solve({1, false}, cen_step());
  worker.join();
  EXPECT_TRUE(out.cancelled);
  EXPECT_FALSE(out.returned);
  EXPECT_EQ(out.message, "cancelled after 5 iterations");
  EXPECT_EQ(out.solver_iterations, 5);
}

TEST_F(RemoteWholeBodyTest, AWorkerThatGoesSilentFailsTheSolveNamingIt) {
  WorkerRoster short_lived(to_nanoseconds(0.3));
  short_lived.heard(idle_worker("quiet-wbd"), kWorkerParticipant, monotonic_ns());
  RemoteWholeBody remote(job_, config_, short_lived, answers_, writer_, [](const std::string&) {});
  const consensus::WholeBodyOutcome out = remote.solve({1, false}, cen_step());
  EXPECT_FALSE(out.returned);
  EXPECT_NE(out.reason.find("iteration 1: mato-wbd worker 'quiet-wbd'"), std::string::npos)
      << out.reason;
  EXPECT_NE(out.reason.find("during the whole-body solve"), std::string::npos) << out.reason;
}

TEST_F(RemoteWholeBodyTest, NoAnswerInTimeFailsTheSolve) {
  config_.wbd_timeout = 0.3;
  workers_.heard(idle_worker("slow-wbd"), kWorkerParticipant, monotonic_ns());
  RemoteWholeBody remote = level();
  const consensus::WholeBodyOutcome out = remote.solve({2, false}, cen_step());
  EXPECT_FALSE(out.returned);
  EXPECT_EQ(out.reason, "iteration 2: no whole-body answer from 'slow-wbd' within 0.3 s");
  EXPECT_EQ(told_, (std::vector<std::string>{"", "slow-wbd"}));
}

TEST_F(RemoteWholeBodyTest, TheAnswerComesBackAndTheReferencesAreDisposedOf) {
  workers_.heard(idle_worker("good-wbd"), kWorkerParticipant, monotonic_ns());
  RemoteWholeBody remote = level();
  std::optional<dds::CentroidalWork> sent;
  std::thread worker([&] {
    sent = receive(1);
    if (!sent) return;
    dds::WholeBodyAnswer answer;
    answer.plan_id = sent->plan_id;
    answer.iteration = sent->iteration;
    answer.worker = "good-wbd";
    answer.usable = true;
    answer.stats.solve_time_s = 0.25;
    answer.stats.solver_iterations = 12;
    answer.stats.message = "converged";
    answer.trajectory.knots.resize(3);
    answers_.post(std::move(answer));
  });
  const consensus::WholeBodyOutcome out = remote.solve({1, true}, cen_step());
  worker.join();
  ASSERT_TRUE(sent) << "no CentroidalReference reached DDS";
  EXPECT_EQ(sent->worker, "good-wbd");
  EXPECT_TRUE(sent->continued);  // the worker may stop this solve early
  EXPECT_EQ(sent->reference.knots.size(), static_cast<std::size_t>(jump().knot_count()));
  EXPECT_EQ(sent->spec.name, "twisting_jump");
  ASSERT_TRUE(out.returned) << out.reason;
  EXPECT_TRUE(out.usable);
  EXPECT_EQ(out.seconds, 0.25);
  EXPECT_EQ(out.solver_iterations, 12);
  EXPECT_EQ(out.message, "converged");
  EXPECT_EQ(out.trajectory.size(), 3u);
  EXPECT_EQ(out.trajectory.robot, "mini_cheetah");  // names do not travel; the level knows the spec
  EXPECT_EQ(out.trajectory.motion, "twisting_jump");

  remote.dispose_references();
  bool disposed = false;
  const Nanoseconds end = monotonic_ns() + 20 * kSecond;
  while (!disposed && monotonic_ns() < end) {
    reader_.wait_for_data(50'000'000);
    auto samples = reader_.take_loaned();  // take() skips state changes without data
    for (std::size_t i = 0; i < samples.size(); ++i)
      if (!samples.meta(i).instance_alive) disposed = true;
  }
  EXPECT_TRUE(disposed) << "the sent reference was not disposed of";
}

// The worker's answer arrives before its idle heartbeat (another topic): the plan's next
// iteration still goes to it, the worker that holds the warm start, not to another idle one.
TEST_F(RemoteWholeBodyTest, TheNextIterationGoesToTheWorkerThatJustAnswered) {
  workers_.heard(idle_worker("first-wbd"), kWorkerParticipant, monotonic_ns());
  workers_.heard(idle_worker("second-wbd"), kOtherWorkerParticipant, monotonic_ns());
  RemoteWholeBody remote = level();
  std::vector<std::string> served;
  const auto play_worker = [&](std::uint32_t iteration) {
    const std::optional<dds::CentroidalWork> sent = receive(iteration);
    if (!sent) return;
    served.push_back(sent->worker);
    // Its heartbeat while solving: busy with exactly this work.
    mato_msg_WorkerStatus busy = idle_worker(sent->worker.c_str());
    busy.state = mato_msg_WORKER_BUSY;
    busy.plan_id = sent->plan_id;
    busy.iteration = sent->iteration;
    workers_.heard(busy, sent->worker == "first-wbd" ? kWorkerParticipant : kOtherWorkerParticipant,
                   monotonic_ns());
    dds::WholeBodyAnswer answer;
    answer.plan_id = sent->plan_id;
    answer.iteration = sent->iteration;
    answer.worker = sent->worker;
    answer.usable = true;
    answer.trajectory.knots.resize(3);
    answers_.post(std::move(answer));
  };
  for (std::uint32_t iteration = 1; iteration <= 2; ++iteration) {
    std::thread worker(play_worker, iteration);
    const consensus::WholeBodyOutcome out =
        remote.solve({static_cast<int>(iteration), iteration < 2}, cen_step());
    worker.join();
    ASSERT_TRUE(out.returned) << out.reason;
  }
  ASSERT_EQ(served.size(), 2u);
  EXPECT_EQ(served[1], served[0]);
}

// Only the answer to the work the heartbeat named frees a worker: one busy with another plan
// (or another iteration) stays busy.
TEST(WorkerRoster, AnAnswerFreesOnlyTheWorkItsHeartbeatNamed) {
  WorkerRoster roster(to_nanoseconds(60.0));
  mato_msg_WorkerStatus busy = idle_worker("w");
  busy.state = mato_msg_WORKER_BUSY;
  busy.plan_id = 7;
  busy.iteration = 2;
  roster.heard(busy, kWorkerParticipant, monotonic_ns());
  EXPECT_FALSE(roster.pick("w", 7, monotonic_ns()));
  roster.answered("w", 8, 2);
  roster.answered("w", 7, 1);
  EXPECT_FALSE(roster.pick("w", 7, monotonic_ns()));
  roster.answered("w", 7, 2);
  EXPECT_EQ(roster.pick("w", 7, monotonic_ns()), "w");
  // A heartbeat sent before that answer, arriving after it, leaves it idle; one naming new work
  // makes it busy.
  roster.heard(busy, kWorkerParticipant, monotonic_ns());
  EXPECT_EQ(roster.pick("w", 7, monotonic_ns()), "w");
  busy.iteration = 3;
  roster.heard(busy, kWorkerParticipant, monotonic_ns());
  EXPECT_FALSE(roster.pick("w", 7, monotonic_ns()));
}

}  // namespace
}  // namespace mato::cen_service
