#pragma once
// Wall-clock seconds since construction (steady clock).
#include "mato/core/clock.hpp"

namespace mato::consensus {

class Stopwatch {
 public:
  double seconds() const { return to_seconds(monotonic_ns() - start_); }

 private:
  Nanoseconds start_ = monotonic_ns();
};

}  // namespace mato::consensus
