#pragma once
// Every plan mato-cen has heard of, shared by its DDS thread (requests, cancels) and its planner
// thread (one plan at a time, in arrival order). A plan id is accepted once: a duplicate
// request is ignored whatever it contains, so re-sending a request is idempotent.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "mato/motion/motion_spec.hpp"

namespace mato::cen_service {

struct PlanJob {
  std::uint64_t plan_id = 0;
  motion::MotionSpec spec;
  std::shared_ptr<std::atomic<bool>> cancel;  // set by cancel(); read by the planner between solves
  std::shared_ptr<std::string> cancel_reason;  // written before `cancel` is set
};

class PlanBook {
 public:
  enum class Admission { Queued, Duplicate, QueueFull };
  enum class Cancellation { Dropped, Signalled, NotActive };

  explicit PlanBook(std::size_t max_queue) : max_queue_(max_queue) {}

  // Whether the id was ever seen (queued, running, finished or refused).
  bool known(std::uint64_t plan_id) const;
  // Records an id that was refused at once (bad request) so that its duplicates are ignored too.
  // False if it was known already.
  bool record_refused(std::uint64_t plan_id);
  Admission admit(std::uint64_t plan_id, motion::MotionSpec spec);
  // Queued: removed (Dropped). Running: its flag is set (Signalled). Otherwise NotActive.
  Cancellation cancel(std::uint64_t plan_id, const std::string& reason);

  // Planner thread: the next plan, waiting up to `timeout`; it is running until finish().
  std::optional<PlanJob> next(std::chrono::milliseconds timeout);
  void finish(std::uint64_t plan_id);
  // Queued ids in order (position 0 runs next).
  std::vector<std::uint64_t> queued() const;
  std::optional<std::uint64_t> running() const;
  // Wakes next() (shutdown).
  void close();

 private:
  enum class Stage { Queued, Running, Finished };
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::size_t max_queue_;
  std::map<std::uint64_t, Stage> stages_;
  std::deque<PlanJob> queue_;
  std::optional<PlanJob> running_;
  bool closed_ = false;
};

}  // namespace mato::cen_service
