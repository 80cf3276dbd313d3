#pragma once
// mato-cen's PlanStatus publisher, shared by its two threads: the DDS thread publishes queued
// and refused plans and refreshes the running plan's elapsed time; the planner thread
// publishes each step of the running plan. Every sample names this planner; a plan another
// planner took over is silenced (nothing more is published for it).
#include <cstdint>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mato/consensus/plan_result.hpp"
#include "mato/core/clock.hpp"
#include "mato/dds/dds.hpp"

namespace mato::cen_service {

struct PlanProgress {
  mato_msg_PlanState state = mato_msg_PLAN_QUEUED;
  mato_msg_PlanPhase phase = mato_msg_PLAN_PHASE_NONE;
  std::string motion;
  std::string worker;
  std::string error;
  std::uint32_t iteration = 0;  // current (from 1), 0 before the first
  std::uint32_t max_iterations = 0;
  std::uint32_t queue_position = 0;
  std::uint32_t attempt = 0;             // PlanJob::attempt
  std::string note;                      // PlanJob::note
  double progress = 0.0;                 // 0..1: finished solves over all solves
  motion::ConsensusResiduals residuals;  // of the latest finished iteration
  std::vector<consensus::IterationRecord> iterations;
};

bool terminal(mato_msg_PlanState state);

class StatusBoard {
 public:
  StatusBoard(const dds::Participant& participant, std::string planner);

  void publish(std::uint64_t plan_id, const PlanProgress& progress);
  // A QUEUED status, unless the plan has started meanwhile (the list of queued plans may be a
  // moment old when the planner takes the first).
  void publish_queued(std::uint64_t plan_id, const PlanProgress& progress);
  // The running plan: published now, then again by refresh() with its elapsed time.
  void running(std::uint64_t plan_id, const PlanProgress& progress, Nanoseconds started);
  void refresh(Nanoseconds now);
  // Ends the running plan with a terminal state.
  void finished(std::uint64_t plan_id, const PlanProgress& progress);
  void dispose(std::uint64_t plan_id);
  // Another planner owns the plan now: publish nothing more for it.
  void silence(std::uint64_t plan_id);

 private:
  void write(std::uint64_t plan_id, const PlanProgress& progress, double elapsed);

  std::mutex mutex_;
  std::string planner_;
  dds::Writer<mato_msg_PlanStatus> writer_;
  struct Running {
    std::uint64_t plan_id;
    PlanProgress progress;
    Nanoseconds started;
  };
  std::optional<Running> running_;
  std::set<std::uint64_t> started_;  // plans that have been running (until disposed)
  std::set<std::uint64_t> silenced_;
};

}  // namespace mato::cen_service
