#include "pacer.hpp"

#include <ctime>

#include "mato/core/error.hpp"

namespace mato::sim_service {

RealTimePacer::RealTimePacer(Nanoseconds period, Nanoseconds max_lag)
    : period_(period), max_lag_(max_lag) {
  ensure(period_ > 0, "pacer: period must be > 0 ns, got {}", period_);
}

void RealTimePacer::start() { deadline_ = monotonic_ns() + period_; }

bool RealTimePacer::wait() {
  const Nanoseconds now = monotonic_ns();
  bool on_time = true;
  if (now > deadline_) {
    on_time = false;
    ++overruns_;
    if (now - deadline_ > max_lag_) {  // hopelessly behind: restart the schedule from now
      deadline_ = now;
      ++skips_;
    }
  } else {
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(deadline_ / 1'000'000'000);
    ts.tv_nsec = static_cast<long>(deadline_ % 1'000'000'000);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
      // EINTR: a signal arrived; sleep on to the same absolute deadline.
    }
  }
  deadline_ += period_;
  return on_time;
}

}  // namespace mato::sim_service
