#pragma once
// The mato-wbd workers mato-cen knows, from their WorkerStatus heartbeats (DDS thread writes,
// planner thread reads). A worker is alive while it has been heard within the timeout and has
// not said it is stopping; a plan's iteration goes to an alive idle worker, the one that solved
// the plan's previous iteration when it can (it holds the warm start), else the idle worker
// ranked first for the plan by rendezvous score (so that planners sharing the workers tend to
// pick different ones for different plans).
// A worker's name is bound to the DDS participant that heartbeats it (as a planner's is,
// planner_roster.hpp): while that participant is alive, a WorkerStatus naming the worker from
// another is refused, and mato-cen takes whole-body answers naming it only from that one, so
// that nobody else on an unsecured domain can answer (end or fill) a plan's iteration.
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "mato/core/clock.hpp"
#include "mato/dds/messages.hpp"

namespace mato::cen_service {

class WorkerRoster {
 public:
  // Names kept at most; beyond it, workers silent for ten timeouts are forgotten first.
  static constexpr std::size_t kMaxWorkers = 256;

  explicit WorkerRoster(Nanoseconds timeout) : timeout_(timeout) {}

  // A heartbeat from `participant` ("" when its writer has left): nullopt when taken, else why
  // it was refused (one sentence for the log).
  std::optional<std::string> heard(const mato_msg_WorkerStatus& status, const std::string& participant,
                                   Nanoseconds now);
  // Whether `participant` is the one that heartbeats `worker` (its answers count only then).
  bool speaks_for(const std::string& worker, const std::string& participant) const;
  // An alive idle worker for plan `plan_id` (`preferred` if it is one), or nullopt.
  std::optional<std::string> pick(const std::string& preferred, std::uint64_t plan_id, Nanoseconds now) const;
  // The worker declined work (it serves another planner): busy until it next says otherwise.
  void mark_busy(const std::string& worker);
  // nullopt while `worker` is alive; otherwise why it is not ("no heartbeat for 3.2 s", ...).
  std::optional<std::string> dead(const std::string& worker, Nanoseconds now) const;
  // Why pick() finds no worker: dds::kNoWorkerOnRoster and a detail when none is alive (none
  // heard yet, or the known ones went silent or stopped), else that all alive ones are busy.
  std::string why_none_free(Nanoseconds now) const;
  // Counts for logs and status.
  int alive_count(Nanoseconds now) const;

 private:
  struct Worker {
    mato_msg_WorkerState state = mato_msg_WORKER_IDLE;
    Nanoseconds last_heard = 0;
    std::uint32_t solved = 0;
    std::string participant;
  };
  bool alive(const Worker& w, Nanoseconds now) const {
    return w.state != mato_msg_WORKER_STOPPING && now - w.last_heard <= timeout_;
  }

  Nanoseconds timeout_;
  mutable std::mutex mutex_;
  std::map<std::string, Worker> workers_;
};

}  // namespace mato::cen_service
