#include "status_board.hpp"

#include <algorithm>

#include <spdlog/spdlog.h>

#include "mato/dds/convert_plan.hpp"
#include "plan_iterations.hpp"

namespace mato::cen_service {

bool terminal(mato_msg_PlanState state) {
  return state == mato_msg_PLAN_CONVERGED || state == mato_msg_PLAN_NOT_CONVERGED ||
         state == mato_msg_PLAN_FAILED || state == mato_msg_PLAN_CANCELLED;
}

StatusBoard::StatusBoard(const dds::Participant& participant, std::string planner)
    : planner_(std::move(planner)), writer_(participant, dds::topics::plan_status) {}

void StatusBoard::write(std::uint64_t plan_id, const PlanProgress& p, double elapsed) {
  if (silenced_.contains(plan_id)) return;
  dds::Sample<mato_msg_PlanStatus> msg;
  msg->plan_id = plan_id;
  msg->state = p.state;
  msg->phase = p.phase;
  msg->progress = std::clamp(p.progress, 0.0, 1.0);
  msg->max_iterations = std::max(p.max_iterations, p.iteration);
  msg->iteration = p.iteration;
  msg->residuals = dds::to_msg(p.residuals);
  const std::size_t reported =
      std::min<std::size_t>(p.iterations.size(), mato_msg_MAX_REPORTED_ITERATIONS);
  dds::resize(msg->iterations, static_cast<std::uint32_t>(reported));
  for (std::size_t i = 0; i < reported; ++i)
    msg->iterations._buffer[i] = service::to_summary(p.iterations[i]);
  dds::assign(msg->error, std::string_view(p.error).substr(0, sizeof msg->error - 1));
  dds::assign(msg->motion, std::string_view(p.motion).substr(0, sizeof msg->motion - 1));
  dds::assign(msg->worker, std::string_view(p.worker).substr(0, sizeof msg->worker - 1));
  msg->queue_position = p.queue_position;
  dds::assign(msg->planner, std::string_view(planner_).substr(0, sizeof msg->planner - 1));
  msg->attempt = p.attempt;
  dds::assign(msg->note, std::string_view(p.note).substr(0, sizeof msg->note - 1));
  msg->elapsed_s = std::max(0.0, elapsed);
  writer_.publish(msg);
}

void StatusBoard::publish(std::uint64_t plan_id, const PlanProgress& progress) {
  std::lock_guard lock(mutex_);
  write(plan_id, progress, 0.0);
}

void StatusBoard::publish_queued(std::uint64_t plan_id, const PlanProgress& progress) {
  std::lock_guard lock(mutex_);
  if (!started_.contains(plan_id)) write(plan_id, progress, 0.0);
}

void StatusBoard::running(std::uint64_t plan_id, const PlanProgress& progress,
                          Nanoseconds started) {
  std::lock_guard lock(mutex_);
  started_.insert(plan_id);
  running_ = Running{plan_id, progress, started};
  write(plan_id, progress, to_seconds(monotonic_ns() - started));
}

void StatusBoard::refresh(Nanoseconds now) {
  std::lock_guard lock(mutex_);
  if (running_) write(running_->plan_id, running_->progress, to_seconds(now - running_->started));
}

void StatusBoard::finished(std::uint64_t plan_id, const PlanProgress& progress) {
  std::lock_guard lock(mutex_);
  double elapsed = 0.0;
  if (running_ && running_->plan_id == plan_id) {
    elapsed = to_seconds(monotonic_ns() - running_->started);
    running_.reset();
  }
  write(plan_id, progress, elapsed);
}

void StatusBoard::silence(std::uint64_t plan_id) {
  std::lock_guard lock(mutex_);
  silenced_.insert(plan_id);
  if (running_ && running_->plan_id == plan_id) running_.reset();
}

void StatusBoard::dispose(std::uint64_t plan_id) {
  std::lock_guard lock(mutex_);
  started_.erase(plan_id);
  silenced_.erase(plan_id);
  dds::Sample<mato_msg_PlanStatus> key;
  key->plan_id = plan_id;
  writer_.dispose(key.get());
  writer_.unregister(key.get());  // forgotten: not kept for late joiners either
}

}  // namespace mato::cen_service
