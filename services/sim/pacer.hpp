#pragma once
// Pacing a loop to the wall clock (CLOCK_MONOTONIC, absolute deadlines so that sleep jitter
// does not accumulate). A period whose work ends after its deadline is an overrun; when the
// loop falls more than `max_lag` behind it skips ahead instead of racing to catch up.
#include <cstdint>

#include "mato/core/clock.hpp"

namespace mato::sim_service {

class RealTimePacer {
 public:
  explicit RealTimePacer(Nanoseconds period, Nanoseconds max_lag = 50'000'000);
  void start();
  // Sleeps until the end of the current period and opens the next; returns false if the period
  // had already ended (an overrun).
  bool wait();
  std::uint64_t overruns() const { return overruns_; }
  std::uint64_t skips() const { return skips_; }  // times the schedule was moved ahead

 private:
  Nanoseconds period_;
  Nanoseconds max_lag_;
  Nanoseconds deadline_ = 0;
  std::uint64_t overruns_ = 0;
  std::uint64_t skips_ = 0;
};

}  // namespace mato::sim_service
