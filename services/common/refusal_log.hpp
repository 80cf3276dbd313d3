#pragma once
// Warnings for refused samples: each is one line saying why, at most one line a second, so that
// a flood of forged samples cannot flood the log; the next line counts those left out.
// Not thread-safe (one per thread, or under its owner's lock). Shared by mato-cen and mato-wbd.
#include <cstdint>
#include <string>
#include <utility>

#include "mato/core/clock.hpp"

namespace mato::planning {

class RefusalLog {
 public:
  // `service` starts every line ("mato-cen").
  explicit RefusalLog(std::string service) : service_(std::move(service)) {}
  // Logs `why` unless a line went out within the last second; true when it did log.
  bool refused(const std::string& why, Nanoseconds now);

 private:
  std::string service_;
  Nanoseconds next_line_ = 0;
  std::uint64_t left_out_ = 0;
};

}  // namespace mato::planning
