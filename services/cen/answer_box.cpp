#include "answer_box.hpp"

#include <chrono>

namespace mato::cen_service {

void AnswerBox::post(dds::WholeBodyAnswer answer) {
  std::lock_guard lock(mutex_);
  const Key key{answer.plan_id, answer.attempt, answer.iteration};
  answers_.insert_or_assign(key, std::move(answer));
  arrived_.notify_all();
}

std::optional<dds::WholeBodyAnswer> AnswerBox::wait(Key key, Nanoseconds timeout) {
  std::unique_lock lock(mutex_);
  if (!arrived_.wait_for(lock, std::chrono::nanoseconds(timeout),
                         [&] { return answers_.contains(key); }))
    return std::nullopt;
  dds::WholeBodyAnswer answer = std::move(answers_.at(key));
  answers_.erase(key);
  return answer;
}

void AnswerBox::expect(Key key) {
  std::lock_guard lock(mutex_);
  std::erase_if(answers_, [&](const auto& entry) { return entry.first != key; });
}

}  // namespace mato::cen_service
