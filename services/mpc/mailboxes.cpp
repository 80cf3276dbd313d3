#include "mailboxes.hpp"

#include <algorithm>

namespace mato::mpc_service {

void StateMailbox::post(const control::RobotState& state, Nanoseconds arrival) {
  std::lock_guard lock(mutex_);
  sample_.state = state;
  sample_.arrival = arrival;
  sample_.valid = true;
  ++sample_.count;
}

void StateMailbox::post_rejected(std::string_view why, Nanoseconds arrival) {
  std::lock_guard lock(mutex_);
  const std::size_t n = std::min(why.size(), sample_.problem.size() - 1);
  std::copy_n(why.data(), n, sample_.problem.data());
  sample_.problem[n] = '\0';
  sample_.arrival = arrival;
  sample_.valid = false;
  ++sample_.count;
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
