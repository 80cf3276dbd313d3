#pragma once
// What `mato estop` and `mato arm` share: a volatile or latched request is only worth sending
// once some service reads it, and only done once every reader has it.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <thread>

#include "mato/core/clock.hpp"
#include "mato/dds/dds.hpp"

namespace mato::cli {

// Waits up to `timeout_s` for a matched reader, publishes `msg`, waits for every reader's
// acknowledgement. Returns the readers matched, 0 if none appeared (nothing was sent).
template <typename T> std::uint32_t deliver(dds::Writer<T>& writer, T& msg, double timeout_s) {
  const Nanoseconds deadline = monotonic_ns() + to_nanoseconds(timeout_s);
  while (writer.matched().current_count == 0) {
    if (monotonic_ns() > deadline) return 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // let the other services match too
  writer.publish(msg);
  writer.wait_for_acks(std::max<Nanoseconds>(deadline - monotonic_ns(), 500'000'000));
  return writer.matched().current_count;
}

}  // namespace mato::cli
