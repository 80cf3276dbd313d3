#include "worker_roster.hpp"

#include <spdlog/fmt/fmt.h>

#include "mato/dds/plan_wait.hpp"
#include "mato/dds/sample.hpp"
#include "rendezvous.hpp"

namespace mato::cen_service {

std::optional<std::string> WorkerRoster::heard(const mato_msg_WorkerStatus& status,
                                               const std::string& participant, Nanoseconds now) {
  std::lock_guard lock(mutex_);
  const std::string name(dds::text_of(status.worker));
  if (auto why = names_.heard(name, participant,
                              {timeout_, status.state == mato_msg_WORKER_STOPPING}, now))
    return why;
  Load& load = names_.find(name)->extra;
  const bool answered =
      load.answered == std::make_pair(status.plan_id, static_cast<std::uint32_t>(status.iteration));
  load.busy = status.state == mato_msg_WORKER_BUSY && !answered;
  load.plan_id = status.plan_id;
  load.iteration = status.iteration;
  return std::nullopt;
}

bool WorkerRoster::speaks_for(const std::string& worker, const std::string& participant) const {
  std::lock_guard lock(mutex_);
  return names_.speaks_for(worker, participant);
}

std::optional<std::string> WorkerRoster::pick(const std::string& preferred, std::uint64_t plan_id,
                                              Nanoseconds now) const {
  std::lock_guard lock(mutex_);
  const auto idle = [&](const auto& w) { return w.alive(now) && !w.extra.busy; };
  if (const auto* w = names_.find(preferred); w && idle(*w)) return preferred;
  const std::string* best = nullptr;
  std::uint64_t best_score = 0;
  for (const auto& [name, w] : names_.entries()) {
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
  if (auto* w = names_.find(worker)) w->extra.busy = true;
}

void WorkerRoster::answered(const std::string& worker, std::uint64_t plan_id,
                            std::uint32_t iteration) {
  std::lock_guard lock(mutex_);
  auto* w = names_.find(worker);
  if (!w) return;
  w->extra.answered = std::make_pair(plan_id, iteration);
  if (w->extra.plan_id == plan_id && w->extra.iteration == iteration) w->extra.busy = false;
}

std::optional<std::string> WorkerRoster::dead(const std::string& worker, Nanoseconds now) const {
  std::lock_guard lock(mutex_);
  if (auto why = names_.dead(worker, now))
    return fmt::format("mato-wbd worker '{}' {}", worker, *why);
  return std::nullopt;
}

std::string WorkerRoster::why_none_free(Nanoseconds now) const {
  std::lock_guard lock(mutex_);
  int alive_workers = 0;
  for (const auto& [name, w] : names_.entries()) alive_workers += w.alive(now) ? 1 : 0;
  if (alive_workers > 0)
    return fmt::format("all {} mato-wbd workers alive are busy", alive_workers);
  if (names_.entries().empty()) return fmt::format("{}: none heard yet", dds::kNoWorkerOnRoster);
  return fmt::format("{}: the {} known went silent or stopped", dds::kNoWorkerOnRoster,
                     names_.entries().size());
}

int WorkerRoster::alive_count(Nanoseconds now) const {
  std::lock_guard lock(mutex_);
  int n = 0;
  for (const auto& [name, w] : names_.entries()) n += w.alive(now) ? 1 : 0;
  return n;
}

}  // namespace mato::cen_service
