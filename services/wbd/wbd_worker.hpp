#pragma once
// mato-wbd: a whole-body worker. It answers every CentroidalReference addressed to it (by
// worker name; mato-cen assigns each iteration to one worker) with a WholeBodyReference of the
// same plan id, iteration and attempt, and announces itself with a WorkerStatus heartbeat. It
// serves one planner at a time: a reference from another mato-cen while it is busy is declined
// at once (an answer with `declined`), so that planner asks another worker. A PlanCancel of the
// plan it solves stops that solve after the FDDP iteration in progress (the answer then says it
// was cancelled), and drops the plan's references still queued. Work is taken only from the
// participant that heartbeats the planner a reference names (planner_gate.hpp). Two threads:
//  * the DDS thread (the caller of run()): takes references, planner heartbeats and cancels,
//    queues the references
//    for this worker, publishes the heartbeat at a fixed period whatever the solver is doing (so
//    that mato-cen can tell a long solve from a dead worker), pets the systemd watchdog;
//  * the solver thread: one consensus::wbd_step at a time, started from the previous
//    iteration's solution of the same plan when it has one (the warm start of the in-process
//    planner), then publishes the answer.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <tuple>
#include <utility>

#include "mato/consensus/options.hpp"
#include "mato/core/systemd_notify.hpp"
#include "mato/dds/convert_consensus.hpp"
#include "mato/dds/dds.hpp"
#include "mato/ocp/executor.hpp"
#include "planner_choice.hpp"
#include "planner_gate.hpp"
#include "refusal_log.hpp"
#include "robot_catalog.hpp"
#include "sender_cache.hpp"
#include "worker_config.hpp"

namespace mato::wbd_service {

class WbdWorker {
 public:
  WbdWorker(const WorkerConfig& config, dds::Participant& participant);
  ~WbdWorker();
  WbdWorker(const WbdWorker&) = delete;
  WbdWorker& operator=(const WbdWorker&) = delete;

  const std::string& name() const { return name_; }
  // Serves until `stop`; returns the exit status. A solve still running then is abandoned:
  // run() reports WORKER_STOPPING and returns true in `abandoned` (the caller exits at once
  // instead of waiting for it).
  int run(const dds::SignalStop& stop, SystemdNotifier& notifier, bool& abandoned);

 private:
  using Key =
      std::tuple<std::uint64_t, std::uint32_t, std::uint32_t>;  // plan id, attempt, iteration
  // A reference addressed to this worker: the work, or why it cannot be done (a bad sample).
  struct Job {
    Key key;
    std::string planner;
    std::optional<dds::CentroidalWork> work;
    service::PlannerChoice choice;  // of work's request
    std::string refusal;
  };
  struct Previous {
    std::uint32_t attempt = 0;
    std::uint32_t iteration = 0;
    wholebody::WholeBodySolution solution;
  };

  void take_references();
  void take_planners();
  // Queues what the gate lets through, logs what it refused.
  void pass(PlannerGate::Outcome outcome, Nanoseconds now);
  void accept(const mato_msg_CentroidalReference& msg, const std::string& planner);
  void take_cancels();
  // Whether a job of a planner other than `planner` is queued or being solved (mutex_ held).
  bool busy_for(const std::string& planner) const;
  void decline(const mato_msg_CentroidalReference& msg, const std::string& planner);
  void publish_status(bool stopping = false);
  void solver_main();
  // The whole-body half the choice asks for: the Formulation 2 solve with its weights, or the
  // IK fit of SRBM+IK (its feedback made as a WBD solution's, so that the answer is usable).
  dds::WholeBodyAnswer solve(const dds::CentroidalWork& work, const service::PlannerChoice& choice);
  void publish_answer(const dds::WholeBodyAnswer& answer);

  WorkerConfig config_;
  std::string name_;
  planning::RobotCatalog robots_;  // solver thread only
  std::unique_ptr<ocp::ThreadPool> pool_;

  dds::Participant& participant_;
  dds::Reader<mato_msg_CentroidalReference> reference_reader_;
  dds::Reader<mato_msg_PlanCancel> cancel_reader_;
  dds::Reader<mato_msg_PlannerStatus> planner_reader_;
  planning::SenderCache senders_;                           // DDS thread
  planning::RefusalLog refusals_{"mato-wbd"};               // DDS thread
  PlannerGate gate_;                                        // DDS thread
  dds::Writer<mato_msg_WholeBodyReference> answer_writer_;  // both threads, under answer_mutex_
  dds::Writer<mato_msg_WorkerStatus> status_writer_;        // DDS thread

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Job> jobs_;
  std::set<Key> accepted_;       // every (plan, iteration) taken, so a replay is not solved twice
  Key current_{0, 0, 0};         // being solved ({0, 0, 0}: none)
  std::string current_planner_;  // the planner that sent it
  // Set (with the reason, under mutex_) by a PlanCancel of the current plan; read by the solve
  // after every FDDP iteration, cleared when the next job starts.
  std::atomic<bool> cancel_current_{false};
  std::string cancel_reason_;
  std::uint32_t solved_ = 0;
  bool status_changed_ = true;
  bool running_ = true;

  std::map<std::uint64_t, Previous> previous_;  // solver thread: warm starts by plan
  std::deque<std::uint64_t> previous_order_;
  std::mutex answer_mutex_;
  std::deque<std::pair<std::uint64_t, std::uint32_t>>
      answered_;  // answers still published (answer_mutex_)
  std::thread solver_;
};

}  // namespace mato::wbd_service
