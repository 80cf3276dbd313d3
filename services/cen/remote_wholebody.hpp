#pragma once
// The whole-body half of mato-cen's alternation: each WBD solve goes to a mato-wbd worker over
// DDS (a CentroidalReference keyed by plan id and iteration) and its WholeBodyReference answer
// comes back through the AnswerBox. Waits are bounded (no free worker, a worker gone silent, no
// answer in time) and watch the plan's cancel flag; each ends the solve with a reason. A worker
// that declines (it serves another planner) is marked busy and another is asked. The worker hears
// a plan's PlanCancel too and stops its solve; an unusable answer that arrives once the plan's
// cancel flag is set is that stop, and ends the solve as cancelled.
#include <cstdint>
#include <functional>
#include <string>

#include "answer_box.hpp"
#include "cen_config.hpp"
#include "mato/consensus/alternation.hpp"
#include "mato/dds/dds.hpp"
#include "plan_book.hpp"
#include "worker_roster.hpp"

namespace mato::cen_service {

class RemoteWholeBody final : public consensus::WholeBodyLevel {
 public:
  // Called on the planner thread when the whole-body phase starts (with the worker that will
  // be asked first, "" for none yet) and when a worker takes the solve.
  using WorkerCallback = std::function<void(const std::string& worker)>;
  // Called on the planner thread while no worker is free, each time the reason changes
  // (WorkerRoster::why_none_free), so that the plan's status can say what it waits for.
  using WaitCallback = std::function<void(const std::string& why)>;

  RemoteWholeBody(const PlanJob& job, const CenConfig& config, WorkerRoster& workers,
                  AnswerBox& answers, dds::Writer<mato_msg_CentroidalReference>& references,
                  WorkerCallback on_worker, WaitCallback on_wait = {});

  consensus::WholeBodyOutcome solve(const consensus::WholeBodyTask& task,
                                    const consensus::CenStep& cen) override;

  // Disposes of the references sent for this plan (they served their purpose).
  void dispose_references();

 private:
  const PlanJob& job_;
  const CenConfig& config_;
  WorkerRoster& workers_;
  AnswerBox& answers_;
  dds::Writer<mato_msg_CentroidalReference>& references_;
  WorkerCallback on_worker_;
  WaitCallback on_wait_;
  std::string worker_;  // of the previous iteration: it holds the warm start
  std::uint32_t sent_iterations_ = 0;
};

}  // namespace mato::cen_service
