#include "plan_book.hpp"

#include <algorithm>

namespace mato::cen_service {

void PlanBook::mark_finished(std::uint64_t plan_id) {
  stages_[plan_id] = Stage::Finished;
  finished_order_.push_back(plan_id);
  while (finished_order_.size() > remembered_) {
    const auto old = stages_.find(finished_order_.front());
    if (old != stages_.end() && old->second == Stage::Finished) stages_.erase(old);
    finished_order_.pop_front();
  }
}

bool PlanBook::known(std::uint64_t plan_id) const {
  std::lock_guard lock(mutex_);
  return stages_.contains(plan_id);
}

bool PlanBook::hold(std::uint64_t plan_id, HeldRequest request) {
  std::lock_guard lock(mutex_);
  if (!stages_.emplace(plan_id, Stage::Held).second) return false;
  held_.emplace(plan_id, std::move(request));
  return true;
}

std::vector<std::pair<std::uint64_t, bool>> PlanBook::held() const {
  std::lock_guard lock(mutex_);
  std::vector<std::pair<std::uint64_t, bool>> ids;
  for (const auto& [id, request] : held_) ids.emplace_back(id, request.spec.has_value());
  return ids;
}

std::optional<HeldRequest> PlanBook::take_held(std::uint64_t plan_id) {
  std::lock_guard lock(mutex_);
  auto it = held_.find(plan_id);
  if (it == held_.end()) return std::nullopt;
  HeldRequest request = std::move(it->second);
  held_.erase(it);
  mark_finished(plan_id);  // until admitted
  return request;
}

void PlanBook::release_held(std::uint64_t plan_id) {
  std::lock_guard lock(mutex_);
  if (held_.erase(plan_id) > 0) mark_finished(plan_id);
}

PlanBook::Admission PlanBook::admit(std::uint64_t plan_id, motion::MotionSpec spec,
                                    std::string client, std::uint32_t attempt, std::string note,
                                    service::PlannerChoice choice) {
  std::lock_guard lock(mutex_);
  if (queue_.size() >= max_queue_) {
    mark_finished(plan_id);
    return Admission::QueueFull;
  }
  const auto from_client = std::count_if(queue_.begin(), queue_.end(),
                                         [&](const PlanJob& j) { return j.client == client; });
  if (static_cast<std::size_t>(from_client) >= client_queue_) {
    mark_finished(plan_id);
    return Admission::ClientShareFull;
  }
  stages_[plan_id] = Stage::Queued;
  PlanJob job{plan_id,
              std::move(spec),
              std::move(client),
              attempt,
              std::move(note),
              std::make_shared<std::atomic<bool>>(false),
              std::make_shared<std::string>()};
  job.choice = choice;
  queue_.push_back(std::move(job));
  changed_.notify_all();
  return Admission::Queued;
}

PlanBook::Cancellation PlanBook::cancel(std::uint64_t plan_id, const std::string& reason) {
  std::lock_guard lock(mutex_);
  auto it = std::find_if(queue_.begin(), queue_.end(),
                         [&](const PlanJob& j) { return j.plan_id == plan_id; });
  if (it != queue_.end()) {
    queue_.erase(it);
    mark_finished(plan_id);
    return Cancellation::Dropped;
  }
  if (running_ && running_->plan_id == plan_id && !running_->cancel->load()) {
    *running_->cancel_reason = reason;
    running_->cancel->store(true);
    return Cancellation::Signalled;
  }
  if (auto held = held_.find(plan_id); held != held_.end() && !held->second.cancelled) {
    held->second.cancelled = reason;
    return Cancellation::Held;
  }
  return Cancellation::NotActive;
}

bool PlanBook::lose(std::uint64_t plan_id) {
  std::lock_guard lock(mutex_);
  auto it = std::find_if(queue_.begin(), queue_.end(),
                         [&](const PlanJob& j) { return j.plan_id == plan_id; });
  if (it != queue_.end()) {
    queue_.erase(it);
    mark_finished(plan_id);
    return true;
  }
  if (running_ && running_->plan_id == plan_id) {
    running_->lost->store(true);
    *running_->cancel_reason = "another mato-cen owns the plan now";
    running_->cancel->store(true);
    return true;
  }
  return false;
}

std::optional<PlanJob> PlanBook::next(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [this] { return closed_ || !queue_.empty(); });
  if (closed_ || queue_.empty()) return std::nullopt;
  running_ = std::move(queue_.front());
  queue_.pop_front();
  stages_[running_->plan_id] = Stage::Running;
  return running_;
}

void PlanBook::finish(std::uint64_t plan_id) {
  std::lock_guard lock(mutex_);
  mark_finished(plan_id);
  if (running_ && running_->plan_id == plan_id) running_.reset();
}

std::vector<QueuedPlan> PlanBook::queued() const {
  std::lock_guard lock(mutex_);
  std::vector<QueuedPlan> plans;
  for (const PlanJob& j : queue_) plans.push_back({j.plan_id, j.attempt, j.note});
  return plans;
}

std::optional<std::uint64_t> PlanBook::running() const {
  std::lock_guard lock(mutex_);
  if (!running_) return std::nullopt;
  return running_->plan_id;
}

std::vector<std::uint64_t> PlanBook::owned() const {
  std::lock_guard lock(mutex_);
  std::vector<std::uint64_t> ids;
  if (running_) ids.push_back(running_->plan_id);
  for (const PlanJob& j : queue_) ids.push_back(j.plan_id);
  return ids;
}

void PlanBook::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
  changed_.notify_all();
}

}  // namespace mato::cen_service
