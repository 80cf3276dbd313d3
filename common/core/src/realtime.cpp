#include "mato/core/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <vector>

#include <spdlog/spdlog.h>

#include "mato/core/error.hpp"

namespace mato {
namespace {

constexpr Nanoseconds kNsPerSecond = 1'000'000'000;

std::string errno_text(int error) { return std::strerror(error); }

// Touches `bytes` of stack so that its pages are resident (and, after mlockall, locked)
// before the loop runs: the first deep call then takes no page fault.
[[gnu::noinline]] void prefault_stack(std::size_t bytes) {
  if (bytes == 0) return;
  volatile unsigned char* stack = static_cast<volatile unsigned char*>(__builtin_alloca(bytes));
  for (std::size_t i = 0; i < bytes; i += 4096) stack[i] = 0;
}

class MonotonicLoopClock final : public LoopClock {
 public:
  Nanoseconds now() const override { return monotonic_ns(); }
  void sleep_until(Nanoseconds deadline) const override {
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(deadline / kNsPerSecond);
    ts.tv_nsec = static_cast<long>(deadline % kNsPerSecond);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
  }
};

}  // namespace

RealtimeSetup enter_realtime(const RealtimeOptions& options) {
  ensure(options.fifo_priority >= 0 && options.fifo_priority <= 99,
         "realtime: fifo_priority = {} is outside 0..99", options.fifo_priority);
  RealtimeSetup setup;
  std::vector<std::string> granted, refused;

  if (options.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      setup.memory_locked = true;
      granted.push_back("memory locked");
    } else {
      refused.push_back(fmt::format(
          "mlockall refused ({}; raise RLIMIT_MEMLOCK or grant CAP_IPC_LOCK)", errno_text(errno)));
    }
  }
  prefault_stack(options.prefault_stack_bytes);

  if (options.fifo_priority > 0) {
    sched_param param{};
    param.sched_priority = options.fifo_priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (rc == 0) {
      setup.fifo = true;
      granted.push_back(fmt::format("SCHED_FIFO {}", options.fifo_priority));
    } else {
      refused.push_back(
          fmt::format("SCHED_FIFO {} refused ({}; needs CAP_SYS_NICE or an rtprio limit)",
                      options.fifo_priority, errno_text(rc)));
    }
  }

  if (options.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<std::size_t>(options.cpu), &set);
    const int rc = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    if (rc == 0) {
      setup.pinned = true;
      granted.push_back(fmt::format("pinned to CPU {}", options.cpu));
    } else {
      refused.push_back(fmt::format("pinning to CPU {} refused ({})", options.cpu, errno_text(rc)));
    }
  }

  auto join = [](const std::vector<std::string>& parts) {
    std::string text;
    for (const auto& part : parts) text.append(text.empty() ? "" : ", ").append(part);
    return text;
  };
  if (refused.empty()) {
    setup.summary =
        "realtime: " + (granted.empty() ? std::string("nothing requested") : join(granted));
    spdlog::info("{}", setup.summary);
  } else {
    setup.summary = "realtime: running WITHOUT full real-time guarantees: " + join(refused);
    if (!granted.empty()) setup.summary += "; granted: " + join(granted);
    spdlog::warn("{}", setup.summary);
  }
  return setup;
}

void LoopStats::add_latency(Nanoseconds latency) {
  if (cycles == 0) {
    min_latency = max_latency = latency;
  } else {
    min_latency = std::min(min_latency, latency);
    max_latency = std::max(max_latency, latency);
  }
  ++cycles;
  mean_latency += (static_cast<double>(latency) - mean_latency) / static_cast<double>(cycles);
}

void LoopStats::add_work(Nanoseconds work) {
  max_work = std::max(max_work, work);
  ++work_cycles;
  mean_work += (static_cast<double>(work) - mean_work) / static_cast<double>(work_cycles);
}

const LoopClock& monotonic_loop_clock() {
  static const MonotonicLoopClock clock;
  return clock;
}

PeriodicLoop::PeriodicLoop(Nanoseconds period, const LoopClock& clock)
    : period_(period), clock_(&clock) {
  ensure(period > 0, "PeriodicLoop: period must be positive, got {} ns", period);
}

Nanoseconds PeriodicLoop::wait_next() {
  const Nanoseconds now = clock_->now();
  if (deadline_ == 0) {
    deadline_ = now + period_;
  } else {
    total_.add_work(now - last_wake_);
    window_.add_work(now - last_wake_);
    deadline_ += period_;
    if (now > deadline_) {
      // The work ran past the deadline it should have slept to: skip to the first one ahead.
      const auto missed = static_cast<std::uint64_t>((now - deadline_) / period_ + 1);
      deadline_ += static_cast<Nanoseconds>(missed) * period_;
      ++total_.overruns;
      ++window_.overruns;
      total_.missed_deadlines += missed;
      window_.missed_deadlines += missed;
    }
  }
  clock_->sleep_until(deadline_);
  last_wake_ = clock_->now();
  total_.add_latency(last_wake_ - deadline_);
  window_.add_latency(last_wake_ - deadline_);
  return deadline_;
}

LoopStats PeriodicLoop::take_stats() {
  LoopStats taken = window_;
  window_ = LoopStats{};
  return taken;
}

}  // namespace mato
