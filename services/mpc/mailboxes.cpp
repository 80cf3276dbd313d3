#include "mailboxes.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

namespace mato::mpc_service {

void StateMailbox::post(const control::RobotState& state, std::uint64_t seq, Nanoseconds arrival) {
  {
    std::lock_guard lock(mutex_);
    sample_.state = state;
    sample_.arrival = arrival;
    sample_.seq = seq;
    sample_.valid = true;
    sample_.rejected_in_a_row = 0;
    ++sample_.good;
    ++sample_.count;
  }
  posted_.notify_one();
}

void StateMailbox::post_rejected(std::string_view why, std::uint64_t seq) {
  {
    std::lock_guard lock(mutex_);
    const std::size_t n = std::min(why.size(), sample_.problem.size() - 1);
    std::copy_n(why.data(), n, sample_.problem.data());
    sample_.problem[n] = '\0';
    sample_.seq = seq;
    sample_.valid = false;
    ++sample_.rejected_in_a_row;
    ++sample_.count;
  }
  posted_.notify_one();
}

bool StateMailbox::wait_newer(StateSample& out, Nanoseconds timeout) const {
  std::unique_lock lock(mutex_);
  const std::uint64_t seen = out.count;
  if (!posted_.wait_for(lock, std::chrono::nanoseconds(timeout),
                        [&] { return sample_.count > seen; }))
    return false;
  out = sample_;
  return true;
}

void ExecutionMailbox::post(ExecutionOrder order) {
  std::lock_guard lock(mutex_);
  order_ = order;
}

ExecutionOrder ExecutionMailbox::try_take() {
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return {};
  return std::exchange(order_, ExecutionOrder{});
}

bool StateMailbox::try_read(StateSample& out) const {
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return false;
  out = sample_;
  return true;
}

const control::Plan* PlanStore::add(std::unique_ptr<control::Plan> plan) {
  const control::Plan* p = plan.get();
  plans_.push_back(std::move(plan));
  posted_.store(p);
  return p;
}

void PlanStore::collect() {
  const control::Plan* keep[] = {active_.load(), pending_.load(), posted_.load()};
  while (plans_.size() > 2) {
    // The oldest plan that nothing refers to goes; stop at the first still in use.
    const auto it = std::find_if(plans_.begin(), plans_.end() - 2, [&](const auto& p) {
      return std::find(std::begin(keep), std::end(keep), p.get()) == std::end(keep);
    });
    if (it == plans_.end() - 2) break;
    plans_.erase(it);
  }
}

}  // namespace mato::mpc_service
