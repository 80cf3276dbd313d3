#include "mato/core/clock.hpp"

#include <cmath>
#include <ctime>

namespace mato {
namespace {
Nanoseconds read_clock(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<Nanoseconds>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}
}  // namespace

Nanoseconds monotonic_ns() { return read_clock(CLOCK_MONOTONIC); }
Nanoseconds wall_ns() { return read_clock(CLOCK_REALTIME); }

Nanoseconds to_nanoseconds(double seconds) {
  return static_cast<Nanoseconds>(std::llround(seconds * 1e9));
}

}  // namespace mato
