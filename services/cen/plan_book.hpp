#pragma once
// Every plan mato-cen has heard of, shared by its DDS thread (requests, cancels, claims) and
// its planner thread (one plan at a time, in arrival order). A request is first held: every
// planner on the domain hears it, and the claim protocol (fleet.hpp) says which one owns it;
// the owner admits it to its queue, the others keep holding it in case the owner dies. A plan
// id is accepted once: a duplicate request is ignored whatever it contains, so re-sending a
// request is idempotent.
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
#include <utility>
#include <vector>

#include "mato/motion/motion_spec.hpp"
#include "planner_choice.hpp"

namespace mato::cen_service {

struct PlanJob {
  std::uint64_t plan_id = 0;
  motion::MotionSpec spec;
  std::string client;         // who asked (HeldRequest::client)
  std::uint32_t attempt = 0;  // PlanClaim.attempt: how often the plan moved between planners
  std::string note;           // why it moved here ("" on its first planner)
  std::shared_ptr<std::atomic<bool>> cancel;  // set by cancel(); read by the planner between solves
  std::shared_ptr<std::string> cancel_reason;  // written before `cancel` is set
  // Set (with `cancel`) when another planner owns the plan now: stop and publish nothing more.
  std::shared_ptr<std::atomic<bool>> lost = std::make_shared<std::atomic<bool>>(false);
  service::PlannerChoice choice;  // PlanRequest.planner_kind and weights
};

// A request as heard, before this planner owns it (or while another one does).
struct HeldRequest {
  std::string motion;  // PlanRequest.motion
  // Who asked: the DDS participant GUID of the request's writer (dds::writer_participant), a
  // name the sender cannot choose; "" when the writer had left before the request was taken.
  std::string client;
  std::optional<motion::MotionSpec> spec;  // nullopt: the request cannot be planned here
  std::string refusal;                     // why not
  service::PlannerChoice choice;           // the planner and weights it asks for
  std::optional<std::string> cancelled;    // a PlanCancel's reason, heard meanwhile
};

struct QueuedPlan {
  std::uint64_t plan_id = 0;
  std::uint32_t attempt = 0;
  std::string note;
};

// Finished plan ids remembered for idempotence: a day of one plan a second, about 8 MB.
inline constexpr std::size_t kRememberedPlans = 100'000;

class PlanBook {
 public:
  enum class Admission { Queued, QueueFull, ClientShareFull };
  enum class Cancellation { Dropped, Signalled, Held, NotActive };

  // At most `max_queue` plans wait, at most `client_queue` of them from one client. The ids of
  // the last `remembered` finished plans are known (their requests ignored); older ones are
  // forgotten, so a flood of ids does not grow the book without bound.
  PlanBook(std::size_t max_queue, std::size_t client_queue,
           std::size_t remembered = kRememberedPlans)
      : max_queue_(max_queue), client_queue_(client_queue), remembered_(remembered) {}

  // Whether the id was seen (held, queued, running, or among the last `remembered` finished).
  bool known(std::uint64_t plan_id) const;
  // A request heard for the first time: held. False if the id was known already.
  bool hold(std::uint64_t plan_id, HeldRequest request);
  // The held plans, each with whether it can be planned here (the claim protocol's `able`).
  std::vector<std::pair<std::uint64_t, bool>> held() const;
  // This planner owns the plan now: its held request, no longer held (nullopt: not held).
  std::optional<HeldRequest> take_held(std::uint64_t plan_id);
  // Another planner finished the plan: the request is forgotten.
  void release_held(std::uint64_t plan_id);
  // Queues a plan this planner owns; QueueFull when max_queue wait, ClientShareFull when
  // client_queue of them are `client`'s (either way it is finished then).
  Admission admit(std::uint64_t plan_id, motion::MotionSpec spec, std::string client,
                  std::uint32_t attempt, std::string note, service::PlannerChoice choice = {});
  // Queued: removed (Dropped). Running: its flag is set (Signalled). Held: the reason is kept
  // for whoever ends up owning it here (Held). Otherwise NotActive.
  Cancellation cancel(std::uint64_t plan_id, const std::string& reason);
  // Another planner owns the plan now: a queued one is dropped, a running one stops without a
  // word (its `lost` flag). Either way it is finished here. False if it was neither.
  bool lose(std::uint64_t plan_id);

  // Planner thread: the next plan, waiting up to `timeout`; it is running until finish().
  std::optional<PlanJob> next(std::chrono::milliseconds timeout);
  void finish(std::uint64_t plan_id);
  // Queued plans in order (position 0 runs next).
  std::vector<QueuedPlan> queued() const;
  std::optional<std::uint64_t> running() const;
  // Queued and running plans (this planner's load).
  std::vector<std::uint64_t> owned() const;
  // Wakes next() (shutdown).
  void close();

 private:
  enum class Stage { Held, Queued, Running, Finished };
  void mark_finished(std::uint64_t plan_id);  // with mutex_ held
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::size_t max_queue_;
  std::size_t client_queue_;
  std::size_t remembered_;
  std::deque<std::uint64_t> finished_order_;  // oldest first (an id may appear twice)
  std::map<std::uint64_t, Stage> stages_;
  std::map<std::uint64_t, HeldRequest> held_;
  std::deque<PlanJob> queue_;
  std::optional<PlanJob> running_;
  bool closed_ = false;
};

}  // namespace mato::cen_service
