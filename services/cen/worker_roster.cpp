#include "worker_roster.hpp"

#include <spdlog/fmt/fmt.h>

#include "mato/dds/plan_wait.hpp"
#include "mato/dds/sample.hpp"
#include "planner_roster.hpp"
#include "rendezvous.hpp"

namespace mato::cen_service {

std::optional<std::string> WorkerRoster::heard(const mato_msg_WorkerStatus& status, const std::string& participant,
                                               Nanoseconds now) {
  std::lock_guard lock(mutex_);
  const std::string name(dds::text_of(status.worker));
  if (participant.empty())
    return fmt::format("a WorkerStatus naming '{}' from a writer that has left: refused (its sender is unknown)", name);
  auto it = workers_.find(name);
  if (it == workers_.end()) {
    if (workers_.size() >= kMaxWorkers)
      std::erase_if(workers_, [&](const auto& entry) { return now - entry.second.last_heard > 10 * timeout_; });
    if (workers_.size() >= kMaxWorkers)
      return fmt::format("a WorkerStatus naming '{}': refused, {} workers are known already", name, kMaxWorkers);
    it = workers_.emplace(name, Worker{}).first;
  } else if (it->second.participant != participant && alive(it->second, now)) {
    return fmt::format("a WorkerStatus naming '{}' from participant {}: refused, participant {} heartbeats that "
                       "worker",
                       name, short_guid(participant), short_guid(it->second.participant));
  }
  Worker& w = it->second;
  w.participant = participant;
  w.state = status.state;
  w.last_heard = now;
  w.solved = status.solved;
  return std::nullopt;
}

bool WorkerRoster::speaks_for(const std::string& worker, const std::string& participant) const {
  std::lock_guard lock(mutex_);
  auto it = workers_.find(worker);
  return it != workers_.end() && !participant.empty() && it->second.participant == participant;
}

std::optional<std::string> WorkerRoster::pick(const std::string& preferred, std::uint64_t plan_id,
                                              Nanoseconds now) const {
  std::lock_guard lock(mutex_);
  const auto idle = [&](const Worker& w) { return alive(w, now) && w.state == mato_msg_WORKER_IDLE; };
  if (auto it = workers_.find(preferred); it != workers_.end() && idle(it->second)) return preferred;
  const std::string* best = nullptr;
  std::uint64_t best_score = 0;
  for (const auto& [name, w] : workers_) {
    if (!idle(w)) continue;
    const std::uint64_t score = rendezvous_score(plan_id, name);
    if (!best || score > best_score) {
      best = &name;
      best_score = score;
    }
  }
  if (!best) return std::nullopt;
  return *best;
}

void WorkerRoster::mark_busy(const std::string& worker) {
  std::lock_guard lock(mutex_);
  if (auto it = workers_.find(worker); it != workers_.end() && it->second.state == mato_msg_WORKER_IDLE)
    it->second.state = mato_msg_WORKER_BUSY;
}

std::optional<std::string> WorkerRoster::dead(const std::string& worker, Nanoseconds now) const {
  std::lock_guard lock(mutex_);
  auto it = workers_.find(worker);
  if (it == workers_.end()) return fmt::format("mato-wbd worker '{}' was never heard", worker);
  if (it->second.state == mato_msg_WORKER_STOPPING) return fmt::format("mato-wbd worker '{}' is stopping", worker);
  if (now - it->second.last_heard > timeout_)
    return fmt::format("mato-wbd worker '{}' went silent (no heartbeat for {:.1f} s, timeout {:.1f} s)", worker,
                       to_seconds(now - it->second.last_heard), to_seconds(timeout_));
  return std::nullopt;
}

std::string WorkerRoster::why_none_free(Nanoseconds now) const {
  std::lock_guard lock(mutex_);
  int alive_workers = 0;
  for (const auto& [name, w] : workers_) alive_workers += alive(w, now) ? 1 : 0;
  if (alive_workers > 0) return fmt::format("all {} mato-wbd workers alive are busy", alive_workers);
  if (workers_.empty()) return fmt::format("{}: none heard yet", dds::kNoWorkerOnRoster);
  return fmt::format("{}: the {} known went silent or stopped", dds::kNoWorkerOnRoster, workers_.size());
}

int WorkerRoster::alive_count(Nanoseconds now) const {
  std::lock_guard lock(mutex_);
  int n = 0;
  for (const auto& [name, w] : workers_) n += alive(w, now) ? 1 : 0;
  return n;
}

}  // namespace mato::cen_service
