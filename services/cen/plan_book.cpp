#include "plan_book.hpp"

#include <algorithm>

namespace mato::cen_service {

bool PlanBook::known(std::uint64_t plan_id) const {
  std::lock_guard lock(mutex_);
  return stages_.contains(plan_id);
}

bool PlanBook::record_refused(std::uint64_t plan_id) {
  std::lock_guard lock(mutex_);
  return stages_.emplace(plan_id, Stage::Finished).second;
}

PlanBook::Admission PlanBook::admit(std::uint64_t plan_id, motion::MotionSpec spec) {
  std::lock_guard lock(mutex_);
  if (stages_.contains(plan_id)) return Admission::Duplicate;
  stages_.emplace(plan_id, queue_.size() >= max_queue_ ? Stage::Finished : Stage::Queued);
  if (queue_.size() >= max_queue_) return Admission::QueueFull;
  queue_.push_back({plan_id, std::move(spec), std::make_shared<std::atomic<bool>>(false),
                    std::make_shared<std::string>()});
  changed_.notify_all();
  return Admission::Queued;
}

PlanBook::Cancellation PlanBook::cancel(std::uint64_t plan_id, const std::string& reason) {
  std::lock_guard lock(mutex_);
  auto it = std::find_if(queue_.begin(), queue_.end(), [&](const PlanJob& j) { return j.plan_id == plan_id; });
  if (it != queue_.end()) {
    queue_.erase(it);
    stages_[plan_id] = Stage::Finished;
    return Cancellation::Dropped;
  }
  if (running_ && running_->plan_id == plan_id && !running_->cancel->load()) {
    *running_->cancel_reason = reason;
    running_->cancel->store(true);
    return Cancellation::Signalled;
  }
  return Cancellation::NotActive;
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
  stages_[plan_id] = Stage::Finished;
  if (running_ && running_->plan_id == plan_id) running_.reset();
}

std::vector<std::uint64_t> PlanBook::queued() const {
  std::lock_guard lock(mutex_);
  std::vector<std::uint64_t> ids;
  for (const PlanJob& j : queue_) ids.push_back(j.plan_id);
  return ids;
}

std::optional<std::uint64_t> PlanBook::running() const {
  std::lock_guard lock(mutex_);
  if (!running_) return std::nullopt;
  return running_->plan_id;
}

void PlanBook::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
  changed_.notify_all();
}

}  // namespace mato::cen_service
