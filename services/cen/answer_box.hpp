#pragma once
// Whole-body answers on their way from mato-cen's DDS thread to its planner thread, by
// (plan id, attempt, iteration). Only the answer the planner waits for is kept; any other (a late
// answer to a plan that already ended, a stray worker) is dropped when the next wait starts.
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <tuple>

#include "mato/core/clock.hpp"
#include "mato/dds/convert_consensus.hpp"

namespace mato::cen_service {

class AnswerBox {
 public:
  using Key =
      std::tuple<std::uint64_t, std::uint32_t, std::uint32_t>;  // plan id, attempt, iteration
  void post(dds::WholeBodyAnswer answer);
  // The answer for `key` if it arrives within `timeout`.
  std::optional<dds::WholeBodyAnswer> wait(Key key, Nanoseconds timeout);
  // Forget everything but `key` (the planner starts waiting for it).
  void expect(Key key);

 private:
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::map<Key, dds::WholeBodyAnswer> answers_;
};

}  // namespace mato::cen_service
