#pragma once
// Time on the wire is int64 nanoseconds; inside libraries it is double seconds.
#include <cstdint>

namespace mato {

using Nanoseconds = std::int64_t;

// Monotonic clock (CLOCK_MONOTONIC): for loop timing and deadlines.
Nanoseconds monotonic_ns();
// Wall clock (CLOCK_REALTIME): for stamps that cross machines.
Nanoseconds wall_ns();

constexpr double to_seconds(Nanoseconds ns) { return static_cast<double>(ns) * 1e-9; }
Nanoseconds to_nanoseconds(double seconds);

}  // namespace mato
