#pragma once
// Hand-over between mato-mpc's DDS thread and its control loop. The loop never waits and never
// allocates: it try-locks the newest state (on contention it keeps the copy it has, one period
// old), takes new plans through an atomic pointer, and publishes which plans it still uses so
// that the DDS thread can free the others.
#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string_view>

#include "mato/control/plan.hpp"
#include "mato/core/clock.hpp"

namespace mato::mpc_service {

// A rejected sample never displaces a good one: `state` and `arrival` stay those of the last
// good sample, so the state's age keeps growing while only bad samples come, and the
// supervisor's stale-state watchdog acts on a bad stream as on a silent one.
struct StateSample {
  control::RobotState state;            // the last good sample
  Nanoseconds arrival = 0;              // monotonic, when the DDS thread took the last good sample
  std::uint64_t count = 0;              // samples posted so far, good or rejected (0: none yet)
  std::uint64_t good = 0;               // good samples posted so far
  std::uint64_t rejected_in_a_row = 0;  // rejected since the last good one
  std::uint64_t seq = 0;                // header.seq of the newest sample
  bool valid = true;                    // false: the newest was rejected, `problem` says why
  std::array<char, 160> problem{};
  std::string_view problem_text() const {
    return valid ? std::string_view() : std::string_view(problem.data());
  }
};

class StateMailbox {
 public:
  void post(const control::RobotState& state, std::uint64_t seq, Nanoseconds arrival);
  // A rejected sample: counted and named; the last good state stays (with its age).
  void post_rejected(std::string_view why, std::uint64_t seq);
  // Copies the newest sample into `out`; false (and `out` untouched) if the writer holds it.
  bool try_read(StateSample& out) const;
  // Lock-step clock: waits until a sample newer than `out` (by count) is posted and copies it
  // into `out`; false on timeout.
  bool wait_newer(StateSample& out, Nanoseconds timeout) const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable posted_;
  StateSample sample_;
};

// Operator requests (mato/execution_request, or the signals) from the DDS thread to the loop:
// the newest one wins; the loop takes it without waiting.
struct ExecutionOrder {
  enum class Kind { None, Start, Abort };
  Kind kind = Kind::None;
  std::uint64_t plan_id = 0;  // 0: whichever plan is waiting (start) or running (abort)
};

class ExecutionMailbox {
 public:
  void post(ExecutionOrder order);
  // The order posted since the last call (Kind::None if none, or if the poster holds the lock:
  // it is then taken on the next tick).
  ExecutionOrder try_take();

 private:
  std::mutex mutex_;
  ExecutionOrder order_;
};

class PlanStore {
 public:
  // DDS thread: keeps the plan and posts it to the loop (replacing one not yet taken).
  const control::Plan* add(std::unique_ptr<control::Plan> plan);
  // DDS thread: frees plans the loop no longer uses (never the newest two).
  void collect();
  // Loop: the plan posted since the last call, or nullptr.
  const control::Plan* take_new() { return posted_.exchange(nullptr); }
  // Loop: the plans it still refers to.
  void set_in_use(const control::Plan* active, const control::Plan* pending) {
    active_.store(active);
    pending_.store(pending);
  }
  std::size_t size() const { return plans_.size(); }

 private:
  std::deque<std::unique_ptr<control::Plan>> plans_;  // DDS thread only
  std::atomic<const control::Plan*> posted_{nullptr};
  std::atomic<const control::Plan*> active_{nullptr};
  std::atomic<const control::Plan*> pending_{nullptr};
};

}  // namespace mato::mpc_service
