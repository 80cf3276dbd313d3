#pragma once
// mato-cen: the planning front. It takes PlanRequests, runs the alternating scheme of the
// paper (Fig. 3) with the CEN solves in this process and every WBD solve on a mato-wbd worker
// over DDS, publishes PlanStatus as it goes and the final Trajectory (latched) at the end.
// Several mato-cen may share a domain: each request is claimed by one of them (fleet.hpp), and
// only that one queues it and publishes its status. Two threads:
//  * the DDS thread (the caller of run()): requests (validated and held, duplicates ignored),
//    the fleet's heartbeats and claims (claimed plans queued, refused ones failed, plans of a
//    dead planner taken over), cancels, worker heartbeats, whole-body answers; the running
//    plan's status every status_period; the systemd watchdog;
//  * the planner thread: one plan at a time, in the order they were claimed (run_plan).
#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>

#include "answer_box.hpp"
#include "cen_config.hpp"
#include "fleet.hpp"
#include "mato/core/systemd_notify.hpp"
#include "mato/dds/dds.hpp"
#include "motion_catalog.hpp"
#include "plan_book.hpp"
#include "refusal_log.hpp"
#include "robot_catalog.hpp"
#include "sender_cache.hpp"
#include "status_board.hpp"
#include "worker_roster.hpp"

namespace mato::cen_service {

class CenService {
 public:
  CenService(const CenConfig& config, dds::Participant& participant);
  ~CenService();
  CenService(const CenService&) = delete;
  CenService& operator=(const CenService&) = delete;

  // Serves until `stop`; returns the exit status. `abandoned` is set when a CEN solve was still
  // running at the end of the shutdown wait (cancelled, it stops after its Ipopt iteration in
  // progress; the caller exits at once rather than wait longer).
  int run(const dds::SignalStop& stop, SystemdNotifier& notifier, bool& abandoned);

 private:
  // DDS thread
  void take_requests();
  void take_cancels();
  void take_workers();
  void take_answers();
  void apply(const Fleet::Decisions& decisions);
  void take_over(const Fleet::Won& won);
  void publish_queue();
  void refuse(std::uint64_t plan_id, const std::string& motion, const std::string& reason,
              const Fleet::Won& won);

  // Planner thread
  void planner_main();
  void run_plan(const PlanJob& job);
  void retire(std::uint64_t plan_id);

  CenConfig config_;
  dds::Participant& participant_;
  planning::RobotCatalog robots_;    // planner thread (the DDS thread only asks known())
  planning::MotionCatalog motions_;  // DDS thread

  dds::Reader<mato_msg_PlanRequest> request_reader_;
  dds::Reader<mato_msg_PlanCancel> cancel_reader_;
  dds::Reader<mato_msg_WorkerStatus> worker_reader_;
  dds::Reader<mato_msg_WholeBodyReference> answer_reader_;
  dds::Writer<mato_msg_CentroidalReference> reference_writer_;  // planner thread
  dds::Writer<mato_msg_Trajectory> trajectory_writer_;          // planner thread
  Fleet fleet_;
  StatusBoard status_;

  PlanBook book_;
  WorkerRoster workers_;
  AnswerBox answers_;
  planning::SenderCache senders_;              // DDS thread: worker heartbeats and answers
  planning::RefusalLog refusals_{"mato-cen"};  // DDS thread
  std::mutex finished_mutex_;
  std::deque<std::uint64_t>
      finished_;  // plans whose status (and trajectory) is published, oldest first

  std::atomic<bool> running_{true};
  std::atomic<bool> solving_{false};  // the planner is inside a CEN solve
  std::thread planner_;
};

}  // namespace mato::cen_service
