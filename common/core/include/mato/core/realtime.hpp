#pragma once
// Real-time loops: a periodic schedule on absolute deadlines (clock_nanosleep TIMER_ABSTIME on
// CLOCK_MONOTONIC, so a late cycle never shifts the ones after it), with overrun and wake-up
// latency statistics, and the process setup a control loop wants (mlockall, SCHED_FIFO,
// CPU affinity) applied where the system permits it.
//
//   enter_realtime({.fifo_priority = 80});   // one log line says what was granted
//   PeriodicLoop loop(2'000'000);             // 500 Hz
//   while (running) { loop.wait_next(); cycle(); }
//   LoopStats window = loop.take_stats();     // e.g. published a few times per second
#include <cstddef>
#include <cstdint>
#include <string>

#include "mato/core/clock.hpp"

namespace mato {

struct RealtimeOptions {
  bool lock_memory = true;  // mlockall(MCL_CURRENT | MCL_FUTURE): no page faults mid-cycle
  int fifo_priority = 0;    // SCHED_FIFO 1..99 for the calling thread; 0 keeps SCHED_OTHER
  int cpu = -1;             // pin the calling thread to this CPU; -1 leaves it free
  std::size_t prefault_stack_bytes = 256 * 1024;  // stack touched once after locking
};

// What enter_realtime obtained. Refusals (EPERM without CAP_SYS_NICE / CAP_IPC_LOCK, a small
// RLIMIT_MEMLOCK, an absent CPU) are not errors: the loop runs, only without the guarantee.
struct RealtimeSetup {
  bool memory_locked = false;
  bool fifo = false;
  bool pinned = false;
  std::string summary;  // one line naming what was granted and what was refused, and why
};

// Applies `options` to the calling thread (and the process, for mlockall) and logs one line:
// info when everything asked for was granted, warn naming each refusal otherwise.
// Throws mato::Error only for options out of range (priority outside 0..99).
RealtimeSetup enter_realtime(const RealtimeOptions& options);

// Timing of a run of cycles. Latency is wake-up time minus the deadline (what cyclictest
// calls latency; its spread is the loop's jitter); work is the time from a wake-up to the
// next wait_next call.
struct LoopStats {
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;          // cycles whose work ran past the next deadline
  std::uint64_t missed_deadlines = 0;  // deadlines skipped because of those overruns
  Nanoseconds min_latency = 0;
  Nanoseconds max_latency = 0;
  double mean_latency = 0.0;      // ns
  std::uint64_t work_cycles = 0;  // cycles whose work has been measured
  Nanoseconds max_work = 0;
  double mean_work = 0.0;  // ns

  // One wake-up (counts a cycle), and the work of a cycle once it ended.
  void add_latency(Nanoseconds latency);
  void add_work(Nanoseconds work);
};

// The time source of a PeriodicLoop. The default is the system's CLOCK_MONOTONIC with
// clock_nanosleep; tests substitute a simulated clock to check the accounting exactly.
class LoopClock {
 public:
  virtual ~LoopClock() = default;
  virtual Nanoseconds now() const = 0;
  // Returns at or after `deadline` (retrying on EINTR).
  virtual void sleep_until(Nanoseconds deadline) const = 0;
};
const LoopClock& monotonic_loop_clock();

class PeriodicLoop {
 public:
  // The first wait_next() starts the schedule one period after it is called.
  explicit PeriodicLoop(Nanoseconds period, const LoopClock& clock = monotonic_loop_clock());

  // Sleeps until the next deadline and returns it. If the work since the last wake-up ran past
  // that deadline, the cycle counts as an overrun and the schedule skips ahead to the first
  // deadline still in the future (missed ones are counted, never run in a burst).
  Nanoseconds wait_next();

  Nanoseconds period() const { return period_; }
  // Deadline of the cycle in progress (0 before the first wait_next).
  Nanoseconds deadline() const { return deadline_; }
  // Statistics since construction, and since the last take_stats (which resets that window).
  const LoopStats& total_stats() const { return total_; }
  const LoopStats& window_stats() const { return window_; }
  LoopStats take_stats();

 private:
  Nanoseconds period_;
  const LoopClock* clock_;
  Nanoseconds deadline_ = 0;
  Nanoseconds last_wake_ = 0;
  LoopStats total_;
  LoopStats window_;
};

}  // namespace mato
