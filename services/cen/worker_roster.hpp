#pragma once
// The mato-wbd workers mato-cen knows, from their WorkerStatus heartbeats (DDS thread writes,
// planner thread reads). A worker is alive while it has been heard within the timeout and has
// not said it is stopping; a plan's iteration goes to an alive idle worker, the one that solved
// the plan's previous iteration when it can (it holds the warm start), else the idle worker
// ranked first for the plan by rendezvous score (so that planners sharing the workers tend to
// pick different ones for different plans).
// A worker's name belongs to the DDS participant that heartbeats it (the planning services'
// binding rule, name_binding.hpp), and mato-cen takes whole-body answers naming it only from
// that one, so that nobody else on an unsecured domain can answer (end or fill) a plan's
// iteration.
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "mato/core/clock.hpp"
#include "mato/dds/messages.hpp"
#include "name_binding.hpp"

namespace mato::cen_service {

class WorkerRoster {
 public:
  static constexpr std::size_t kMaxWorkers = 256;  // names kept at most (name_binding.hpp)

  explicit WorkerRoster(Nanoseconds timeout)
      : timeout_(timeout), names_({"WorkerStatus", "worker"}, kMaxWorkers) {}

  // A heartbeat from `participant` ("" when its writer has left): nullopt when taken, else why
  // it was refused (one sentence for the log).
  std::optional<std::string> heard(const mato_msg_WorkerStatus& status,
                                   const std::string& participant, Nanoseconds now);
  // Whether `participant` is the one that heartbeats `worker` (its answers count only then).
  bool speaks_for(const std::string& worker, const std::string& participant) const;
  // An alive idle worker for plan `plan_id` (`preferred` if it is one), or nullopt.
  std::optional<std::string> pick(const std::string& preferred, std::uint64_t plan_id,
                                  Nanoseconds now) const;
  // The worker declined work (it serves another planner): busy until it next says otherwise.
  void mark_busy(const std::string& worker);
  // The worker's answer to (plan_id, iteration) came: if its last heartbeat said it was busy
  // with exactly that, it is idle now, and a heartbeat sent before the answer that still says
  // so (another topic, no order between them) does not make it busy again. Its heartbeat saying
  // idle can arrive after the plan's next CEN solve; until then pick() would pass the next
  // iteration to a worker without the warm start (a different plan from the in-process one).
  void answered(const std::string& worker, std::uint64_t plan_id, std::uint32_t iteration);
  // nullopt while `worker` is alive; otherwise why it is not ("mato-wbd worker 'w' went silent:
  // no heartbeat for 3.2 s, timeout 3.0 s", "... stopped", "... was never heard").
  std::optional<std::string> dead(const std::string& worker, Nanoseconds now) const;
  // Why pick() finds no worker: dds::kNoWorkerOnRoster and a detail when none is alive (none
  // heard yet, or the known ones went silent or stopped), else that all alive ones are busy.
  std::string why_none_free(Nanoseconds now) const;
  // Counts for logs and status.
  int alive_count(Nanoseconds now) const;

 private:
  struct Load {
    bool busy = false;  // its heartbeat says so, or it declined work since
    // The work its last heartbeat named (the current job's, else the first queued one's).
    std::uint64_t plan_id = 0;
    std::uint32_t iteration = 0;
    // The last work whose answer came from it (none yet: nullopt).
    std::optional<std::pair<std::uint64_t, std::uint32_t>> answered;
  };

  Nanoseconds timeout_;
  mutable std::mutex mutex_;
  planning::NameBinding<Load> names_;
};

}  // namespace mato::cen_service
